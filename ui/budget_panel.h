#pragma once
// The frame budget and the render settings: budget slider, measured and predicted frame
// time, level, samples per pixel, a frame-time plot, a toggle for each acceleration, the
// sampling settings and the thread count. Everything edited is a field of Settings.
#include <vector>

#include "renderer/frame_stats.h"
#include "renderer/settings.h"

namespace tcvol::ui {

struct BudgetPanelState {
  std::vector<float> history;  // frame ms, oldest first
  int capacity = 120;
};

// The last finished frame, as the panel shows it (nullptr before the first).
struct FrameReport {
  FrameStats stats;
  Settings settings;  // as rendered
  int width = 0, height = 0;
};

void recordFrameTime(BudgetPanelState& st, double ms);
// Returns true when `s` changed.
bool DrawBudgetPanel(BudgetPanelState& st, Settings& s, const FrameReport* last);

}  // namespace tcvol::ui
