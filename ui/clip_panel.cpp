#include "ui/clip_panel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>
#include <imgui.h>

namespace tcvol::ui {

namespace {

void tip(const char* text) {
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

// The normal from azimuth and elevation (degrees), the convention of the camera's eye
// direction (docs/rendering-model.md section 4), and back.
glm::dvec3 normalOf(double az, double el) {
  const double a = glm::radians(az), e = glm::radians(el);
  return {std::sin(a) * std::cos(e), std::sin(e), std::cos(a) * std::cos(e)};
}
void anglesOf(const glm::dvec3& n, double& az, double& el) {
  el = glm::degrees(std::asin(std::clamp(n.y, -1.0, 1.0)));
  az = glm::degrees(std::atan2(n.x, n.z));
}

ClipRegion regionOf(const ClipPanelState& st, const ClipRegion& box) {
  ClipRegion r;
  r.lo = box.lo;
  r.hi = box.hi;
  for (const ClipPlaneSlot& p : st.slots)
    if (p.on) r.planes[r.planeCount++] = {p.normal, p.d};
  return r;
}

// A region set outside the panel: its planes become the first slots (on), the others off.
void adopt(ClipPanelState& st, const ClipRegion& r) {
  for (int k = 0; k < ClipRegion::kMaxPlanes; ++k) {
    ClipPlaneSlot& slot = st.slots[k];
    slot.on = k < r.planeCount;
    if (slot.on) {
      slot.normal = r.planes[k].normal;
      slot.d = r.planes[k].d;
    }
  }
  st.written = r;
  st.active = std::clamp(st.active, 0, ClipRegion::kMaxPlanes - 1);
}

bool cropAxis(const char* axis, double& lo, double& hi) {
  bool changed = false;
  const double zero = 0, one = 1;
  const float w = 0.5f * (ImGui::GetContentRegionAvail().x - 60);
  ImGui::SetNextItemWidth(w);
  const std::string a(axis);
  if (ImGui::SliderScalar(("##lo" + a).c_str(), ImGuiDataType_Double, &lo, &zero, &one, (a + " from %.3f").c_str())) {
    lo = std::clamp(lo, 0.0, std::max(0.0, hi - 1e-3));
    changed = true;
  }
  noteItem(("clip." + a + ".lo").c_str());
  tip("the crop box's low side on this world axis, as a fraction of the volume's extent");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(w);
  if (ImGui::SliderScalar(("##hi" + a).c_str(), ImGuiDataType_Double, &hi, &zero, &one, "to %.3f")) {
    hi = std::clamp(hi, std::min(1.0, lo + 1e-3), 1.0);
    changed = true;
  }
  noteItem(("clip." + a + ".hi").c_str());
  tip("the crop box's high side on this world axis (1: to the end)");
  return changed;
}

}  // namespace

bool DrawClipPanel(ClipPanelState& st, Settings& s, const glm::dvec3& halfExtent, const glm::dvec3& viewDir) {
  if (!(s.clip == st.written)) adopt(st, s.clip);
  bool changed = false;
  ImGui::TextDisabled("projection");
  const struct {
    const char* label;
    const char* widget;
    Composite mode;
    const char* help;
  } modes[] = {{"blend", "clip.over", Composite::Over, "the TF's colours and opacities composited along each ray"},
               {"MIP", "clip.mip", Composite::Mip,
                "maximum intensity projection: each pixel the TF's colour at the largest value along its ray\namong the values the TF makes visible (opacity > 0)"},
               {"MinIP", "clip.minip", Composite::MinIp,
                "minimum intensity projection: each pixel the TF's colour at the smallest value along its ray\namong the values the TF makes visible (opacity > 0)"}};
  for (const auto& m : modes) {
    if (&m != modes) ImGui::SameLine();
    if (ImGui::RadioButton(m.label, s.composite == m.mode) && s.composite != m.mode) {
      s.composite = m.mode;
      changed = true;
    }
    noteItem(m.widget);
    tip(m.help);
  }
  ImGui::Separator();
  ImGui::TextDisabled("crop box");
  ClipRegion box = s.clip;
  changed |= cropAxis("x", box.lo.x, box.hi.x);
  changed |= cropAxis("y", box.lo.y, box.hi.y);
  changed |= cropAxis("z", box.lo.z, box.hi.z);
  if (ImGui::Button("whole volume")) {
    box.lo = glm::dvec3(0);
    box.hi = glm::dvec3(1);
    changed = true;
  }
  noteItem("clip.reset");
  tip("crop nothing");

  ImGui::Separator();
  ImGui::TextDisabled("clip planes");
  tip("each plane keeps the side its normal points to");
  const double reach = glm::length(halfExtent);
  for (int k = 0; k < ClipRegion::kMaxPlanes; ++k) {
    ClipPlaneSlot& p = st.slots[k];
    ImGui::PushID(k);
    const std::string name = "clip.plane" + std::to_string(k + 1);
    char label[32];
    std::snprintf(label, sizeof label, "plane %d", k + 1);
    if (ImGui::Checkbox(label, &p.on)) {
      changed = true;
      if (p.on) st.active = k;
    }
    noteItem((name + ".on").c_str());
    tip("cut the volume with this plane");
    if (p.on) {
      ImGui::SameLine();
      if (ImGui::RadioButton("Ctrl+drag", st.active == k)) st.active = k;
      noteItem((name + ".active").c_str());
      tip("Ctrl + left drag in the view moves this plane along its normal");
      double az, el;
      anglesOf(p.normal, az, el);
      ImGui::PushItemWidth(ImGui::GetContentRegionAvail().x - 90);
      const double aLo = -180, aHi = 180, eLo = -90, eHi = 90;
      bool turned = ImGui::SliderScalar("azimuth", ImGuiDataType_Double, &az, &aLo, &aHi, "%.1f deg");
      noteItem((name + ".azimuth").c_str());
      tip("the normal's direction about the vertical axis (0: toward +z, 90: toward +x)");
      turned |= ImGui::SliderScalar("elevation", ImGuiDataType_Double, &el, &eLo, &eHi, "%.1f deg");
      noteItem((name + ".elevation").c_str());
      tip("the normal's angle above the horizontal plane (90: toward +y)");
      if (turned) {
        p.normal = normalOf(az, el);
        changed = true;
      }
      const double dLo = -reach, dHi = reach;
      changed |= ImGui::SliderScalar("offset", ImGuiDataType_Double, &p.d, &dLo, &dHi, "%.1f mm");
      noteItem((name + ".offset").c_str());
      tip("where the plane is: the points p with normal . p + offset >= 0 are kept\n(0: through the volume's centre)");
      ImGui::PopItemWidth();
      const struct {
        const char* label;
        glm::dvec3 n;
      } presets[] = {{"x", {1, 0, 0}}, {"y", {0, 1, 0}}, {"z", {0, 0, 1}}, {"view", -viewDir}};
      for (const auto& pr : presets) {
        if (ImGui::SmallButton(pr.label)) {
          p.normal = glm::normalize(pr.n);
          changed = true;
        }
        noteItem((name + "." + pr.label).c_str());
        tip("the normal along this world axis (view: toward the viewer, a cut facing you)");
        ImGui::SameLine();
      }
      if (ImGui::SmallButton("flip")) {
        p.normal = -p.normal;
        p.d = -p.d;
        changed = true;
      }
      noteItem((name + ".flip").c_str());
      tip("keep the other side of the same plane");
    }
    ImGui::PopID();
  }
  if (changed) {
    s.clip = regionOf(st, box);
    st.written = s.clip;
  }
  return changed;
}

bool HandleClipDrag(ClipPanelState& st, Settings& s, const WidgetRect& view, const glm::dvec3& halfExtent) {
  ImGuiIO& io = ImGui::GetIO();
  if (!(s.clip == st.written)) adopt(st, s.clip);
  ClipPlaneSlot& p = st.slots[st.active];
  if (!st.dragging) {
    const bool inside = io.MousePos.x >= view.x0 && io.MousePos.x < view.x1 && io.MousePos.y >= view.y0 && io.MousePos.y < view.y1;
    if (inside && !io.WantCaptureMouse && io.KeyCtrl && p.on && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) st.dragging = true;
    return false;
  }
  if (!io.MouseDown[ImGuiMouseButton_Left]) {
    st.dragging = false;
    return false;
  }
  const double dy = io.MouseDelta.y;
  if (dy == 0 || !std::isfinite(dy) || view.y1 <= view.y0) return false;
  const double reach = glm::length(halfExtent);
  p.d = std::clamp(p.d - dy / (view.y1 - view.y0) * 2 * reach, -reach, reach);
  s.clip = regionOf(st, s.clip);
  st.written = s.clip;
  return true;
}

}  // namespace tcvol::ui
