#pragma once
// Opening data: a path (or builtin:NAME) field with a file browser (ui/file_browser.h), the
// built-in datasets, the recent files (view/recent_files.h), what is shown now, the open's
// phases with a cancel button (the volume shown stays), the levels still being built in
// the background, and the error of the last failed open (the previous volume stays).
#include <string>
#include <vector>

#include "view/render_worker.h"
#include "ui/file_browser.h"

namespace tcvol::ui {

struct DataPanelState {
  char path[1024] = "";
  FileBrowserState browser;
};

struct DataPanelActions {
  std::string open;     // the user asked to open this ("" none)
  bool cancel = false;  // ... to cancel the open under way
};

// Returns true when the user asked to open act.open.
bool DrawDataPanel(DataPanelState& st, const SceneInfo& scene, bool opening, const std::vector<std::string>& recent,
                   DataPanelActions& act);

}  // namespace tcvol::ui
