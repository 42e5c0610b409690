#pragma once
// All-or-nothing output files (README.md, "Reliability"). A file is written to a unique
// temporary in the target's folder (created with O_CREAT | O_EXCL | O_NOFOLLOW, so nothing
// planted there can redirect the write; mode 0666 less the umask), every write and the close
// are checked, the data is fsync'ed, and the temporary is renamed over the target. A symlink
// at the target is replaced, not followed. On any failure the temporary is removed, the old
// file is kept, and the Error says why (the system's reason: no space left on device,
// permission denied, is a directory, file name too long).
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace tcvol {

// Throws Error unless `path` can be written as a regular file now: not empty, not a
// directory, its folder exists, is a folder and is writable, and its name is not too long.
// Commands call it for every output before the work starts.
void checkWritable(const std::string& path);

class AtomicFile {
 public:
  // Creates the temporary next to `path`; throws Error (with the reason) if it cannot.
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();  // removes the temporary unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(const void* data, std::size_t n);  // throws Error (temporary removed)
  void write(std::string_view s) { write(s.data(), s.size()); }
  // fsync, close, rename over the target. Throws Error (temporary removed, old file kept).
  void commit();
  // Closes and removes the temporary (no-op after commit).
  void discard() noexcept;
  const std::string& path() const { return path_; }
  const std::string& temporary() const { return tmp_; }

 private:
  [[noreturn]] void fail(int err);
  std::string path_, tmp_;
  int fd_ = -1;
  bool committed_ = false;
};

// One file, all or nothing.
void writeFileAtomically(const std::string& path, std::string_view bytes);

// The outputs of one command: every file is written to its temporary first; commit() then
// renames them all. If a rename fails, the targets this set already renamed are removed
// (what this run wrote) and the other temporaries too, and the Error is thrown.
class OutputSet {
 public:
  void add(const std::string& path, std::string_view bytes);
  void commit();
  std::size_t size() const { return files_.size(); }

 private:
  std::vector<std::unique_ptr<AtomicFile>> files_;
};

}  // namespace tcvol
