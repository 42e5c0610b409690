#pragma once
// What is drawn over the rendered image (docs/viewer.md, "Orientation"): the patient axes
// (L/R, A/P, S/I) in a corner, a scale bar in millimetres, and a colour bar of the TF over
// the value window. Drawn by the UI only: screenshots of the image alone leave them out.
#include "renderer/camera.h"
#include "renderer/transfer_function.h"
#include "view/orientation.h"
#include "ui/widget_rects.h"

struct ImDrawList;

namespace tcvol::ui {

struct OverlayInput {
  PatientAxes axes;
  CameraParams camera;     // of the frame shown
  int renderWidth = 0, renderHeight = 0;  // its size in pixels
  glm::dvec3 halfExtent{0.5};
  const TransferFunction* tf = nullptr;
  double windowLo = 0, windowHi = 1;
};

// `image`: where the frame is drawn on screen.
void DrawOverlays(ImDrawList* list, const WidgetRect& image, const OverlayInput& in);

}  // namespace tcvol::ui
