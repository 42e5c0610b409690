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
bool checkbox(const char* label, const char* widget, bool& v) {
  const bool c = ImGui::Checkbox(label, &v);
  noteItem(widget);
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
  ImGui::Text("measured %.1f ms  predicted %.1f ms", f.ms, f.predictedMs);
  noteItem("budget.measured");
  ImGui::Text("level %d/%d  d %.2g  step %.2f  region %d", f.level, worker.levels - 1, last.downsample,
              last.settings.effectiveStep(), last.settings.imageRegion);
  noteItem("budget.choice");
  char state[64];
  if (!timeCritical) std::snprintf(state, sizeof state, "fixed level");
  else if (worker.idle) std::snprintf(state, sizeof state, "%s", last.final ? "idle, full quality" : "idle");
  else if (worker.refineProgress > 0)
    std::snprintf(state, sizeof state, "sharpening %.0f%%", 100 * worker.refineProgress);
  else std::snprintf(state, sizeof state, "%s%s", frameKindName(last.kind), last.final ? ", full quality" : "");
  // The expected error is in the front's units: the RMSE against the full-quality frame
  // measured at calibration, interpolated for the candidate (docs/lod.md, section 4).
  if (last.expectedError >= 0) ImGui::Text("%s  error %.4f", state, last.expectedError);
  else ImGui::TextUnformatted(state);
  noteItem("budget.state");
  const double spp = f.castPixels ? static_cast<double>(f.samples) / f.castPixels : 0.0;
  ImGui::Text("%dx%d  spp %.1f  cells %llu", last.width, last.height, spp, static_cast<unsigned long long>(f.boundaryCells));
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
  changed |= checkbox("time-critical", "budget.timecritical", st.timeCritical);
  // Time-critical off: this fixed level instead of the controller's choice.
  ImGui::SameLine();
  ImGui::BeginDisabled(st.timeCritical);
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 50);
  s.level = std::clamp(s.level, 0, std::max(0, worker.levels - 1));
  changed |= ImGui::SliderInt("level", &s.level, 0, std::max(0, worker.levels - 1));
  noteItem("budget.level");
  ImGui::EndDisabled();
  ImGui::BeginDisabled(!st.timeCritical);
  // Logarithmic: 1 ms and 1 s are both a drag away, with the usual 10-100 ms in the middle.
  const double bLo = 1, bHi = 1000;
  changed |= ImGui::SliderScalar("budget (ms)", ImGuiDataType_Double, &s.budgetMs, &bLo, &bHi, "%.0f",
                                 ImGuiSliderFlags_Logarithmic);
  noteItem("budget.slider");
  ImGui::EndDisabled();
  ImGui::Text("frame budget: %.0f ms (%.1f fps)", s.budgetMs, s.budgetMs > 0 ? 1000.0 / s.budgetMs : 0.0);
  noteItem("budget.value");
  if (last) drawChoice(*last, worker, st.timeCritical);
  else ImGui::TextUnformatted("no frame yet");
  if (!st.history.empty()) drawPlot(st, s.budgetMs);

  section("accelerations");
  changed |= checkbox("optimal interpolation", "budget.optimal", s.optimalInterpolation);
  changed |= checkbox("adaptive depth", "budget.adaptive", s.adaptiveDepth);
  changed |= checkbox("empty-space skip", "budget.emptyskip", s.emptySkip);
  changed |= checkbox("SIMD", "budget.simd", s.simd);
  changed |= ImGui::SliderInt("image region", &s.imageRegion, 1, 8);
  noteItem("budget.region");
  const double zero = 0, one = 1;
  changed |= ImGui::SliderScalar("density thr.", ImGuiDataType_Double, &s.densityThreshold, &zero, &one, "%.3f");
  changed |= ImGui::SliderScalar("colour thr.", ImGuiDataType_Double, &s.colorThreshold, &zero, &one, "%.3f");

  section("sampling");
  changed |= checkbox("shading", "budget.shading", s.shading);
  int mode = s.mode == RenderMode::Brute ? 1 : 0;
  if (ImGui::Combo("mode", &mode, "fast\0brute\0")) {
    s.mode = mode ? RenderMode::Brute : RenderMode::Fast;
    changed = true;
  }
  const double stepLo = 0, stepHi = 4, ertLo = 0.5;
  changed |= ImGui::SliderScalar("step (L0)", ImGuiDataType_Double, &s.step, &stepLo, &stepHi, s.step > 0 ? "%.3f" : "default");
  changed |= ImGui::SliderScalar("ert", ImGuiDataType_Double, &s.ert, &ertLo, &one, "%.3f");
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  changed |= ImGui::SliderInt("threads", &s.threads, 0, cores, s.threads == 0 ? "all" : "%d");
  noteItem("budget.threads");
  ImGui::PopItemWidth();
  return changed;
}

}  // namespace tcvol::ui
