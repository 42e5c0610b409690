#pragma once
// What `tcvol view` was asked for. The viewer itself lives in ui/ (library tcvol_ui), which
// app/view_command.cpp calls when it is built (TCVOL_BUILD_UI).
#include <optional>
#include <string>
#include <vector>

#include "view/options.h"
#include "renderer/settings.h"
#include "renderer/transfer_function.h"
#include "view/tracker.h"

namespace tcvol {

// The viewer's frame budget when none is given (--budget) and when time-critical rendering
// is switched on in the budget panel.
inline constexpr double kViewerBudgetMs = 33;

struct ViewOptions {
  SceneOptions scene;
  Settings settings;          // settings.width/height: ignored, the view's size sets them
  int windowWidth = 1024, windowHeight = 640;
  double renderScale = 1;     // render size = view size x renderScale
  bool headless = false;      // OSMesa offscreen, no display needed
  int frames = 0;             // 0: until the window closes (headless: the events' end + 2)
  std::string screenshot;     // PNG of the whole window after the last frame
  std::string events;         // scripted input (view/view_events.h)
  std::string state;          // JSON of the final UI state (tests read it)
  std::string play, record;   // camera paths (io/camera_path.h)
  std::string panel = "tracker";  // the panel shown first
  bool overlays = true;       // patient axes, scale bar, colour bar over the image (O toggles)
  bool sync = false;          // wait for each frame's render (headless always does)
  // From a state file (--restore, view/session_state.h): the TF shown, the tracker's pose and
  // the time-critical switch (settings.budgetMs keeps the slider's budget when it is off).
  std::optional<std::vector<TfPoint>> tf;
  TrackerPose pose;
  std::optional<bool> timeCritical;
};

}  // namespace tcvol
