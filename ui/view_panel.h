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
  bool movieMp4 = false;    // a movie of the path: an MP4 file instead of a PNG folder
};

struct ViewPanelActions {
  bool reset = false, screenshot = false, toggleRecord = false, savePath = false, playPath = false, stopPlay = false;
  bool movie = false, cancelMovie = false;
};

struct PathStatus {
  bool recording = false, playing = false;
  std::size_t recorded = 0, playFrame = 0, playLength = 0;
  bool movieRunning = false;     // a movie of the path is being rendered ...
  int movieDone = 0, movieTotal = 0;  // ... frames done of its total
  bool mp4 = false;              // this build writes MP4 (io/video_writer.h)
};

// Returns true when `s` (camera, stereo) or `renderScale` changed.
bool DrawViewPanel(ViewPanelState& st, Settings& s, double& renderScale, const PathStatus& path, ViewPanelActions& act);

}  // namespace tcvol::ui
