#include "renderer/work_stealing.h"

#include "renderer/error.h"

namespace tcvol {

StealingRanges::StealingRanges(const std::vector<int>& bounds) : n_(static_cast<int>(bounds.size()) - 1) {
  if (n_ < 1) throw Error("internal: stealing ranges need at least one range");
  slots_ = std::make_unique<Slot[]>(static_cast<std::size_t>(n_));
  for (int t = 0; t < n_; ++t) {
    if (bounds[t] < 0 || bounds[t + 1] < bounds[t]) throw Error("internal: stealing ranges out of order");
    slots_[t].range.store(pack(static_cast<std::uint32_t>(bounds[t]), static_cast<std::uint32_t>(bounds[t + 1])),
                          std::memory_order_relaxed);
  }
}

bool StealingRanges::next(int t, int& item) {
  std::atomic<std::uint64_t>& mine = slots_[t].range;
  for (;;) {
    std::uint64_t v = mine.load(std::memory_order_acquire);
    const auto front = static_cast<std::uint32_t>(v), back = static_cast<std::uint32_t>(v >> 32);
    if (front < back) {
      // A thief may have taken our back half since the load: the exchange then fails.
      if (mine.compare_exchange_weak(v, pack(front + 1, back), std::memory_order_acq_rel)) {
        item = static_cast<int>(front);
        return true;
      }
      continue;
    }
    // Our range is empty (and no thief touches an empty range): the largest other one.
    int victim = -1;
    std::uint32_t most = 0;
    std::uint64_t seen = 0;
    for (int s = 0; s < n_; ++s) {
      if (s == t) continue;
      const std::uint64_t w = slots_[s].range.load(std::memory_order_acquire);
      const auto f = static_cast<std::uint32_t>(w), b = static_cast<std::uint32_t>(w >> 32);
      if (f < b && b - f > most) {
        most = b - f;
        victim = s;
        seen = w;
      }
    }
    if (victim < 0) return false;
    const auto f = static_cast<std::uint32_t>(seen), b = static_cast<std::uint32_t>(seen >> 32);
    const std::uint32_t mid = f + (b - f) / 2;  // the victim keeps [f, mid); one item left: it is ours
    if (!slots_[victim].range.compare_exchange_strong(seen, pack(f, mid), std::memory_order_acq_rel)) continue;
    steals_.fetch_add(1, std::memory_order_relaxed);
    item = static_cast<int>(mid);
    mine.store(pack(mid + 1, b), std::memory_order_release);
    return true;
  }
}

std::vector<int> equalRanges(int items, int threads) {
  std::vector<int> bounds(static_cast<std::size_t>(threads) + 1);
  for (int t = 0; t <= threads; ++t)
    bounds[t] = static_cast<int>(static_cast<std::int64_t>(items) * t / threads);
  return bounds;
}

}  // namespace tcvol
