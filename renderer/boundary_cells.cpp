#include "renderer/boundary_cells.h"

#include <omp.h>

#include <algorithm>
#include <cstring>

#include "renderer/parallel_guard.h"

namespace tcvol {

namespace {

enum : std::uint8_t { kEmpty = 0, kMixed = 1, kFull = 2 };
static_assert(BoundaryCells::kBlockCells == 2 && BrickRanges::kBrickCells % 2 == 0, "layers own whole blocks of two cells");

// Per brick: empty (no opacity in its code range), full (opacity everywhere in it) or mixed.
std::vector<std::uint8_t> brickStates(const Grid& g, const OpacityBins& bins) {
  const BrickRanges& r = g.bricks;
  std::vector<std::uint8_t> state(r.lo.size());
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
  return state;
}

// One brick layer of cells [k0, k1) at a time, as byte flags over the whole x-y extent plus a
// one-cell apron on every side (outside the grid: empty):
//   1. non-empty flags: 0 for empty bricks, 1 for full ones, the corners' range looked up only
//      in mixed bricks (per code: the opaque-prefix count below its lowest and above its
//      highest TF table entry, so a cell is non-empty when pHi[max] > pLo[min]);
//   2. "all 27 neighbours non-empty" as a separable erosion (x, y, z: byte ANDs over lines);
//   3. boundary = non-empty and not eroded, scanned into runs; the 2^3-cell blocks' flags.
// The layers own disjoint cells and blocks (kBrickCells is a multiple of kBlockCells), so
// they run in parallel and the result does not depend on the thread count.
template <class T>
struct LayerBuilder {
  const Grid& g;
  const T* v;
  const std::vector<std::uint8_t>& state;
  std::vector<int> pLo, pHi;  // per code
  int cx, cy, cz, W, H;       // W x H: a layer's lines with the apron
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
    W = cx + 2;
    H = cy + 2;
    sy = static_cast<std::size_t>(g.nx);
    sz = sy * static_cast<std::size_t>(g.ny);
  }

  // The first index >= i whose bit is `set` (cx if none); bits past cx are 0.
  int nextBit(const std::vector<std::uint64_t>& bits, int i, bool set) const {
    std::size_t w = static_cast<std::size_t>(i) / 64;
    std::uint64_t m = (set ? bits[w] : ~bits[w]) & (~0ull << (i % 64));
    while (m == 0) {
      if (++w >= bits.size()) return cx;
      m = set ? bits[w] : ~bits[w];
    }
    return std::min(cx, static_cast<int>(w * 64) + __builtin_ctzll(m));
  }

  std::size_t layerBytes() const { return static_cast<std::size_t>(W) * H * (BrickRanges::kBrickCells + 2); }

  // The non-empty flags of cell line (j, k) (inside the grid) into line[0 .. cx).
  void flagLine(int j, int k, std::uint8_t* line) const {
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
      if (s == kFull) {
        std::memset(line + i0, 1, static_cast<std::size_t>(n));
        continue;
      }
      for (int t = 0; t <= n; ++t) {  // per voxel column: the 4 voxels of (y, z)
        const int i = i0 + t;
        cmin[t] = std::min(std::min(r00[i], r01[i]), std::min(r10[i], r11[i]));
        cmax[t] = std::max(std::max(r00[i], r01[i]), std::max(r10[i], r11[i]));
      }
      for (int t = 0; t < n; ++t) {
        const T mn = std::min(cmin[t], cmin[t + 1]), mx = std::max(cmax[t], cmax[t + 1]);
        line[i0 + t] = hi[mx] > lo[mn];
      }
    }
  }

