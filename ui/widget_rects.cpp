#include "ui/widget_rects.h"

#include <imgui.h>

namespace tcvol::ui {

namespace {
WidgetRects* gRects = nullptr;
}

void beginWidgetFrame(WidgetRects* rects) {
  gRects = rects;
  if (gRects) gRects->clear();
}

void noteItem(const char* name) {
  if (!gRects || !ImGui::IsItemVisible()) return;
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  (*gRects)[name] = {a.x, a.y, b.x, b.y};
}

void noteRect(const char* name, const WidgetRect& r) {
  if (gRects) (*gRects)[name] = r;
}

}  // namespace tcvol::ui
