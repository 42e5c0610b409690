#pragma once
// The JSON form of Settings and FrameStats: `tcvol render --stats`, the viewer's state file
// and frame log.
#include <nlohmann/json.hpp>

#include "renderer/frame_stats.h"
#include "renderer/settings.h"

namespace tcvol {

nlohmann::json settingsJson(const Settings& s);
nlohmann::json frameJson(const FrameStats& f);

}  // namespace tcvol
