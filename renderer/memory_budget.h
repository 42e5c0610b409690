#pragma once
// How much memory a plan may take (README.md, "Reliability"): work whose size comes from
// outside (an image size, a thread count, a gzip stream's claimed size) is checked against
// this ceiling up front, so it fails with a one-line "out of memory" instead of swapping the
// machine or aborting later.
#include <cstdint>
#include <string>

namespace tcvol {

// The ceiling in bytes: TCVOL_MAX_MEMORY (bytes, or with a K/M/G suffix) if set, else the
// smallest of the physical memory, the address-space limit (ulimit -v) and the cgroup's
// memory.max.
std::uint64_t memoryCeiling();

// Throws Error("out of memory: WHAT needs N MiB, the limit is M MiB (TCVOL_MAX_MEMORY)")
// when `bytes` exceeds memoryCeiling().
void requireMemory(std::uint64_t bytes, const std::string& what);

// Throws Error("cannot start N threads ...") when `threads` threads cannot run at once (their
// stacks do not fit the address-space limit, or the process limit is reached): it starts
// them once and stops them again, so that the OpenMP runtime does not fail later with its
// own message and exit. The largest count that started is remembered (cheap per frame).
void requireThreads(int threads);

// The frame buffers of the fast renderer at width x height with `threads` threads: the
// float RGBA image and one pair of depth buffers a thread (renderer/projection.h).
std::uint64_t plannedFrameBytes(int width, int height, int threads);

}  // namespace tcvol
