#include "ui/tracker_panel.h"

#include <algorithm>
#include <cmath>

#include <imgui.h>

#include "ui/widget_rects.h"

namespace tcvol::ui {

namespace {

bool dragDouble(const char* label, const char* widget, double& v, double speed, double lo, double hi, const char* fmt) {
  const bool changed = ImGui::DragScalar(label, ImGuiDataType_Double, &v, static_cast<float>(speed), &lo, &hi, fmt,
                                         ImGuiSliderFlags_AlwaysClamp);
  noteItem(widget);
  return changed;
}

// The x/y pad: the marker follows the mouse while the pad is held; its radius shows z.
bool drawPad(TrackerPose& pose) {
  const float w = ImGui::GetContentRegionAvail().x, h = std::round(w * 0.5f);
  ImGui::InvisibleButton("##pad", ImVec2(w, h));
  noteItem("tracker.pad");
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  const ImVec2 c((a.x + b.x) * 0.5f, (a.y + b.y) * 0.5f);
  bool changed = false;
  ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsItemActive()) {
    const double x = std::clamp((io.MousePos.x - c.x) / (0.5 * w), -1.0, 1.0);
    const double y = std::clamp(-(io.MousePos.y - c.y) / (0.5 * h), -1.0, 1.0);
    if (x != pose.x || y != pose.y) {
      pose.x = x;
      pose.y = y;
      changed = true;
    }
  }
  if (ImGui::IsItemHovered() && io.MouseWheel != 0 && std::isfinite(io.MouseWheel)) {
    pose.z = std::clamp(pose.z + 0.05 * io.MouseWheel, -1.0, 1.0);
    changed = true;
  }
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(a, b, IM_COL32(30, 34, 40, 255));
  dl->AddRect(a, b, IM_COL32(110, 110, 120, 255));
  dl->AddLine(ImVec2(c.x, a.y), ImVec2(c.x, b.y), IM_COL32(70, 70, 80, 255));
  dl->AddLine(ImVec2(a.x, c.y), ImVec2(b.x, c.y), IM_COL32(70, 70, 80, 255));
  const ImVec2 m(c.x + static_cast<float>(pose.x) * 0.5f * w, c.y - static_cast<float>(pose.y) * 0.5f * h);
  dl->AddCircleFilled(m, 4.f + 3.f * static_cast<float>(pose.z + 1), IM_COL32(240, 170, 60, 255));
  dl->AddText(ImVec2(a.x + 4, a.y + 2), IM_COL32(150, 150, 160, 255), "x/y pad (wheel: z)");
  return changed;
}

// The trackball: an arcball drag turns the pose; the volume's axes are drawn projected.
bool drawBall(TrackerPanelState& st, TrackerPose& pose, float d) {
  ImGui::InvisibleButton("##ball", ImVec2(d, d));
  noteItem("tracker.ball");
  const ImVec2 a = ImGui::GetItemRectMin();
  const ImVec2 c(a.x + 0.5f * d, a.y + 0.5f * d);
  const float r = 0.5f * d - 2;
  ImGuiIO& io = ImGui::GetIO();
  bool changed = false;
  if (ImGui::IsItemActivated()) {
    st.lastBallX = io.MousePos.x;
    st.lastBallY = io.MousePos.y;
  } else if (ImGui::IsItemActive() && (io.MousePos.x != st.lastBallX || io.MousePos.y != st.lastBallY)) {
    const glm::dvec2 from((st.lastBallX - c.x) / r, -(st.lastBallY - c.y) / r);
    const glm::dvec2 to((io.MousePos.x - c.x) / r, -(io.MousePos.y - c.y) / r);
    pose = rotatePose(pose, arcball(from, to));
    st.lastBallX = io.MousePos.x;
    st.lastBallY = io.MousePos.y;
    changed = true;
  }
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddCircleFilled(c, r, IM_COL32(30, 34, 40, 255), 48);
  dl->AddCircle(c, r, IM_COL32(110, 110, 120, 255), 48);
  const glm::dmat3 m = rotationYXZ(pose.yaw, pose.pitch, pose.roll);
  const ImU32 colours[3] = {IM_COL32(230, 80, 80, 255), IM_COL32(80, 210, 80, 255), IM_COL32(90, 140, 250, 255)};
  for (int axis = 0; axis < 3; ++axis) {
    const glm::dvec3 e = m[axis];  // the volume's axis in camera coordinates
    const ImVec2 tip(c.x + static_cast<float>(e.x) * r * 0.85f, c.y - static_cast<float>(e.y) * r * 0.85f);
    dl->AddLine(c, tip, colours[axis], e.z >= 0 ? 2.5f : 1.0f);
  }
  return changed;
}

}  // namespace

bool DrawTrackerPanel(TrackerPanelState& st, TrackerPose& pose) {
  bool changed = drawPad(pose);
  ImGui::SetNextItemWidth(-1);
  double z = pose.z;
  const double lo = -1, hi = 1;
  if (ImGui::SliderScalar("##zslider", ImGuiDataType_Double, &z, &lo, &hi, "z (toward you) %.2f")) {
    pose.z = z;
    changed = true;
  }
  noteItem("tracker.z");

  const float ball = 104;
  changed |= drawBall(st, pose, ball);
  ImGui::SameLine();
  ImGui::BeginGroup();
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x - 40);
  changed |= dragDouble("yaw", "tracker.yaw", pose.yaw, 0.5, -180, 180, "%.1f");
  changed |= dragDouble("pitch", "tracker.pitch", pose.pitch, 0.5, -90, 90, "%.1f");
  changed |= dragDouble("roll", "tracker.roll", pose.roll, 0.5, -180, 180, "%.1f");
  changed |= dragDouble("x", "tracker.x", pose.x, 0.01, -1, 1, "%.3f");
  ImGui::PopItemWidth();
  ImGui::EndGroup();
  ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x * 0.5f - 30);
  changed |= dragDouble("y", "tracker.y", pose.y, 0.01, -1, 1, "%.3f");
  ImGui::SameLine();
  changed |= dragDouble("z", "tracker.zfield", pose.z, 0.01, -1, 1, "%.3f");
  ImGui::PopItemWidth();
  if (ImGui::Button("Reset tracker")) {
    pose = TrackerPose{};
    changed = true;
  }
  noteItem("tracker.reset");
  return changed;
}

}  // namespace tcvol::ui
