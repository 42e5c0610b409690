#pragma once
// Shared by the libFuzzer targets (README.md, "Reliability"): the input goes to a file with the
// reader's extension, the reader runs, and a tcvol::Error (a clear refusal) is a pass.
// Anything else (a crash, a sanitizer report, another exception, a leak) is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <new>
#include <string>

#include "renderer/error.h"

namespace tcvol::fuzz {

// A file of this process holding `data`, named with `suffix` (readers choose by extension).
inline std::string writeInput(const std::uint8_t* data, std::size_t size, const std::string& suffix) {
  static const std::string dir = [] {
    const char* shm = "/dev/shm";
    return std::string(::access(shm, W_OK) == 0 ? shm : "/tmp");
  }();
  const std::string path = dir + "/tcvol-fuzz-" + std::to_string(::getpid()) + suffix;
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) std::abort();
  if (size && std::fwrite(data, 1, size, f) != size) std::abort();
  std::fclose(f);
  return path;
}

// Runs `f`, taking an Error as the expected refusal.
template <class F>
void expectCleanOutcome(F&& f) {
  // A ceiling below libFuzzer's own 2 GB malloc limit: every allocation that follows a size
  // from the file is checked against it first (renderer/memory_budget.h).
  static const bool once = [] { return ::setenv("TCVOL_MAX_MEMORY", "512M", 0) == 0; }();
  (void)once;
  try {
    f();
  } catch (const Error&) {
  }
}

}  // namespace tcvol::fuzz
