#include "io/file_util.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cstring>
#include <vector>

#include <zlib.h>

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
  // A FIFO blocks in open(), a device such as /dev/zero never ends: only regular files.
  if (S_ISFIFO(st.st_mode)) throw Error("cannot open '" + path + "': it is a FIFO, not a regular file");
  if (!S_ISREG(st.st_mode)) throw Error("cannot open '" + path + "': it is a device or socket, not a regular file");
  if (::access(path.c_str(), R_OK) != 0) throwCannotOpen(path, errno);  // "Permission denied", not "corrupt"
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

// zlib's message without the "<fd:3>: " it puts before it for a stream opened by gzdopen.
std::string zlibMessage(gzFile gz) {
  int err = 0;
  const char* msg = ::gzerror(gz, &err);
  std::string m = msg ? msg : "error";
  if (m.rfind("<fd:", 0) == 0 && m.find(": ") != std::string::npos) m = m.substr(m.find(": ") + 2);
  return "corrupt gzip data (zlib: " + m + ")";
}

std::uint64_t gzipLength(const std::string& path, std::uint64_t offset, std::uint64_t limit, const std::string& what) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throwCannotOpen(path, errno);
  if (::lseek(fd, static_cast<off_t>(offset), SEEK_SET) < 0) {
    ::close(fd);
    throw Error(what + "cannot seek to the data at byte " + std::to_string(offset));
  }
  gzFile gz = ::gzdopen(fd, "rb");
  if (!gz) {
    ::close(fd);
    throw Error(what + "out of memory");
  }
  std::vector<char> buf(1 << 16);
  std::uint64_t total = 0;
  std::string problem;
  for (;;) {
    const int n = ::gzread(gz, buf.data(), static_cast<unsigned>(buf.size()));
    if (n == 0 && total == 0 && ::gzdirect(gz)) break;
    if (::gzdirect(gz)) {
      problem = "the data is not gzip-compressed (its encoding says gzip)";
      break;
    }
    if (n < 0) {
      problem = zlibMessage(gz);
      break;
    }
    if (n == 0) {  // the end, or a stream cut short (zlib says so only here)
      int err = 0;
      ::gzerror(gz, &err);
      if (err != Z_OK) problem = zlibMessage(gz);
      break;
    }
    total += static_cast<std::uint64_t>(n);
    if (total > limit) {
      problem = "the gzip data decompresses to more than " + std::to_string(limit) + " bytes";
      break;
    }
  }
  ::gzclose(gz);  // closes fd
  if (!problem.empty()) throw Error(what + problem);
  return total;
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
