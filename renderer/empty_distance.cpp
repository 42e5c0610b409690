#include "renderer/empty_distance.h"

#include <algorithm>
#include <cstring>

#include "renderer/huge_pages.h"
#include "renderer/parallel_guard.h"

namespace tcvol {

namespace {

// Up to 49 parallel regions run per build (a dilation round has four): on a small grid their
// fork and barrier cost more than the work, and on a machine shared with other programs a
// barrier waits for a descheduled thread (ch2better: about a second of a 2.5 s open, on a
// machine at load 10). Small grids run on the calling thread.
bool parallelWorth(std::size_t words) { return words >= (std::size_t(1) << 18); }

// The blocks as bits, 64 along x a word, one row of `wx` words per (j, k).
struct BitGrid {
  int bx = 0, by = 0, bz = 0, wx = 0;
  std::vector<std::uint64_t> w;
  std::uint64_t lastMask = ~0ull;  // the valid bits of a row's last word
  BitGrid(int x, int y, int z) : bx(x), by(y), bz(z), wx((x + 63) / 64) {
    assignOnHugePages(w, static_cast<std::size_t>(wx) * y * z);  // renderer/huge_pages.h
    if (x % 64) lastMask = (1ull << (x % 64)) - 1;
  }
  std::uint64_t* row(int j, int k) { return w.data() + static_cast<std::size_t>(wx) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(by) * k); }
};

// One dilation by the 3x3x3 cube, separably: x (shifts with the carry between words), then y,
// then z (word ORs of neighbouring rows). in -> out; tmp is scratch of the same size.
void dilate(BitGrid& in, BitGrid& tmp, BitGrid& out, ParallelGuard& guard) {
  const int wx = in.wx, by = in.by, bz = in.bz;
  const bool par = parallelWorth(in.w.size());
  const std::uint64_t last = in.lastMask;
#pragma omp parallel for schedule(static) if (par)
  for (int k = 0; k < bz; ++k) guard.run([&] {
    for (int j = 0; j < by; ++j) {
      const std::uint64_t* a = in.row(j, k);
      std::uint64_t* o = tmp.row(j, k);
      for (int x = 0; x < wx; ++x) {
        std::uint64_t v = a[x] | (a[x] << 1) | (a[x] >> 1);
        if (x > 0) v |= a[x - 1] >> 63;
        if (x + 1 < wx) v |= a[x + 1] << 63;
        o[x] = x + 1 < wx ? v : v & last;
      }
    }
  });
  guard.rethrow();
#pragma omp parallel for schedule(static) if (par)
  for (int k = 0; k < bz; ++k) guard.run([&] {
    for (int j = 0; j < by; ++j) {
      const std::uint64_t *m = tmp.row(j, k), *lo = j > 0 ? tmp.row(j - 1, k) : m, *hi = j + 1 < by ? tmp.row(j + 1, k) : m;
      std::uint64_t* o = out.row(j, k);
      for (int x = 0; x < wx; ++x) o[x] = lo[x] | m[x] | hi[x];
    }
  });
  guard.rethrow();
  // z: out -> tmp, then swap so that `out` holds the result.
#pragma omp parallel for schedule(static) if (par)
  for (int k = 0; k < bz; ++k) guard.run([&] {
    for (int j = 0; j < by; ++j) {
      const std::uint64_t *m = out.row(j, k), *lo = k > 0 ? out.row(j, k - 1) : m, *hi = k + 1 < bz ? out.row(j, k + 1) : m;
      std::uint64_t* o = tmp.row(j, k);
      for (int x = 0; x < wx; ++x) o[x] = lo[x] | m[x] | hi[x];
    }
  });
  guard.rethrow();
  std::swap(out.w, tmp.w);
}

}  // namespace

EmptyDistance EmptyDistance::build(const BoundaryCells& cells) {
  EmptyDistance e;
  e.bx = cells.bx;
  e.by = cells.by;
  e.bz = cells.bz;
  const int cx = e.bx, cy = e.by, cz = e.bz;
  const std::size_t n = static_cast<std::size_t>(cx) * cy * cz;
  if (n == 0 || cells.blockNonEmpty.size() != n) {
    e.d.assign(n, 0);
    return e;
  }
  // reached = the non-empty blocks dilated r times by the 3x3x3 cube; a block first reached at
  // step r is at Chebyshev distance r. On bits (64 blocks a word); only the blocks reached
  // anew in a step are written to the distances.
  BitGrid reached(cx, cy, cz), tmp(cx, cy, cz), next(cx, cy, cz);
  ParallelGuard guard("empty.dilate");  // renderer/parallel_guard.h
  assignOnHugePages(e.d, n);
  const bool par = parallelWorth(reached.w.size());
#pragma omp parallel for schedule(static) if (par)
  for (int k = 0; k < cz; ++k) guard.run([&] {
    for (int j = 0; j < cy; ++j) {
      const std::size_t base = static_cast<std::size_t>(cx) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(cy) * k);
      const std::uint8_t* f = cells.blockNonEmpty.data() + base;
      std::uint8_t* d = e.d.data() + base;
      std::uint64_t* r = reached.row(j, k);
      for (int i = 0; i < cx; ++i) {
        d[i] = f[i] ? 0 : static_cast<std::uint8_t>(kMax);
        if (f[i]) r[i / 64] |= 1ull << (i % 64);
      }
    }
  });
  guard.rethrow();
  for (int r = 1; r < kMax; ++r) {
    dilate(reached, tmp, next, guard);
    int grew = 0;
#pragma omp parallel for schedule(static) reduction(| : grew) if (par)
    for (int k = 0; k < cz; ++k) guard.run([&] {
      for (int j = 0; j < cy; ++j) {
        const std::uint64_t *now = next.row(j, k), *was = reached.row(j, k);
        std::uint8_t* d = e.d.data() + static_cast<std::size_t>(cx) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(cy) * k);
        for (int x = 0; x < reached.wx; ++x) {
          std::uint64_t fresh = now[x] & ~was[x];
          if (fresh) grew = 1;
          while (fresh) {
            d[64 * x + __builtin_ctzll(fresh)] = static_cast<std::uint8_t>(r);
            fresh &= fresh - 1;
          }
        }
      }
    });
    guard.rethrow();
    std::swap(reached.w, next.w);
    if (!grew) break;  // nothing left to reach
  }
  return e;
}

}  // namespace tcvol
