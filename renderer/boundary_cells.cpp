#include "renderer/boundary_cells.h"

#include <algorithm>

#include "renderer/parallel_guard.h"

namespace tcvol {

namespace {

enum : std::uint8_t { kEmpty = 0, kMixed = 1, kFull = 2 };

template <class T>
struct Classifier {
  const Grid& g;
  const T* v;
  const OpacityBins& bins;
  std::vector<std::uint8_t> state;  // per brick
  std::vector<int> lo, hi;          // per code: the TF table entries its value rounds to, outward
  std::size_t sy, sz;

  Classifier(const Grid& grid, const T* codes, const OpacityBins& b) : g(grid), v(codes), bins(b) {
    sy = static_cast<std::size_t>(g.nx);
    sz = sy * static_cast<std::size_t>(g.ny);
    const std::size_t codeCount = static_cast<std::size_t>(g.maxCode()) + 1;
    lo.resize(codeCount);
    hi.resize(codeCount);
    for (std::size_t c = 0; c < codeCount; ++c) {
      const float x = static_cast<float>(c) * g.scale;
      lo[c] = OpacityBins::entryLo(x);
      hi[c] = OpacityBins::entryHi(x) + 1;  // prefix index one past
    }
    const BrickRanges& r = g.bricks;
    state.resize(r.lo.size());
    const std::int64_t n = static_cast<std::int64_t>(state.size());
    ParallelGuard guard("boundary.bricks");  // renderer/parallel_guard.h
#pragma omp parallel for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) guard.run([&] {
      const int lo = OpacityBins::entryLo(static_cast<float>(r.lo[i]) * g.scale);
      const int hi = OpacityBins::entryHi(static_cast<float>(r.hi[i]) * g.scale);
      const int opaque = bins.prefix[hi + 1] - bins.prefix[lo];
      state[i] = opaque == 0 ? kEmpty : (opaque == hi - lo + 1 ? kFull : kMixed);
    });
    guard.rethrow();
  }
  std::uint8_t brickOf(int i, int j, int k) const {
    const int B = BrickRanges::kBrickCells;
    return state[g.bricks.index(i / B, j / B, k / B)];
  }
  bool brickFull(int bi, int bj, int bk) const {
    const BrickRanges& r = g.bricks;
    if (bi < 0 || bj < 0 || bk < 0 || bi >= r.bx || bj >= r.by || bk >= r.bz) return false;
    return state[r.index(bi, bj, bk)] == kFull;
  }
  // Whether cell (i, j, k) (inside the grid) has opacity in its corners' range.
  bool cellNonEmpty(int i, int j, int k) const {
    const std::uint8_t s = brickOf(i, j, k);
    if (s != kMixed) return s == kFull;
    const T* c = v + i + sy * j + sz * k;
    T mn = c[0], mx = c[0];
    const std::size_t off[7] = {1, sy, sy + 1, sz, sz + 1, sz + sy, sz + sy + 1};
    for (std::size_t o : off) {
      mn = std::min(mn, c[o]);
      mx = std::max(mx, c[o]);
    }
    return bins.prefix[hi[mx]] - bins.prefix[lo[mn]] > 0;
  }
};

