#pragma once
// A file browser for the data panel (Debian 12 packages no native file dialog library that
// works with GLFW + ImGui without GTK: docs/viewer.md, "Data"): a modal window listing one
// folder (view/file_listing.h): folders first, then the files a reader claims by their
// ending ("all files" shows the rest), a parent button, and the keyboard: up / down select,
// Enter opens the selection (a folder is entered), Backspace goes to the parent folder,
// Escape closes. "open folder" opens the folder shown itself (a DICOM series).
#include <string>

#include "view/file_listing.h"

namespace tcvol::ui {

struct FileBrowserState {
  bool open = false;      // shown (the modal is opened on the next draw)
  bool justOpened = false;
  bool allFiles = false, hidden = false;
  FolderListing listing;
  int selected = -1;      // in listing.entries
};

// Opens the browser at the folder of `near` (a file or folder name; "" or a name that does
// not exist: the working directory).
void openFileBrowser(FileBrowserState& st, const std::string& near);
// Draws it when open; returns true when the user picked `picked` (a file, or a folder with
// "open folder"); the browser is closed then.
bool DrawFileBrowser(FileBrowserState& st, std::string& picked);

}  // namespace tcvol::ui
