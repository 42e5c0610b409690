#include "ui/overlays.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <imgui.h>

#include "view/tracker.h"

namespace tcvol::ui {

namespace {

ImU32 grey(int v, int a = 255) { return IM_COL32(v, v, v, a); }

void drawAxes(ImDrawList* list, const WidgetRect& r, const OverlayInput& in) {
  if (!in.axes.known) return;
  const float radius = 26;
  const ImVec2 c(r.x0 + radius + 14, r.y1 - radius - 14);
  const auto labels = axisLabels(in.axes, cameraBasis(in.camera));
  // Those pointing away first, so the near ones are drawn over them.
  for (int pass = 0; pass < 2; ++pass)
    for (const AxisLabel& l : labels) {
      if (l.towardViewer != (pass == 1)) continue;
      const ImVec2 e(c.x + radius * static_cast<float>(l.x), c.y + radius * static_cast<float>(l.y));
      list->AddLine(c, e, grey(l.towardViewer ? 230 : 110), l.towardViewer ? 2.f : 1.f);
      const char text[2] = {l.letter, 0};
      const ImVec2 ts = ImGui::CalcTextSize(text);
      const ImVec2 at(c.x + (radius + 7) * static_cast<float>(l.x) - 0.5f * ts.x, c.y + (radius + 7) * static_cast<float>(l.y) - 0.5f * ts.y);
      list->AddText(at, l.towardViewer ? IM_COL32(255, 230, 120, 255) : grey(150), text);
    }
}

void drawScaleBar(ImDrawList* list, const WidgetRect& r, const OverlayInput& in) {
  if (in.renderWidth < 1 || in.renderHeight < 1) return;
  const Camera cam = Camera::make(in.camera, in.halfExtent, in.renderWidth, in.renderHeight);
  const double screenPerPixel = (r.x1 - r.x0) / in.renderWidth;
  const double mmPerScreen = cam.scale / screenPerPixel;
  if (!(mmPerScreen > 0) || !std::isfinite(mmPerScreen)) return;
  const double mm = niceLength(80 * mmPerScreen);
  const float len = static_cast<float>(mm / mmPerScreen);
  const float x1 = r.x1 - 14, x0 = x1 - len, y = r.y1 - 16;
  list->AddLine(ImVec2(x0, y), ImVec2(x1, y), grey(230), 2.f);
  list->AddLine(ImVec2(x0, y - 4), ImVec2(x0, y + 4), grey(230), 2.f);
  list->AddLine(ImVec2(x1, y - 4), ImVec2(x1, y + 4), grey(230), 2.f);
  char text[32];
  std::snprintf(text, sizeof text, mm >= 1 ? "%.0f mm" : "%.2g mm", mm);
  const ImVec2 ts = ImGui::CalcTextSize(text);
  list->AddText(ImVec2(0.5f * (x0 + x1 - ts.x), y - 6 - ts.y), grey(230), text);
}

void drawColourBar(ImDrawList* list, const WidgetRect& r, const OverlayInput& in) {
  if (!in.tf) return;
  const float w = 12, h = std::min(160.f, 0.45f * (r.y1 - r.y0));
  const float x0 = r.x1 - w - 14, y1 = r.y0 + 28 + h, y0 = r.y0 + 28;
  constexpr int kSteps = 64;
  for (int i = 0; i < kSteps; ++i) {
    const double v = (i + 0.5) / kSteps;  // bottom: the window's low end
    const auto c = in.tf->eval(v);
    const float ya = y1 - h * (i + 1) / kSteps, yb = y1 - h * i / kSteps;
    // Colour at the TF's opacity over black, and the opacity as a white tick to the left.
    const float a = static_cast<float>(std::clamp(c[3], 0.0, 1.0));
    const auto ch = [&](double x) { return static_cast<int>(std::lround(255 * std::clamp(x, 0.0, 1.0) * (0.25 + 0.75 * a))); };
    list->AddRectFilled(ImVec2(x0, ya), ImVec2(x0 + w, yb), IM_COL32(ch(c[0]), ch(c[1]), ch(c[2]), 255));
    list->AddRectFilled(ImVec2(x0 - 2 - 8 * a, ya), ImVec2(x0 - 2, yb), grey(200, 160));
  }
  list->AddRect(ImVec2(x0, y0), ImVec2(x0 + w, y1), grey(160));
  char lo[32], hi[32];
  std::snprintf(lo, sizeof lo, "%.4g", in.windowLo);
  std::snprintf(hi, sizeof hi, "%.4g", in.windowHi);
  list->AddText(ImVec2(x0 + w - ImGui::CalcTextSize(hi).x, y0 - ImGui::GetTextLineHeight() - 2), grey(200), hi);
  list->AddText(ImVec2(x0 + w - ImGui::CalcTextSize(lo).x, y1 + 2), grey(200), lo);
}

}  // namespace

void DrawOverlays(ImDrawList* list, const WidgetRect& image, const OverlayInput& in) {
  drawAxes(list, image, in);
  drawScaleBar(list, image, in);
  drawColourBar(list, image, in);
}

}  // namespace tcvol::ui
