#pragma once
// The transfer-function editor: the opacity as a piecewise-linear curve over the volume's
// histogram (linear or log counts); click to add a point, drag to move it, right-click to
// delete it; colours from the presets; save / load TF files.
#include <string>
#include <vector>

#include "renderer/transfer_function.h"

namespace tcvol::ui {

struct TfEditorState {
  int selected = -1, dragging = -1;
  bool logScale = true;
  int preset = 0;
  char path[512] = "edited.tf";
  std::string message;  // outcome of the last save / load
  bool messageIsError = false;
};

// The preset box shows `name` (the volume's preset) when it is one of the presets.
void selectPreset(TfEditorState& st, const std::string& name);

// Returns true when `tf` changed.
bool DrawTfEditor(TfEditorState& st, TransferFunction& tf, const std::vector<double>& histogram);

}  // namespace tcvol::ui
