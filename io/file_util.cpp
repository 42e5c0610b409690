#include "io/file_util.h"

#include <sys/stat.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cstring>

#include "renderer/error.h"

namespace tcvol::io_detail {

namespace {
[[noreturn]] void throwCannotOpen(const std::string& path, int err) {
  throw Error("cannot open '" + path + "': " + std::strerror(err));
}
}  // namespace

void requireReadableFile(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throwCannotOpen(path, errno);
  if (S_ISDIR(st.st_mode)) throwCannotOpen(path, EISDIR);
}

FilePtr openForReading(const std::string& path) {
  requireReadableFile(path);
  FilePtr f(std::fopen(path.c_str(), "rb"));
  if (!f) throwCannotOpen(path, errno);
  return f;
}

FilePtr openForWriting(const std::string& path) {
  FilePtr f(std::fopen(path.c_str(), "wb"));
  if (!f) throw Error("cannot write '" + path + "': " + std::strerror(errno));
  return f;
}

std::uint64_t fileSize(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throwCannotOpen(path, errno);
  if (S_ISDIR(st.st_mode)) throwCannotOpen(path, EISDIR);
  return static_cast<std::uint64_t>(st.st_size);
}

void swapBytes(void* data, std::size_t count, std::size_t elementSize) {
  if (elementSize < 2) return;
  auto* p = static_cast<unsigned char*>(data);
  for (std::size_t i = 0; i < count; ++i, p += elementSize) std::reverse(p, p + elementSize);
}

bool hostIsBigEndian() { return std::endian::native == std::endian::big; }

std::string dimsText(std::int64_t nx, std::int64_t ny, std::int64_t nz) {
  return std::to_string(nx) + "x" + std::to_string(ny) + "x" + std::to_string(nz);
}

}  // namespace tcvol::io_detail
