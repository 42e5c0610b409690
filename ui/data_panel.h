#pragma once
// Opening data: a path (or builtin:NAME) field, the built-in datasets, what is shown now,
// a progress bar while a volume is loaded and its levels built, and the error of the last
// failed open (the previous volume stays).
#include <string>

#include "view/render_worker.h"

namespace tcvol::ui {

struct DataPanelState {
  char path[1024] = "";
};

// Returns true when the user asked to open `open`.
bool DrawDataPanel(DataPanelState& st, const SceneInfo& scene, bool opening, std::string& open);

}  // namespace tcvol::ui
