#pragma once
// Reading a large block of a file into memory (README, "Opening a large volume"): the block in
// chunks, each read with pread() into its own part of the destination, on several threads
// (OpenMP), so the kernel's copy out of the page cache and the first touch of the fresh pages
// run on every core. The result is the same bytes as one serial read.
//
// The file is read, not memory-mapped: a mapping would fault with SIGBUS when another program
// truncated the file while it is shown, and would let the voxels change under structures
// already built from them. A read takes a copy once, and a file that ends early is an error.
#include <cstddef>
#include <cstdint>
#include <string>

namespace tcvol::io_detail {

constexpr std::size_t kReadChunk = std::size_t(16) << 20;

// Reads `n` bytes at `offset` of the open file `fd` into `dst`. Throws Error(`what` + the
// reason): "the file ends after B of the N bytes ..." when it is shorter (it was truncated
// after its size was checked), or the system's reason for a failed read. `threads` 0: the
// OpenMP default; `chunk` (> 0) bytes per pread, for tests.
void readFileBlock(int fd, std::uint64_t offset, void* dst, std::size_t n, const std::string& what, int threads = 0,
                   std::size_t chunk = kReadChunk);

}  // namespace tcvol::io_detail
