#include "ui/view_input.h"

#include <algorithm>
#include <cmath>

#include <imgui.h>

namespace tcvol::ui {

bool HandleViewInput(ViewInputState& st, CameraParams& base, const TrackerPose& pose, const WidgetRect& view,
                     double imageScale, bool& reset) {
  ImGuiIO& io = ImGui::GetIO();
  const bool inside = io.MousePos.x >= view.x0 && io.MousePos.x < view.x1 && io.MousePos.y >= view.y0 && io.MousePos.y < view.y1;
  bool changed = false;
  if (st.dragButton < 0 && inside && !io.WantCaptureMouse) {
    if (ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Left)) {
      reset = true;
      return true;
    }
    for (int b = 0; b < 3; ++b)
      if (ImGui::IsMouseClicked(b)) st.dragButton = b;
    if (io.MouseWheel != 0 && std::isfinite(io.MouseWheel)) {
      base.zoom = std::clamp(base.zoom * std::pow(1.1, io.MouseWheel), 0.05, 50.0);
      changed = true;
    }
  }
  if (st.dragButton < 0) return changed;
  if (!io.MouseDown[st.dragButton]) {
    st.dragButton = -1;
    return changed;
  }
  const ImVec2 d = io.MouseDelta;
  if (d.x == 0 && d.y == 0) return changed;
  const double cx = 0.5 * (view.x0 + view.x1), cy = 0.5 * (view.y0 + view.y1);
  const double r = 0.5 * std::min(view.x1 - view.x0, view.y1 - view.y0);
  switch (st.dragButton) {
    case 0: {
      // The volume follows the drag on screen, whatever the tracker's turn R:
      // the base camera turns by R^T delta R.
      const glm::dvec2 from((io.MousePos.x - d.x - cx) / r, -(io.MousePos.y - d.y - cy) / r);
      const glm::dvec2 to((io.MousePos.x - cx) / r, -(io.MousePos.y - cy) / r);
      const glm::dmat3 rt = rotationYXZ(pose.yaw, pose.pitch, pose.roll);
      base = rotateCamera(base, glm::transpose(rt) * arcball(from, to) * rt);
      break;
    }
    // Gentle: 100 pixels of drag zoom by 1.5x.
    case 1: base.zoom = std::clamp(base.zoom * std::exp(-0.004 * d.y), 0.05, 50.0); break;
    case 2:
      base.panX += d.x * imageScale;
      base.panY += d.y * imageScale;
      break;
  }
  return true;
}

}  // namespace tcvol::ui
