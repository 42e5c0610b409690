#pragma once
// The mouse in the view: left drag rotates (arcball), right drag or the wheel zooms,
// middle drag pans, double-click resets. Acts on the base camera, which the tracker pose
// then moves (view/tracker.h).
#include "view/tracker.h"
#include "ui/widget_rects.h"

namespace tcvol::ui {

struct ViewInputState {
  int dragButton = -1;  // the button of the drag in progress, -1: none
};

// `view`: the view's rectangle in window pixels; `imageScale`: image pixels per screen
// pixel (pan is in image pixels). Returns true when `base` changed; sets `reset` on a
// double-click.
bool HandleViewInput(ViewInputState& st, CameraParams& base, const TrackerPose& pose, const WidgetRect& view,
                     double imageScale, bool& reset);

}  // namespace tcvol::ui
