#pragma once
// The files the viewer opened last (newest first, at most kMaxRecent, no repeats), kept
// between sessions in a small text file: $XDG_STATE_HOME/tcvol/recent-files, else
// ~/.local/state/tcvol/recent-files (docs/viewer.md, "Data"). Written all or nothing
// (renderer/atomic_file.h); a broken file is ignored with a warning, never an error.
#include <cstddef>
#include <string>
#include <vector>

namespace tcvol {

inline constexpr std::size_t kMaxRecent = 10;

class RecentFiles {
 public:
  // `file`: where the list is kept ("" keeps nothing between sessions).
  explicit RecentFiles(std::string file = "") : file_(std::move(file)) {}
  // The default place ("" when neither XDG_STATE_HOME nor HOME is set).
  static std::string defaultFile();

  // Reads the file. A missing file is an empty list; a broken one (no header line, a line
  // over 4096 bytes, a NUL byte, more than 1 MB) leaves the list empty and returns a
  // one-line warning ("" when all is well).
  std::string load();
  // `spec` to the front (files and folders made absolute; `builtin:` names are not kept);
  // an earlier copy is dropped, the oldest past kMaxRecent too. A name with a line break
  // cannot be stored and is left out.
  void add(const std::string& spec);
  // Writes the list (creating the folder); returns a one-line warning on failure.
  std::string save() const;
  const std::vector<std::string>& entries() const { return entries_; }
  const std::string& file() const { return file_; }

 private:
  std::string file_;
  std::vector<std::string> entries_;
};

}  // namespace tcvol
