#pragma once
// One folder's contents for the viewer's file browser (ui/file_browser.h): folders first,
// then the files a reader claims by their ending (io/format_registry.h), each group in
// case-insensitive name order. No GL here: tested directly.
#include <string>
#include <vector>

namespace tcvol {

struct FolderEntry {
  std::string name;
  bool folder = false;
};

struct FolderListing {
  std::string folder;  // absolute, normalised
  std::vector<FolderEntry> entries;
  std::string error;   // the folder could not be read (the entries are empty)
};

// allFiles: every file, not only the registry's endings; hidden: names starting with '.'.
// Entries that cannot be examined (a dangling link) are left out.
FolderListing listFolder(const std::string& folder, bool allFiles = false, bool hidden = false);
// Whether a reader of the registry claims the file name by its ending.
bool isVolumeFileName(const std::string& name);
// The folder above (itself at the root).
std::string parentFolder(const std::string& folder);

}  // namespace tcvol
