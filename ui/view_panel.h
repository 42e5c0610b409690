#pragma once
// The view: the mouse-driven camera as numbers, the render scale, stereo, camera paths
// (record / save / play) and screenshots.
#include <cstddef>

#include "renderer/settings.h"

namespace tcvol::ui {

struct ViewPanelState {
  char pathFile[512] = "tcvol-path.path";
  bool loop = false;
  double imageScale = 1;    // screenshots: the rendered image at this times its size ...
  bool withPanels = false;  // ... or the window as shown, panels included
};

struct ViewPanelActions {
  bool reset = false, screenshot = false, toggleRecord = false, savePath = false, playPath = false, stopPlay = false;
};

struct PathStatus {
  bool recording = false, playing = false;
  std::size_t recorded = 0, playFrame = 0, playLength = 0;
};

// Returns true when `s` (camera, stereo) or `renderScale` changed.
bool DrawViewPanel(ViewPanelState& st, Settings& s, double& renderScale, const PathStatus& path, ViewPanelActions& act);

}  // namespace tcvol::ui
