#include "renderer/boundary_cells.h"

#include <omp.h>

#include <algorithm>
#include <cstring>

#include "renderer/huge_pages.h"
#include "renderer/parallel_guard.h"

namespace tcvol {

namespace {

enum : std::uint8_t { kEmpty = 0, kMixed = 1, kFull = 2 };
static_assert(BoundaryCells::kBlockCells == 2 && BrickRanges::kBrickCells % 2 == 0, "layers own whole blocks of two cells");
static_assert(BrickRanges::kBrickCells == 8, "a brick row of cells is one byte of a line's bits");

// Per brick: empty (no opacity in its code range), full (opacity everywhere in it) or mixed.
std::vector<std::uint8_t> brickStates(const Grid& g, const OpacityBins& bins) {
  const BrickRanges& r = g.bricks;
  std::vector<std::uint8_t> state(r.lo.size());
  const std::int64_t n = static_cast<std::int64_t>(state.size());
  ParallelGuard guard("boundary.bricks");  // renderer/parallel_guard.h
#pragma omp parallel for schedule(static) if (n >= (1 << 18))  // a small region costs more than its work
  for (std::int64_t i = 0; i < n; ++i) guard.run([&] {
    const int lo = OpacityBins::entryLo(static_cast<float>(r.lo[i]) * g.scale);
    const int hi = OpacityBins::entryHi(static_cast<float>(r.hi[i]) * g.scale);
    const int opaque = bins.prefix[hi + 1] - bins.prefix[lo];
    state[i] = opaque == 0 ? kEmpty : (opaque == hi - lo + 1 ? kFull : kMixed);
  });
  guard.rethrow();
  return state;
}

// One brick layer of cells [k0, k1) at a time, as bits (cell i of a line: bit i % 64 of word
// i / 64, bits past the grid 0) over the whole x-y extent plus a one-line apron in y and z
// (outside the grid: empty):
//   1. non-empty flags: 0 for empty bricks, 1 for full ones, the corners' range looked up only
//      in mixed bricks (per code: the opaque-prefix count below its lowest and above its
//      highest TF table entry, so a cell is non-empty when pHi[max] > pLo[min]); a brick is
//      8 cells wide, one byte of a line's bits;
//   2. "all 27 neighbours non-empty" as a separable erosion (x: shifts with the carry between
//      words; y, z: word ANDs of neighbouring lines);
//   3. boundary = non-empty and not eroded, scanned into runs; the 2^3-cell blocks' flags.
// The layers own disjoint cells and blocks (kBrickCells is a multiple of kBlockCells), so
// they run in parallel and the result does not depend on the thread count.
template <class T>
struct LayerBuilder {
  const Grid& g;
  const T* v;
  const std::vector<std::uint8_t>& state;
  std::vector<int> pLo, pHi;  // per code
  int cx, cy, cz, H;          // H: a layer's lines with the apron
  std::size_t nw;             // words a line
  std::size_t sy, sz;

  LayerBuilder(const Grid& grid, const T* codes, const OpacityBins& bins, const std::vector<std::uint8_t>& st)
      : g(grid), v(codes), state(st) {
    const std::size_t codeCount = static_cast<std::size_t>(g.maxCode()) + 1;
    pLo.resize(codeCount);
    pHi.resize(codeCount);
    for (std::size_t c = 0; c < codeCount; ++c) {
      const float x = static_cast<float>(c) * g.scale;
      pLo[c] = bins.prefix[OpacityBins::entryLo(x)];
      pHi[c] = bins.prefix[OpacityBins::entryHi(x) + 1];
    }
    cx = g.cx();
    cy = g.cy();
    cz = g.cz();
    H = cy + 2;
    nw = static_cast<std::size_t>(cx + 63) / 64;
    sy = static_cast<std::size_t>(g.nx);
    sz = sy * static_cast<std::size_t>(g.ny);
  }

  // The first cell >= i whose bit is `set` (cx if none); bits past cx are 0.
  int nextBit(const std::uint64_t* bits, int i, bool set) const {
    std::size_t w = static_cast<std::size_t>(i) / 64;
    if (w >= nw) return cx;
    std::uint64_t m = (set ? bits[w] : ~bits[w]) & (~0ull << (i % 64));
    while (m == 0) {
      if (++w >= nw) return cx;
      m = set ? bits[w] : ~bits[w];
    }
    return std::min(cx, static_cast<int>(w * 64) + __builtin_ctzll(m));
  }

  std::size_t layerWords() const { return nw * static_cast<std::size_t>(H) * (BrickRanges::kBrickCells + 2); }

