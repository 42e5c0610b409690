#include "renderer/boundary_cells.h"

#include <algorithm>

namespace tcvol {

CellRanges CellRanges::build(const Grid& g) {
  CellRanges r;
  r.cx = g.cx();
  r.cy = g.cy();
  r.cz = g.cz();
  const std::size_t n = static_cast<std::size_t>(r.cx) * r.cy * r.cz;
  r.lo.resize(n);
  r.hi.resize(n);
#pragma omp parallel for schedule(static)
  for (int k = 0; k < r.cz; ++k)
    for (int j = 0; j < r.cy; ++j)
      for (int i = 0; i < r.cx; ++i) {
        float mn = g.at(i, j, k), mx = mn;
        for (int c = 1; c < 8; ++c) {
          float x = g.at(i + (c & 1), j + ((c >> 1) & 1), k + (c >> 2));
          mn = std::min(mn, x);
          mx = std::max(mx, x);
        }
        std::size_t idx = r.index(i, j, k);
        r.lo[idx] = static_cast<std::uint16_t>(OpacityBins::entryLo(mn));
        r.hi[idx] = static_cast<std::uint16_t>(OpacityBins::entryHi(mx));
      }
  return r;
}

BoundaryCells BoundaryCells::build(const CellRanges& r, const OpacityBins& bins) {
  BoundaryCells b;
  const int cx = r.cx, cy = r.cy, cz = r.cz;
  const std::size_t n = static_cast<std::size_t>(cx) * cy * cz;
  b.nonEmpty.assign(n, 0);
  if (n == 0) return b;
  // "Has an empty cell within the 3x3x3 block (or the border)", as a separable OR filter.
  std::vector<std::uint8_t> empty(n), tmp(n);
  std::uint64_t nonEmptyCount = 0;
#pragma omp parallel for schedule(static) reduction(+ : nonEmptyCount)
  for (std::int64_t i = 0; i < static_cast<std::int64_t>(n); ++i) {
    bool ne = bins.anyOpaque(r.lo[i], r.hi[i]);
    b.nonEmpty[i] = ne;
    empty[i] = !ne;
    nonEmptyCount += ne;
  }
  b.nonEmptyCount = nonEmptyCount;
  const int dims[3] = {cx, cy, cz};
  const std::size_t strides[3] = {1, static_cast<std::size_t>(cx), static_cast<std::size_t>(cx) * cy};
  std::vector<std::uint8_t>* src = &empty;
  std::vector<std::uint8_t>* dst = &tmp;
  for (int a = 0; a < 3; ++a) {
#pragma omp parallel for schedule(static)
    for (int k = 0; k < cz; ++k)
      for (int j = 0; j < cy; ++j)
        for (int i = 0; i < cx; ++i) {
          const int c[3] = {i, j, k};
          std::size_t idx = r.index(i, j, k);
          std::uint8_t v = (*src)[idx];
          if (c[a] == 0 || c[a] == dims[a] - 1) v = 1;  // the border counts as empty
          else v = v | (*src)[idx - strides[a]] | (*src)[idx + strides[a]];
          (*dst)[idx] = v;
        }
    std::swap(src, dst);
  }
  const std::vector<std::uint8_t>& nearEmpty = *src;
  // Runs along x, collected per (j, k) row in order.
  std::uint64_t count = 0;
  for (int k = 0; k < cz; ++k)
    for (int j = 0; j < cy; ++j) {
      std::size_t row = r.index(0, j, k);
      int i = 0;
      while (i < cx) {
        while (i < cx && !(b.nonEmpty[row + i] && nearEmpty[row + i])) ++i;
        int start = i;
        while (i < cx && b.nonEmpty[row + i] && nearEmpty[row + i]) ++i;
        if (i > start) {
          b.runs.push_back({start, j, k, i - start});
          count += static_cast<std::uint64_t>(i - start);
        }
      }
    }
  b.cellCount = count;
  return b;
}

}  // namespace tcvol
