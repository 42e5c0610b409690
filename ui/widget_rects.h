#pragma once
// Screen rectangles of named widgets, recorded while the panels are drawn, so that scripted
// events can address "@tracker.pad 0.5 0.5" and tests can crop what a widget shows.
#include <map>
#include <string>

namespace tcvol::ui {

struct WidgetRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};
using WidgetRects = std::map<std::string, WidgetRect>;

// The registry the following noteItem() calls fill (cleared here); nullptr: none.
void beginWidgetFrame(WidgetRects* rects);
// Records ImGui's last item (if it is visible) under `name`.
void noteItem(const char* name);
void noteRect(const char* name, const WidgetRect& r);

}  // namespace tcvol::ui
