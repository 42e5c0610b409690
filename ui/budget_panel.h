#pragma once
// The frame budget and the render settings: the time-critical switch, the budget slider (or,
// switched off, a fixed level), what the controller chose (level, step, image sampling,
// interactive / refining / idle), measured and predicted frame time, samples per pixel, a
// frame-time plot, a toggle for each acceleration, the sampling settings and the thread
// count. Everything edited is a field of Settings, but for the switch: off sends budget 0.
#include <vector>

#include "lod/time_critical_controller.h"
#include "renderer/frame_stats.h"
#include "renderer/settings.h"

namespace tcvol::ui {

struct BudgetPanelState {
  bool timeCritical = true;    // off: render s.level, no budget
  std::vector<float> history;  // frame ms, oldest first
  int capacity = 120;
};

// The last finished frame, as the panel shows it (nullptr before the first).
struct FrameReport {
  FrameStats stats;
  Settings settings;  // as rendered (level, step, image region: the controller's choice)
  FrameKind kind = FrameKind::Interactive;
  bool final = false;
  double downsample = 1;
  double expectedError = -1;  // the controller's (-1: none)
  int width = 0, height = 0;
};

// What the worker says besides the last frame.
struct WorkerReport {
  int levels = 1;     // of the shown volume's hierarchy
  bool idle = false;  // nothing left to render
  double refineProgress = 0;  // of a sharper image being rendered in pieces (0: none)
};

void recordFrameTime(BudgetPanelState& st, double ms);
// Returns true when `s` or the time-critical switch changed.
bool DrawBudgetPanel(BudgetPanelState& st, Settings& s, const FrameReport* last, const WorkerReport& worker);

}  // namespace tcvol::ui
