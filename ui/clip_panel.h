#pragma once
// The clip tab: a crop box (two sliders per world axis, fractions of the volume's extent) and
// up to six clip planes (on/off, the normal by azimuth / elevation or a preset, the offset,
// flip), and the projection (compositing, MIP, MinIP). Ctrl+drag in the view moves the
// active plane along its normal. The region itself is Settings::clip (renderer/clip_region.h).
#include <array>

#include <glm/vec3.hpp>

#include "renderer/settings.h"
#include "ui/widget_rects.h"

namespace tcvol::ui {

struct ClipPlaneSlot {
  bool on = false;
  glm::dvec3 normal{1, 0, 0};  // unit, world axes
  double d = 0;                // world units from the volume's centre
};

struct ClipPanelState {
  std::array<ClipPlaneSlot, ClipRegion::kMaxPlanes> slots{};
  int active = 0;       // the plane a Ctrl+drag moves
  bool dragging = false;  // a Ctrl+drag in the view is in progress
  ClipRegion written;   // the region as this panel last wrote or read it
};

// Draws the tab; returns true when s.clip or s.composite changed. A region set elsewhere (a
// restored state file, the command line) is taken into the slots first. halfExtent: the
// volume's box of voxel centres (the offsets' range); viewDir: the camera's ray direction
// (the "view" preset: a plane facing the viewer).
bool DrawClipPanel(ClipPanelState& st, Settings& s, const glm::dvec3& halfExtent, const glm::dvec3& viewDir);

// Ctrl + left drag in `view` (window pixels): moves the active plane (enabled) along its
// normal, the view's height for the volume's diagonal, up keeping more. Returns true when
// s.clip changed; st.dragging while the drag lasts (the view's own drag stays off then).
bool HandleClipDrag(ClipPanelState& st, Settings& s, const WidgetRect& view, const glm::dvec3& halfExtent);

}  // namespace tcvol::ui
