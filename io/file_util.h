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

// The bytes a gzip stream at `offset` of `path` decompresses to, read through without
// keeping them (nothing allocated for the data). Throws Error (prefixed by `what`) when the
// bytes there are not gzip, or the stream is corrupt (zlib's reason), or longer than `limit`.
std::uint64_t gzipLength(const std::string& path, std::uint64_t offset, std::uint64_t limit, const std::string& what);
// deflate's largest ratio is about 1032:1: a gzip file of n bytes holds at most this much.
inline std::uint64_t gzipMaxLength(std::uint64_t compressedBytes) { return 1032 * compressedBytes + 1024; }

// Swaps the bytes of `count` elements of `elementSize` (2, 4 or 8) bytes in place.
void swapBytes(void* data, std::size_t count, std::size_t elementSize);
// True on a big-endian host.
bool hostIsBigEndian();

// "7x5x3"
std::string dimsText(std::int64_t nx, std::int64_t ny, std::int64_t nz);

}  // namespace tcvol::io_detail
