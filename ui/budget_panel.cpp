#include "ui/budget_panel.h"

#include <algorithm>
#include <cstdio>
#include <thread>

#include <imgui.h>

#include "ui/widget_rects.h"

namespace tcvol::ui {

void recordFrameTime(BudgetPanelState& st, double ms) {
  st.history.push_back(static_cast<float>(ms));
  if (static_cast<int>(st.history.size()) > st.capacity) st.history.erase(st.history.begin());
}

namespace {
void tip(const char* text) {
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}
bool checkbox(const char* label, const char* widget, bool& v, const char* help) {
  const bool c = ImGui::Checkbox(label, &v);
  noteItem(widget);
  tip(help);
  return c;
}
void section(const char* title) {
  ImGui::Separator();
  ImGui::TextDisabled("%s", title);
}

// What the controller chose for the last frame, and what it is doing (compact: the panel
// must fit a small window).
void drawChoice(const FrameReport& last, const WorkerReport& worker, bool timeCritical) {
  const FrameStats& f = last.stats;
  ImGui::Text("took %.1f ms (expected %.1f)", f.ms, f.predictedMs);
  noteItem("budget.measured");
  tip("the last frame's render time, and what the controller predicted for it");
  ImGui::Text("detail %d of %d  pixel %.2gx  step %.2f", f.level, worker.levels - 1, last.downsample,
              last.settings.effectiveStep());
  noteItem("budget.choice");
  tip("detail: the level of detail (0 = full resolution, higher = coarser copies of the volume)\n"
      "pixel: the image's sample distance (1 = every pixel cast, 2 = every other, upscaled)\n"
      "step: the sample step along a ray, in voxel spacings");
  char state[64];
  if (!timeCritical) std::snprintf(state, sizeof state, "fixed level");
  else if (worker.idle) std::snprintf(state, sizeof state, "%s", last.final ? "idle, full quality" : "idle");
  else if (worker.refineProgress > 0)
    std::snprintf(state, sizeof state, "sharpening %.0f%%", 100 * worker.refineProgress);
  else std::snprintf(state, sizeof state, "%s%s", last.kind == FrameKind::Refine ? "sharpening" : "moving",
                     last.final ? ", full quality" : "");
  // The expected error is in the front's units: the RMSE against the full-quality frame
  // measured at calibration, interpolated for the candidate (docs/lod.md, section 4).
  if (last.expectedError >= 0) ImGui::Text("%s  error %.4f", state, last.expectedError);
  else ImGui::TextUnformatted(state);
  noteItem("budget.state");
  tip("error: the expected difference (RMSE) from the full-quality image, as measured when the volume was opened");
  // The image's size always; the work of the frame only when it rendered something.
  if (f.castPixels > 0) {
    const double spp = static_cast<double>(f.samples) / f.castPixels;
    ImGui::Text("%dx%d  %.1f samples/pixel", last.width, last.height, spp);
    tip("samples along a ray per cast pixel, over the pixels the volume covers");
  } else {
    ImGui::Text("%dx%d", last.width, last.height);
  }
}

void drawPlot(const BudgetPanelState& st, double budgetMs) {
  const float top = std::max(static_cast<float>(budgetMs) * 1.5f, *std::max_element(st.history.begin(), st.history.end()));
  char overlay[64];
  std::snprintf(overlay, sizeof overlay, "frame ms (budget %.0f)", budgetMs);
  ImGui::PlotLines("##frametimes", st.history.data(), static_cast<int>(st.history.size()), 0, overlay, 0.f, top,
                   ImVec2(ImGui::GetContentRegionAvail().x, 40));
  noteItem("budget.plot");
  // The budget as a line across the plot.
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  const float y = b.y - (b.y - a.y) * static_cast<float>(budgetMs) / top;
  ImGui::GetWindowDrawList()->AddLine(ImVec2(a.x, y), ImVec2(b.x, y), IM_COL32(240, 90, 90, 200));
}

}  // namespace

bool DrawBudgetPanel(BudgetPanelState& st, Settings& s, const FrameReport* last, const WorkerReport& worker) {
  bool changed = false;
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x - 110);
  changed |= checkbox("time-critical", "budget.timecritical", st.timeCritical,
                      "on: each frame fits the budget (coarser while moving, sharpening when still)\noff: always the level of detail set here");
  // Time-critical off: this fixed level instead of the controller's choice.
  ImGui::SameLine();
  ImGui::BeginDisabled(st.timeCritical);
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 50);
  s.level = std::clamp(s.level, 0, std::max(0, worker.levels - 1));
  changed |= ImGui::SliderInt("detail", &s.level, 0, std::max(0, worker.levels - 1));
  noteItem("budget.level");
  tip("level of detail: 0 = full resolution, higher = coarser and faster");
  ImGui::EndDisabled();
  ImGui::BeginDisabled(!st.timeCritical);
  // Logarithmic: 1 ms and 1 s are both a drag away, with the usual 10-100 ms in the middle.
  const double bLo = 1, bHi = 1000;
  changed |= ImGui::SliderScalar("budget (ms)", ImGuiDataType_Double, &s.budgetMs, &bLo, &bHi, "%.0f",
                                 ImGuiSliderFlags_Logarithmic);
  noteItem("budget.slider");
  tip("the time one frame may take while you move the view");
  ImGui::EndDisabled();
  ImGui::Text("frame budget: %.0f ms (%.1f fps)", s.budgetMs, s.budgetMs > 0 ? 1000.0 / s.budgetMs : 0.0);
  noteItem("budget.value");
  if (last) drawChoice(*last, worker, st.timeCritical);
  else ImGui::TextUnformatted("no frame yet");
  if (!st.history.empty()) drawPlot(st, s.budgetMs);

  section("speed-ups");
  changed |= checkbox("samples on voxel layers", "budget.optimal", s.optimalInterpolation,
                      "take ray samples on the volume's slices (bilinear there instead of trilinear)");
  changed |= checkbox("skip smooth stretches", "budget.adaptive", s.adaptiveDepth,
                      "interpolate between samples that differ less than the smoothness limit");
  changed |= checkbox("skip empty space", "budget.emptyskip", s.emptySkip, "jump over cells the TF makes transparent");
  changed |= checkbox("vector instructions", "budget.simd", s.simd, "interpolate value and gradient with CPU vector instructions (SIMD)");
  changed |= ImGui::SliderInt("pixel block", &s.imageRegion, 1, 8);
  noteItem("budget.region");
  tip("adaptive image sampling: cast the corners of blocks this many pixels wide and fill in\n"
      "where the colours differ less than the colour limit (1: every pixel)");
  const double zero = 0, one = 1;
  changed |= ImGui::SliderScalar("smoothness limit", ImGuiDataType_Double, &s.densityThreshold, &zero, &one, "%.3f");
  tip("skip smooth stretches: the largest value difference interpolated over");
  changed |= ImGui::SliderScalar("colour limit", ImGuiDataType_Double, &s.colorThreshold, &zero, &one, "%.3f");
  tip("pixel block: the largest colour difference filled in");

  section("sampling");
  changed |= checkbox("shading", "budget.shading", s.shading, "lighting from the viewer's position (S)");
  changed |= checkbox("pre-integrated", "budget.preintegrate", s.preintegrate,
                      "classify the stretch between two samples, not the samples alone: keeps thin TF bands at larger steps");
  int mode = s.mode == RenderMode::Brute ? 1 : 0;
  if (ImGui::Combo("mode", &mode, "fast\0brute\0")) {
    s.mode = mode ? RenderMode::Brute : RenderMode::Fast;
    changed = true;
  }
  const double stepLo = 0, stepHi = 4, ertLo = 0.5;
  tip("fast: skips what the TF hides; brute: samples every ray from end to end");
  changed |= ImGui::SliderScalar("ray step", ImGuiDataType_Double, &s.step, &stepLo, &stepHi, s.step > 0 ? "%.3f" : "default");
  tip("the distance between samples along a ray, in voxel spacings (smaller: finer, slower)");
  changed |= ImGui::SliderScalar("stop at opacity", ImGuiDataType_Double, &s.ert, &ertLo, &one, "%.3f");
  tip("early ray termination: a ray stops once it is this opaque");
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  changed |= ImGui::SliderInt("threads", &s.threads, 0, cores, s.threads == 0 ? "all" : "%d");
  noteItem("budget.threads");
  tip("CPU threads that render (all: every core)");
  ImGui::PopItemWidth();
  return changed;
}

}  // namespace tcvol::ui