  // Layer bk: its runs (k, j, i order) appended to `runs`; counts added; blocks written.
  void layer(int bk, std::uint8_t* f, std::uint8_t* ex, std::uint8_t* ey, std::vector<std::uint64_t>& lineBits, std::vector<CellRun>& runs,
             BoundaryCells& b, std::uint64_t& nonEmpty, std::uint64_t& boundary) const {
    const int B = BrickRanges::kBrickCells, BC = BoundaryCells::kBlockCells;
    const BrickRanges& R = g.bricks;
    // Locals, not members: byte stores may alias anything, which would keep the compiler from
    // vectorising loops bounded by members.
    const int cx = this->cx, cy = this->cy, W = this->W, H = this->H;
    bool any = false;
    for (int bj = 0; bj < R.by && !any; ++bj)
      for (int bi = 0; bi < R.bx && !any; ++bi) any = state[R.index(bi, bj, bk)] != kEmpty;
    if (!any) return;  // no non-empty cell in the layer: no boundary cell, no block
    const int k0 = bk * B, k1 = std::min(k0 + B, cz), D = k1 - k0 + 2;
    const std::size_t lineW = static_cast<std::size_t>(W), plane = lineW * H;
    auto at = [&](std::uint8_t* a, int jj, int kk) { return a + lineW * (static_cast<std::size_t>(jj) + static_cast<std::size_t>(H) * kk); };
    std::memset(f, 0, plane * D);
    for (int kk = 0; kk < D; ++kk) {
      const int k = k0 - 1 + kk;
      if (k < 0 || k >= cz) continue;
      for (int j = 0; j < cy; ++j) flagLine(j, k, at(f, j + 1, kk) + 1);
    }
    // Erosion along x (every line), then y (lines 1 .. H-2 of every layer line).
    for (int kk = 0; kk < D; ++kk)
      for (int jj = 0; jj < H; ++jj) {
        const std::uint8_t* __restrict a = at(f, jj, kk);
        std::uint8_t* __restrict o = at(ex, jj, kk);
        o[0] = o[W - 1] = 0;
        for (int c = 1; c < W - 1; ++c) o[c] = a[c - 1] & a[c] & a[c + 1];
      }
    for (int kk = 0; kk < D; ++kk)
      for (int jj = 1; jj < H - 1; ++jj) {
        const std::uint8_t *__restrict lo = at(ex, jj - 1, kk), *__restrict mid = at(ex, jj, kk), *__restrict hi = at(ex, jj + 1, kk);
        std::uint8_t* __restrict o = at(ey, jj, kk);
        for (int c = 0; c < W; ++c) o[c] = lo[c] & mid[c] & hi[c];
      }
    // z, the boundary flags (into ex, no longer needed) and their runs.
    std::uint64_t ne = 0, bd = 0;
    std::vector<std::uint64_t>& bits = lineBits;
    for (int kk = 1; kk < D - 1; ++kk)
      for (int jj = 1; jj < H - 1; ++jj) {
        const std::uint8_t* __restrict fl = at(f, jj, kk) + 1;
        const std::uint8_t *__restrict e0 = at(ey, jj, kk - 1) + 1, *__restrict e1 = at(ey, jj, kk) + 1,
                           *__restrict e2 = at(ey, jj, kk + 1) + 1;
        std::uint8_t* __restrict bl = at(ex, jj, kk) + 1;
        unsigned sum = 0;
        for (int i = 0; i < cx; ++i) {
          sum += fl[i];
          bl[i] = fl[i] & static_cast<std::uint8_t>((e0[i] & e1[i] & e2[i]) ^ 1);
        }
        ne += sum;
        const int j = jj - 1, k = k0 + kk - 1;
        // The line's boundary flags as bits (8 bytes of 0/1 to 8 bits by one multiply), then
        // the runs from bit scans.
        std::fill(bits.begin(), bits.end(), 0);
        int i = 0;
        for (; i + 8 <= cx; i += 8) {
          std::uint64_t w;
          std::memcpy(&w, bl + i, 8);
          if (w) bits[static_cast<std::size_t>(i) / 64] |= ((w * 0x0102040810204080ull) >> 56) << (i % 64);
        }
        for (; i < cx; ++i)
          if (bl[i]) bits[static_cast<std::size_t>(i) / 64] |= 1ull << (i % 64);
        for (int at0 = nextBit(bits, 0, true); at0 < cx;) {
          const int end = nextBit(bits, at0, false);
          runs.push_back({static_cast<std::uint16_t>(at0), static_cast<std::uint16_t>(j), static_cast<std::uint16_t>(k),
                          static_cast<std::uint16_t>(end - at0)});
          bd += static_cast<std::uint64_t>(end - at0);
          at0 = end < cx ? nextBit(bits, end, true) : cx;
        }
      }
    nonEmpty += ne;
    boundary += bd;
    // Blocks of BC^3 cells: non-empty when one of their cells is.
    for (int k = k0; k < k1; k += BC)
      for (int j = 0; j < cy; j += BC) {
        std::uint8_t* __restrict out = &b.blockNonEmpty[b.blockIndex(0, j / BC, k / BC)];
        const int bx = b.bx;
        for (int dk = 0; dk < BC && k + dk < k1; ++dk)
          for (int dj = 0; dj < BC && j + dj < cy; ++dj) {
            const std::uint8_t* __restrict fl = at(f, j + dj + 1, k + dk - k0 + 1) + 1;  // cx + 1 readable: the apron
            for (int x = 0; x < bx; ++x) out[x] |= fl[2 * x] | fl[2 * x + 1];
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
  b.blockNonEmpty.assign(static_cast<std::size_t>(b.bx) * b.by * b.bz, 0);
  if (g.cellCount() == 0) return b;
  const std::vector<std::uint8_t> state = brickStates(g, bins);
  const LayerBuilder<T> L(g, codes, bins, state);
  const int layers = g.bricks.bz;
  std::vector<std::vector<CellRun>> layerRuns(static_cast<std::size_t>(layers));
  // Per-thread layer buffers, allocated before the parallel region.
  const int threads = std::max(1, std::min(omp_get_max_threads(), layers));
  std::vector<std::vector<std::uint8_t>> buf(static_cast<std::size_t>(threads) * 3);
  for (auto& v : buf) v.resize(L.layerBytes());
  std::vector<std::vector<std::uint64_t>> lineBits(static_cast<std::size_t>(threads),
                                                   std::vector<std::uint64_t>(static_cast<std::size_t>(cx + 63) / 64));
  std::uint64_t nonEmpty = 0, boundary = 0;
  ParallelGuard guard("boundary.cells");  // renderer/parallel_guard.h
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads) reduction(+ : nonEmpty, boundary)
  for (int bk = 0; bk < layers; ++bk) {
    guard.run([&] {
      const std::size_t t = static_cast<std::size_t>(omp_get_thread_num()) * 3;
      L.layer(bk, buf[t].data(), buf[t + 1].data(), buf[t + 2].data(), lineBits[t / 3], layerRuns[static_cast<std::size_t>(bk)], b,
              nonEmpty, boundary);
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
