#pragma once
// tcvol view: a GLFW window (OpenGL 3.3 core), or with --headless (or when no display is
// there) an OSMesa offscreen context drawing the same UI. docs/viewer.md has the controls.
#include "view/view_options.h"

namespace tcvol {

int runViewer(const ViewOptions& opt);

}  // namespace tcvol
