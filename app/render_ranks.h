#pragma once
// tcvol render under mpirun (docs/parallel-ranks.md): the same flags and outputs as one
// process (app/render_command.cpp), each rank rendering its part of the k-d split, IceT
// compositing, rank 0 writing.
#include <string>

#include <nlohmann/json.hpp>

#include "view/options.h"
#include "renderer/memory_report.h"
#include "renderer/settings.h"

namespace tcvol {

class Ranks;

// What the render's stats JSON says of memory (app/render_command.cpp).
nlohmann::json memoryJson(const MemoryReport& m);

int runRenderOnRanks(Ranks& ranks, const SceneOptions& opt, Settings s, int frames, double orbitDeg,
                     const std::string& png, const std::string& pfm, const std::string& statsPath);

}  // namespace tcvol