template <class T>
BoundaryCells buildWith(const Grid& g, const T* codes, const OpacityBins& bins) {
  BoundaryCells b;
  const int cx = g.cx(), cy = g.cy(), cz = g.cz();
  const int BC = BoundaryCells::kBlockCells;
  b.bx = (std::max(cx, 1) + BC - 1) / BC;
  b.by = (std::max(cy, 1) + BC - 1) / BC;
  b.bz = (std::max(cz, 1) + BC - 1) / BC;
  b.blockNonEmpty.assign(static_cast<std::size_t>(b.bx) * b.by * b.bz, 0);
  if (g.cellCount() == 0) return b;
  const Classifier<T> C(g, codes, bins);
  const BrickRanges& R = g.bricks;
  const int B = BrickRanges::kBrickCells;
  const int rows = R.by * R.bz;
  std::vector<std::vector<CellRun>> rowRuns(static_cast<std::size_t>(rows));
  std::uint64_t nonEmpty = 0, boundary = 0;

  ParallelGuard guard("boundary.cells");  // renderer/parallel_guard.h
#pragma omp parallel reduction(+ : nonEmpty, boundary)
  {
    const int L = B + 2;
    std::vector<std::uint8_t> local, ex, ey;
    std::vector<std::uint8_t> bnd;  // boundary flags of one brick row: (k, j, i) local rows
    guard.run([&] {  // a thread whose buffers fail skips its rows (the guard's failure)
      local.assign(static_cast<std::size_t>(L) * L * L, 0);
      ex.assign(local.size(), 0);
      ey.assign(local.size(), 0);
    });
#pragma omp for schedule(dynamic, 1)
    for (int row = 0; row < rows; ++row) guard.run([&] {
      const int bj = row % R.by, bk = row / R.by;
      const int j0 = bj * B, j1 = std::min(j0 + B, cy), k0 = bk * B, k1 = std::min(k0 + B, cz);
      const int nj = j1 - j0, nk = k1 - k0;
      bnd.assign(static_cast<std::size_t>(nj) * nk * cx, 0);
      bool anyBoundary = false;
      for (int bi = 0; bi < R.bx; ++bi) {
        const std::uint8_t s = C.state[R.index(bi, bj, bk)];
        if (s == kEmpty) continue;
        const int i0 = bi * B, i1 = std::min(i0 + B, cx);
        bool surrounded = s == kFull;
        for (int dk = -1; dk <= 1 && surrounded; ++dk)
          for (int dj = -1; dj <= 1 && surrounded; ++dj)
            for (int di = -1; di <= 1 && surrounded; ++di) surrounded = C.brickFull(bi + di, bj + dj, bk + dk);
        auto markBlock = [&](int i, int j, int k) {
          b.blockNonEmpty[b.blockIndex(i / BC, j / BC, k / BC)] = 1;
        };
        if (surrounded) {  // every cell non-empty with non-empty neighbours: no boundary cell
          nonEmpty += static_cast<std::uint64_t>(i1 - i0) * nj * nk;
          for (int k = k0; k < k1; k += BC)
            for (int j = j0; j < j1; j += BC)
              for (int i = i0; i < i1; i += BC) markBlock(i, j, k);
          continue;
        }
        // Flags of the brick's cells and a one-cell apron (outside the grid: empty).
        auto lidx = [&](int i, int j, int k) {
          return static_cast<std::size_t>(i - i0 + 1) + L * (static_cast<std::size_t>(j - j0 + 1) + static_cast<std::size_t>(L) * (k - k0 + 1));
        };
        for (int k = k0 - 1; k <= k1; ++k)
          for (int j = j0 - 1; j <= j1; ++j)
            for (int i = i0 - 1; i <= i1; ++i) {
              const bool inside = i >= 0 && j >= 0 && k >= 0 && i < cx && j < cy && k < cz;
              local[lidx(i, j, k)] = inside && C.cellNonEmpty(i, j, k);
            }
        // "All 27 neighbours non-empty" as a separable erosion: x, then y, then z.
        const int ni = i1 - i0, nj2 = j1 - j0, nk2 = k1 - k0;
        auto at = [&](const std::vector<std::uint8_t>& a, int i, int j, int k) -> std::uint8_t {
          return a[lidx(i, j, k)];
        };
        for (int k = k0 - 1; k <= k1; ++k)
          for (int j = j0 - 1; j <= j1; ++j)
            for (int i = i0; i < i0 + ni; ++i)
              ex[lidx(i, j, k)] = at(local, i - 1, j, k) & at(local, i, j, k) & at(local, i + 1, j, k);
        for (int k = k0 - 1; k <= k1; ++k)
          for (int j = j0; j < j0 + nj2; ++j)
            for (int i = i0; i < i0 + ni; ++i)
              ey[lidx(i, j, k)] = at(ex, i, j - 1, k) & at(ex, i, j, k) & at(ex, i, j + 1, k);
        for (int k = k0; k < k0 + nk2; ++k)
          for (int j = j0; j < j1; ++j)
            for (int i = i0; i < i1; ++i) {
              if (!local[lidx(i, j, k)]) continue;
              ++nonEmpty;
              markBlock(i, j, k);
              const bool nearEmpty = !(at(ey, i, j, k - 1) & at(ey, i, j, k) & at(ey, i, j, k + 1));
              if (nearEmpty) {
                bnd[static_cast<std::size_t>(i) + static_cast<std::size_t>(cx) * ((j - j0) + static_cast<std::size_t>(nj) * (k - k0))] = 1;
                anyBoundary = true;
              }
            }
      }
      if (!anyBoundary) return;
      std::vector<CellRun>& out = rowRuns[static_cast<std::size_t>(row)];
      for (int k = k0; k < k1; ++k)
        for (int j = j0; j < j1; ++j) {
          const std::uint8_t* f = bnd.data() + static_cast<std::size_t>(cx) * ((j - j0) + static_cast<std::size_t>(nj) * (k - k0));
          int i = 0;
          while (i < cx) {
            while (i < cx && !f[i]) ++i;
            const int start = i;
            while (i < cx && f[i]) ++i;
            if (i > start) {
              out.push_back({static_cast<std::uint16_t>(start), static_cast<std::uint16_t>(j), static_cast<std::uint16_t>(k),
                             static_cast<std::uint16_t>(i - start)});
              boundary += static_cast<std::uint64_t>(i - start);
            }
          }
        }
    });
  }
  guard.rethrow();
  std::size_t total = 0;
  for (auto& r : rowRuns) total += r.size();
  b.runs.reserve(total);
  for (auto& r : rowRuns) b.runs.insert(b.runs.end(), r.begin(), r.end());
  b.nonEmptyCount = nonEmpty;
  b.cellCount = boundary;
  return b;
}

}  // namespace

BoundaryCells BoundaryCells::build(const Grid& g, const OpacityBins& bins) {
  if (g.code == VoxelCode::U8) return buildWith(g, g.u8(), bins);
  return buildWith(g, g.u16(), bins);
}

}  // namespace tcvol
