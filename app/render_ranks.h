#pragma once
// tcvol render under mpirun (docs/parallel-ranks.md): the same flags and outputs as one
// process (app/render_command.cpp), each rank rendering its part of the k-d split, IceT
// compositing, rank 0 writing.
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "view/options.h"
#include "renderer/memory_report.h"
#include "renderer/settings.h"

namespace tcvol {

class Ranks;

struct Scene;
class FrameRenderer;
class LodSession;

// The renderer `tcvol render` uses for these settings (app/render_command.cpp): LodFrames for
// --level / --budget (the session it needs made in `session`), else reference or fast frames.
std::unique_ptr<FrameRenderer> makeFrameRenderer(const Scene& scene, const Settings& s,
                                                 std::unique_ptr<LodSession>& session);

// The render's stats JSON (app/render_command.cpp): what it says of memory; the fields of a
// render (volume, settings, times, memory) with an empty "frames" array to fill; its text.
nlohmann::json memoryJson(const MemoryReport& m);
nlohmann::json renderStatsJson(const Scene& scene, const Settings& s, int frames, double orbitDeg, double medianMs,
                               double readMs, double firstImageMs, const MemoryReport& memory);
std::string dumpStatsJson(const nlohmann::json& j);

int runRenderOnRanks(Ranks& ranks, const SceneOptions& opt, Settings s, int frames, double orbitDeg,
                     const std::string& png, const std::string& pfm, const std::string& statsPath);

}  // namespace tcvol
