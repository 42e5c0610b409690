#pragma once
// An exception must not leave an OpenMP parallel region (the runtime calls std::terminate:
// an abort, not the one-line "out of memory" the CLI prints). Inside the region each
// iteration runs through run(), which keeps the first exception; after the region,
// rethrow() throws it on the calling thread.
#include <exception>
#include <mutex>

namespace tcvol {

class ParallelGuard {
 public:
  template <class F>
  void run(F&& f) noexcept {
    try {
      f();
    } catch (...) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (!first_) first_ = std::current_exception();
    }
  }
  void rethrow() {
    if (first_) std::rethrow_exception(first_);
  }

 private:
  std::mutex mutex_;
  std::exception_ptr first_;
};

}  // namespace tcvol