  // The non-empty flags of cell line (j, k) (inside the grid) into the zeroed bits[0 .. nw).
  void flagLine(int j, int k, std::uint64_t* bits) const {
    const int B = BrickRanges::kBrickCells;
    const BrickRanges& R = g.bricks;
    const int cx = this->cx;
    const int* __restrict lo = pLo.data();
    const int* __restrict hi = pHi.data();
    const T* r00 = v + static_cast<std::size_t>(j) * sy + static_cast<std::size_t>(k) * sz;
    const T *r01 = r00 + sy, *r10 = r00 + sz, *r11 = r10 + sy;
    T cmin[BrickRanges::kBrickCells + 1], cmax[BrickRanges::kBrickCells + 1];
    const std::uint8_t* st = &state[R.index(0, j / B, k / B)];
    for (int bi = 0; bi < R.bx; ++bi) {
      const std::uint8_t s = st[bi];
      if (s == kEmpty) continue;
      const int i0 = bi * B, n = std::min(i0 + B, cx) - i0;
      std::uint64_t byte = 0;
      if (s == kFull) {
        byte = (1ull << n) - 1;
      } else {
        for (int t = 0; t <= n; ++t) {  // per voxel column: the 4 voxels of (y, z)
          const int i = i0 + t;
          cmin[t] = std::min(std::min(r00[i], r01[i]), std::min(r10[i], r11[i]));
          cmax[t] = std::max(std::max(r00[i], r01[i]), std::max(r10[i], r11[i]));
        }
        for (int t = 0; t < n; ++t) {
          const T mn = std::min(cmin[t], cmin[t + 1]), mx = std::max(cmax[t], cmax[t + 1]);
          byte |= static_cast<std::uint64_t>(hi[mx] > lo[mn]) << t;
        }
      }
      bits[i0 / 64] |= byte << (i0 % 64);  // a brick's 8 cells never straddle two words
    }
  }

