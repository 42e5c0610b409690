#include "renderer/atomic_file.h"

#include <fcntl.h>
#include <limits.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>

#include "renderer/error.h"

namespace tcvol {

namespace {

namespace fs = std::filesystem;

std::string folderOf(const std::string& path) {
  const fs::path parent = fs::path(path).parent_path();
  return parent.empty() ? std::string(".") : parent.string();
}

std::string reason(int err) { return std::strerror(err); }

[[noreturn]] void cannotWrite(const std::string& path, const std::string& why) {
  throw Error("cannot write '" + path + "': " + why);
}

// Six characters of a short name (the target may itself be 255 characters long, the most a
// folder entry allows, so the temporary is not named after it).
std::string uniqueSuffix() {
  static std::atomic<unsigned long long> counter{0};
  static const char kAlphabet[] = "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789";
  unsigned long long x = static_cast<unsigned long long>(std::chrono::steady_clock::now().time_since_epoch().count());
  x ^= static_cast<unsigned long long>(::getpid()) << 32;
  x += 0x9E3779B97F4A7C15ull * (++counter);
  std::string s;
  for (int i = 0; i < 6; ++i) {
    x ^= x >> 31;
    x *= 0xBF58476D1CE4E5B9ull;
    s += kAlphabet[(x >> 40) % 62];
  }
  return s;
}

}  // namespace

void checkWritable(const std::string& path) {
  if (path.empty()) throw Error("an output file name is empty");
  const std::string name = fs::path(path).filename().string();
  if (name.empty() || name == "." || name == "..") cannotWrite(path, "it names a folder, not a file");
  if (name.size() > NAME_MAX) cannotWrite(path, reason(ENAMETOOLONG));
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode)) cannotWrite(path, "it is a directory");
  const std::string dir = folderOf(path);
  if (::stat(dir.c_str(), &st) != 0) {
    const int err = errno;
    if (err == ENOENT) cannotWrite(path, "folder '" + dir + "' does not exist");
    cannotWrite(path, "folder '" + dir + "': " + reason(err));
  }
  if (!S_ISDIR(st.st_mode)) cannotWrite(path, "'" + dir + "' is not a folder");
  if (::access(dir.c_str(), W_OK | X_OK) != 0) cannotWrite(path, "folder '" + dir + "': " + reason(errno));
}

AtomicFile::AtomicFile(const std::string& path) : path_(path) {
  checkWritable(path);
  const fs::path dir = fs::path(path).parent_path();
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::string name = ".tcvol-" + uniqueSuffix();
    tmp_ = dir.empty() ? name : (dir / name).string();
    fd_ = ::open(tmp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd_ >= 0) return;
    if (errno != EEXIST) {
      const int err = errno;
      tmp_.clear();
      cannotWrite(path, reason(err));
    }
  }
  tmp_.clear();
  cannotWrite(path, "no unique temporary name in its folder");
}

AtomicFile::~AtomicFile() { discard(); }

void AtomicFile::discard() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!committed_ && !tmp_.empty()) ::unlink(tmp_.c_str());
  tmp_.clear();
}

void AtomicFile::fail(int err) {
  discard();
  cannotWrite(path_, reason(err));
}

void AtomicFile::write(const void* data, std::size_t n) {
  if (fd_ < 0) cannotWrite(path_, "the file is already closed");
  const char* p = static_cast<const char*>(data);
  while (n > 0) {
    const ssize_t k = ::write(fd_, p, n);
    if (k < 0) {
      if (errno == EINTR) continue;
      fail(errno);
    }
    if (k == 0) fail(ENOSPC);
    p += k;
    n -= static_cast<std::size_t>(k);
  }
}

void AtomicFile::commit() {
  if (fd_ < 0) cannotWrite(path_, "the file is already closed");
  if (::fsync(fd_) != 0) fail(errno);
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) fail(errno);
  if (::rename(tmp_.c_str(), path_.c_str()) != 0) fail(errno);
  committed_ = true;
  tmp_.clear();
  // The rename itself reaches the disk with the folder's entry.
  const int dfd = ::open(folderOf(path_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
}

void writeFileAtomically(const std::string& path, std::string_view bytes) {
  AtomicFile f(path);
  f.write(bytes);
  f.commit();
}

void OutputSet::add(const std::string& path, std::string_view bytes) {
  auto f = std::make_unique<AtomicFile>(path);
  f->write(bytes);
  files_.push_back(std::move(f));
}

void OutputSet::commit() {
  std::size_t done = 0;
  try {
    for (; done < files_.size(); ++done) files_[done]->commit();
  } catch (...) {
    for (std::size_t i = 0; i < done; ++i) ::unlink(files_[i]->path().c_str());
    files_.clear();
    throw;
  }
  files_.clear();
}

}  // namespace tcvol
