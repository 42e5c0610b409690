#pragma once
// Small helpers shared by the readers and writers (internal to tcvol_io).
#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

namespace tcvol::io_detail {

struct FileCloser {
  void operator()(std::FILE* f) const { if (f) std::fclose(f); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

// Opens `path` for reading; throws Error("cannot open 'PATH': <reason>") on failure, also
// for a directory.
FilePtr openForReading(const std::string& path);
// Opens `path` for writing (truncating); throws Error on failure.
FilePtr openForWriting(const std::string& path);
// Size in bytes of a regular file; throws Error("cannot open ...") when it cannot be read.
std::uint64_t fileSize(const std::string& path);
// Throws Error("cannot open 'PATH': <reason>") unless `path` is a readable regular file.
void requireReadableFile(const std::string& path);

// Swaps the bytes of `count` elements of `elementSize` (2, 4 or 8) bytes in place.
void swapBytes(void* data, std::size_t count, std::size_t elementSize);
// True on a big-endian host.
bool hostIsBigEndian();

// "7x5x3"
std::string dimsText(std::int64_t nx, std::int64_t ny, std::int64_t nz);

}  // namespace tcvol::io_detail
