#pragma once
// The JSON form of Settings and FrameStats: `tcvol render --stats`, the viewer's state file
// and frame log.
#include <nlohmann/json.hpp>

#include "renderer/frame_stats.h"
#include "renderer/settings.h"

namespace tcvol {

// Every field of Settings (renderer/settings.h forEachSettingsField) under its JSON key;
// step, ert and threads as rendered (the effective step, 1 for the reference, the threads used).
nlohmann::json settingsJson(const Settings& s);
nlohmann::json frameJson(const FrameStats& f);

// A clip region as {"lo": [x, y, z], "hi": [x, y, z], "planes": [[nx, ny, nz, d], ...]}
// (renderer/clip_region.h: lo, hi fractions of the volume's extent, planes in world units),
// and back: every value checked, normals made unit length; throws Error (the message names
// the part, not the key it is under).
nlohmann::json clipRegionJson(const ClipRegion& r);
ClipRegion parseClipRegionJson(const nlohmann::json& j);

}  // namespace tcvol
