#include "renderer/empty_distance.h"

#include <algorithm>

#include "renderer/parallel_guard.h"

namespace tcvol {

namespace {

// One dilation of `in` by the 3x3x3 cube, as three 3-wide ORs (x, then y, then z), for a
// cx x cy x cz byte grid; cells newly reached get distance r. Returns whether any was.
bool dilate(std::vector<std::uint8_t>& in, std::vector<std::uint8_t>& tmp, std::vector<std::uint8_t>& out,
            std::vector<std::uint8_t>& dist, int cx, int cy, int cz, std::uint8_t r) {
  const std::size_t sy = static_cast<std::size_t>(cx), sz = static_cast<std::size_t>(cx) * cy;
  // x: in -> tmp.
  ParallelGuard guard("empty.dilate");  // renderer/parallel_guard.h
#pragma omp parallel for schedule(static)
  for (int k = 0; k < cz; ++k) guard.run([&] {
    for (int j = 0; j < cy; ++j) {
      const std::uint8_t* a = in.data() + j * sy + k * sz;
      std::uint8_t* o = tmp.data() + j * sy + k * sz;
      o[0] = a[0] | (cx > 1 ? a[1] : 0);
      for (int i = 1; i < cx - 1; ++i) o[i] = a[i - 1] | a[i] | a[i + 1];
      if (cx > 1) o[cx - 1] = a[cx - 2] | a[cx - 1];
    }
  });
  guard.rethrow();
  // y: tmp -> out.
#pragma omp parallel for schedule(static)
  for (int k = 0; k < cz; ++k) guard.run([&] {
    for (int j = 0; j < cy; ++j) {
      const std::uint8_t* b = tmp.data() + j * sy + k * sz;
      const std::uint8_t* lo = j > 0 ? b - sy : b;
      const std::uint8_t* hi = j < cy - 1 ? b + sy : b;
      std::uint8_t* o = out.data() + j * sy + k * sz;
      for (int i = 0; i < cx; ++i) o[i] = lo[i] | b[i] | hi[i];
    }
  });
  guard.rethrow();
  // z: out -> tmp, marking the cells reached now; tmp becomes the new `in`.
  int grew = 0;
#pragma omp parallel for schedule(static) reduction(| : grew)
  for (int k = 0; k < cz; ++k) guard.run([&] {
    const std::uint8_t* b = out.data() + k * sz;
    const std::uint8_t* lo = k > 0 ? b - sz : b;
    const std::uint8_t* hi = k < cz - 1 ? b + sz : b;
    const std::uint8_t* was = in.data() + k * sz;
    std::uint8_t* o = tmp.data() + k * sz;
    std::uint8_t* d = dist.data() + k * sz;
    int g = 0;
    for (std::size_t i = 0; i < sz; ++i) {
      const std::uint8_t v = lo[i] | b[i] | hi[i];
      const std::uint8_t fresh = v & static_cast<std::uint8_t>(was[i] ^ 1);
      o[i] = v;
      d[i] = fresh ? r : d[i];
      g |= fresh;
    }
    grew |= g;
  });
  guard.rethrow();
  in.swap(tmp);
  return grew != 0;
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
  // step r is at Chebyshev distance r.
  std::vector<std::uint8_t> reached(n), tmp(n), out(n);
  e.d.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    reached[i] = cells.blockNonEmpty[i] ? 1 : 0;
    e.d[i] = reached[i] ? 0 : static_cast<std::uint8_t>(kMax);
  }
  for (int r = 1; r < kMax; ++r)
    if (!dilate(reached, tmp, out, e.d, cx, cy, cz, static_cast<std::uint8_t>(r))) break;  // nothing left to reach
  return e;
}

}  // namespace tcvol
