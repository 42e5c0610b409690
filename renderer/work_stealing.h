#pragma once
// Contiguous ranges of work items, one per thread, with stealing (docs/renderer.md,
// "Parallelism"). Thread t takes the items of its own range from the front, one at a time; once
// its range is empty it takes the back half of the largest range left and goes on from the
// front of that half. Each thread so works through long runs of neighbouring items (rows that
// read the same part of the volume stay in one core's cache), and no thread waits while another
// has more than one item left.
//
// Each range is one 64-bit word (front, back) on a cache line of its own, changed only by
// compare-and-swap; every item is handed out exactly once.
#include <atomic>
#include <cstdint>
#include <memory>
#include <vector>

namespace tcvol {

class StealingRanges {
 public:
  // Range t is [bounds[t], bounds[t + 1]): bounds has one more entry than there are threads,
  // non-decreasing, in [0, 2^31).
  explicit StealingRanges(const std::vector<int>& bounds);
  int threads() const { return n_; }
  // The next item for thread t (0 <= t < threads()), or false once every range is empty.
  bool next(int t, int& item);
  // How many steals succeeded (for tests and figures).
  int steals() const { return steals_.load(std::memory_order_relaxed); }

 private:
  struct alignas(64) Slot {
    std::atomic<std::uint64_t> range{0};
  };
  static std::uint64_t pack(std::uint32_t front, std::uint32_t back) {
    return static_cast<std::uint64_t>(back) << 32 | front;
  }
  std::unique_ptr<Slot[]> slots_;
  int n_ = 0;
  std::atomic<int> steals_{0};
};

// Equal counts: range t of `threads` over `items` items.
std::vector<int> equalRanges(int items, int threads);

}  // namespace tcvol
