#pragma once
// An exception must not leave an OpenMP parallel region (the runtime calls std::terminate:
// an abort, not the one-line "out of memory" the CLI prints). Inside the region each
// iteration runs through run(), which keeps the first exception and skips the iterations
// after it; after the region, rethrow() throws it on the calling thread.
//
// Each guard names its region. TCVOL_INJECT_BAD_ALLOC=NAME makes the first iteration of the
// region NAME throw std::bad_alloc, as a failed allocation there would, so tests reach every
// region's failure path (README.md, "Reliability").
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <mutex>
#include <new>

namespace tcvol {

class ParallelGuard {
 public:
  explicit ParallelGuard(const char* region) {
    const char* inject = std::getenv("TCVOL_INJECT_BAD_ALLOC");
    inject_ = inject && std::strcmp(inject, region) == 0;
  }
  ParallelGuard(const ParallelGuard&) = delete;
  ParallelGuard& operator=(const ParallelGuard&) = delete;

  template <class F>
  void run(F&& f) noexcept {
    if (failed_.load(std::memory_order_relaxed)) return;  // the result is discarded anyway
    try {
      if (inject_ && !injected_.exchange(true)) throw std::bad_alloc();
      f();
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!first_) first_ = std::current_exception();
      failed_.store(true, std::memory_order_relaxed);
    }
  }
  bool failed() const { return failed_.load(std::memory_order_relaxed); }
  void rethrow() {
    if (first_) std::rethrow_exception(first_);
  }

 private:
  std::mutex mutex_;
  std::exception_ptr first_;
  std::atomic<bool> failed_{false};
  bool inject_ = false;
  std::atomic<bool> injected_{false};
};

}  // namespace tcvol