  // Layer bk: its runs (k, j, i order) appended to `runs`; counts added; blocks written.
  void layer(int bk, std::uint64_t* f, std::uint64_t* ex, std::uint64_t* ey, std::vector<CellRun>& runs, BoundaryCells& b,
             std::uint64_t& nonEmpty, std::uint64_t& boundary) const {
    const int B = BrickRanges::kBrickCells, BC = BoundaryCells::kBlockCells;
    const BrickRanges& R = g.bricks;
    // Locals, not members: stores may alias anything, which would keep the compiler from
    // vectorising loops bounded by members.
    const int cx = this->cx, cy = this->cy, H = this->H;
    const std::size_t nw = this->nw;
    bool any = false;
    for (int bj = 0; bj < R.by && !any; ++bj)
      for (int bi = 0; bi < R.bx && !any; ++bi) any = state[R.index(bi, bj, bk)] != kEmpty;
    if (!any) return;  // no non-empty cell in the layer: no boundary cell, no block
    const int k0 = bk * B, k1 = std::min(k0 + B, cz), D = k1 - k0 + 2;
    const std::size_t plane = nw * static_cast<std::size_t>(H);
    auto at = [&](std::uint64_t* a, int jj, int kk) { return a + nw * (static_cast<std::size_t>(jj) + static_cast<std::size_t>(H) * kk); };
    std::fill(f, f + plane * static_cast<std::size_t>(D), 0);
    for (int kk = 0; kk < D; ++kk) {
      const int k = k0 - 1 + kk;
      if (k < 0 || k >= cz) continue;
      for (int j = 0; j < cy; ++j) flagLine(j, k, at(f, j + 1, kk));
    }
    // Erosion along x (every line), then y (lines 1 .. H-2 of every layer line).
    for (int kk = 0; kk < D; ++kk)
      for (int jj = 0; jj < H; ++jj) {
        const std::uint64_t* __restrict a = at(f, jj, kk);
        std::uint64_t* __restrict o = at(ex, jj, kk);
        for (std::size_t w = 0; w < nw; ++w) {
          const std::uint64_t left = (a[w] << 1) | (w > 0 ? a[w - 1] >> 63 : 0);
          const std::uint64_t right = (a[w] >> 1) | (w + 1 < nw ? a[w + 1] << 63 : 0);
          o[w] = a[w] & left & right;
        }
      }
    for (int kk = 0; kk < D; ++kk)
      for (int jj = 1; jj < H - 1; ++jj) {
        const std::uint64_t *__restrict lo = at(ex, jj - 1, kk), *__restrict mid = at(ex, jj, kk), *__restrict hi = at(ex, jj + 1, kk);
        std::uint64_t* __restrict o = at(ey, jj, kk);
        for (std::size_t w = 0; w < nw; ++w) o[w] = lo[w] & mid[w] & hi[w];
      }
    // z, the boundary bits (into ex, no longer needed) and their runs.
    std::uint64_t ne = 0, bd = 0;
    for (int kk = 1; kk < D - 1; ++kk)
      for (int jj = 1; jj < H - 1; ++jj) {
        const std::uint64_t* __restrict fl = at(f, jj, kk);
        const std::uint64_t *__restrict e0 = at(ey, jj, kk - 1), *__restrict e1 = at(ey, jj, kk), *__restrict e2 = at(ey, jj, kk + 1);
        std::uint64_t* __restrict bl = at(ex, jj, kk);
        bool anyBoundary = false;
        for (std::size_t w = 0; w < nw; ++w) {
          ne += static_cast<std::uint64_t>(__builtin_popcountll(fl[w]));
          bl[w] = fl[w] & ~(e0[w] & e1[w] & e2[w]);
          anyBoundary |= bl[w] != 0;
        }
        if (!anyBoundary) continue;
        const int j = jj - 1, k = k0 + kk - 1;
        for (int at0 = nextBit(bl, 0, true); at0 < cx;) {
          const int end = nextBit(bl, at0, false);
          runs.push_back({static_cast<std::uint16_t>(at0), static_cast<std::uint16_t>(j), static_cast<std::uint16_t>(k),
                          static_cast<std::uint16_t>(end - at0)});
          bd += static_cast<std::uint64_t>(end - at0);
          at0 = end < cx ? nextBit(bl, end, true) : cx;
        }
      }
    nonEmpty += ne;
    boundary += bd;
    // Blocks of BC^3 cells: non-empty when one of their cells is. The OR of a block row's
    // lines, pairs of bits ORed, the even bits gathered: 32 blocks a word.
    static_assert(BoundaryCells::kBlockCells == 2, "pairs of bits");
    for (int k = k0; k < k1; k += BC)
      for (int j = 0; j < cy; j += BC) {
        std::uint8_t* __restrict out = &b.blockNonEmpty[b.blockIndex(0, j / BC, k / BC)];
        for (std::size_t w = 0; w < nw; ++w) {
          std::uint64_t m = 0;
          for (int dk = 0; dk < BC && k + dk < k1; ++dk)
            for (int dj = 0; dj < BC && j + dj < cy; ++dj) m |= at(f, j + dj + 1, k + dk - k0 + 1)[w];
          if (m == 0) continue;
          m = (m | (m >> 1)) & 0x5555555555555555ull;  // block t's flag at bit 2t
          m = (m | (m >> 1)) & 0x3333333333333333ull;
          m = (m | (m >> 2)) & 0x0F0F0F0F0F0F0F0Full;
          m = (m | (m >> 4)) & 0x00FF00FF00FF00FFull;
          m = (m | (m >> 8)) & 0x0000FFFF0000FFFFull;
          m = (m | (m >> 16)) & 0x00000000FFFFFFFFull;
          for (; m; m &= m - 1) out[w * 32 + static_cast<std::size_t>(__builtin_ctzll(m))] = 1;
        }
      }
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
  assignOnHugePages(b.blockNonEmpty, static_cast<std::size_t>(b.bx) * b.by * b.bz);  // renderer/huge_pages.h
  if (g.cellCount() == 0) return b;
  const std::vector<std::uint8_t> state = brickStates(g, bins);
  const LayerBuilder<T> L(g, codes, bins, state);
  const int layers = g.bricks.bz;
  std::vector<std::vector<CellRun>> layerRuns(static_cast<std::size_t>(layers));
  // Per-thread layer buffers, allocated before the parallel region.
  const int threads = std::max(1, std::min(omp_get_max_threads(), layers));
  std::vector<std::vector<std::uint64_t>> buf(static_cast<std::size_t>(threads) * 3);
  for (auto& w : buf) w.resize(L.layerWords());
  std::uint64_t nonEmpty = 0, boundary = 0;
  ParallelGuard guard("boundary.cells");  // renderer/parallel_guard.h
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads) reduction(+ : nonEmpty, boundary)
  for (int bk = 0; bk < layers; ++bk) {
    guard.run([&] {
      const std::size_t t = static_cast<std::size_t>(omp_get_thread_num()) * 3;
      L.layer(bk, buf[t].data(), buf[t + 1].data(), buf[t + 2].data(), layerRuns[static_cast<std::size_t>(bk)], b, nonEmpty,
              boundary);
    });
  }
  guard.rethrow();
  std::size_t total = 0;
  for (auto& r : layerRuns) total += r.size();
  b.runs.reserve(total);
  for (auto& r : layerRuns) b.runs.insert(b.runs.end(), r.begin(), r.end());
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
