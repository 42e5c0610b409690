#pragma once
// The simulated 6-DOF tracker: a pad for x/y (wheel over it: z), a z slider, a trackball
// for the orientation, a numeric field for each DOF, reset. view/tracker.h maps the pose
// onto the camera.
#include "view/tracker.h"

namespace tcvol::ui {

struct TrackerPanelState {
  float lastBallX = 0, lastBallY = 0;  // mouse at the previous frame of a trackball drag
};

// Returns true when the pose changed.
bool DrawTrackerPanel(TrackerPanelState& st, TrackerPose& pose);

}  // namespace tcvol::ui
