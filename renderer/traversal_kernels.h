#pragma once
// The per-sample arithmetic of the traversal (renderer/traversal.cpp; docs/renderer.md), shared
// by the one-ray-at-a-time path there and the ray packets of renderer/ray_packet.cpp: the
// frame's constants, classification, shading, compositing, cell lookup and interpolation, and
// the gradient's corner faces. Both paths call these same functions (or do their operations
// lane by lane in the same order), so a ray's pixel does not depend on which path cast it.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>

#include <glm/vec3.hpp>

#include "renderer/boundary_cells.h"
#include "renderer/clip_region.h"
#include "renderer/settings.h"
#include "renderer/transfer_function.h"
#include "renderer/traversal.h"

namespace tcvol::traversal_detail {

typedef float v4 __attribute__((vector_size(16)));
typedef int v4i __attribute__((vector_size(16)));

struct Frame {
  const void* codes;  // voxel codes (T = u8 or u16), x fastest
  float scale;        // v = code * scale
  const std::uint8_t* dist;  // empty distance per block (null: no skipping)
  const float* tf;
  int n[3];
  std::size_t vs[3];  // voxel strides
  std::size_t ds[3];  // block strides of the empty distance
  float gc[3], g1[3];  // gradient factors: scale / (2 s_a) (central), scale / s_a (one-sided)
  v4 gcv;              // gc[0..2], 0
  glm::dvec3 origin, invSpacing, halfExtent, w, dw;
  SampleLattice lat;
  float ert;
  glm::vec3 light;
  bool adaptive;
  float dens;  // density threshold in code units
  bool simd;
  const ClipRegion* clip;  // null: nothing clipped
  Composite composite;
  // MIP / MinIP: the grid's brick ranges (Grid::bricks; null: no brick skipping), their
  // strides, and the grid's offset in the whole grid (a part's bricks are its own).
  // The grid's own cells in whole-grid indices, per axis: [0, n - 2] for a whole grid, the
  // part's cells for a part (the packet kernel clamps its idle lanes to them).
  float cellLo[3] = {0, 0, 0}, cellHi[3] = {0, 0, 0};
  const std::uint16_t* brickLo = nullptr;
  const std::uint16_t* brickHi = nullptr;
  std::size_t bs[3] = {0, 0, 0};
  int brickOff[3] = {0, 0, 0};
  // Pre-integrated classification (renderer/preintegration.h): the (preN + 1)^2 table, null
  // when the frame post-classifies; `opaque` the prefix count of the TF table's opaque
  // entries (OpacityBins::prefix).
  const float* pre = nullptr;
  int preN = 0;
  const int* opaque = nullptr;
};

constexpr int kBlockShift = 1;  // BoundaryCells::kBlockCells == 2
static_assert(BoundaryCells::kBlockCells == 1 << kBlockShift);

inline std::size_t blockOf(const Frame& F, int i, int j, int k) {
  return static_cast<std::size_t>(i >> kBlockShift) * F.ds[0] + static_cast<std::size_t>(j >> kBlockShift) * F.ds[1] +
         static_cast<std::size_t>(k >> kBlockShift) * F.ds[2];
}

struct Accum {
  alignas(16) float C[4] = {0, 0, 0, 0};  // colour; C[3] is scratch for 4-wide arithmetic
  float A = 0;
};

struct FaceTable;

// What one row (or block of rows) of rays counts, and the scratch its rays share.
struct Counts {
  std::uint64_t samples = 0, needed = 0, cast = 0, viable = 0;
  std::uint64_t packed = 0;  // rays cast by the packet path (renderer/ray_packet.h)
  std::unique_ptr<FaceTable> faces;  // allocated by the first shaded ray
};

// Classify, shade and composite one sample; true once the ray is opaque enough to stop.
// `val` is in code units; the gradient (world xyz, per unit length of v) is computed by
// `grad` only when the sample is visible and shading is on.
// The table at `val` (code units): its entry e, the fraction bf toward the next, the opacity.
inline float classify(const Frame& F, float val, const float*& e, float& bf) {
  float tv = std::min(std::max(val * F.scale, 0.f), 1.f) * static_cast<float>(TfTable::kBins);
  int bi = static_cast<int>(tv);
  if (bi > TfTable::kBins - 1) bi = TfTable::kBins - 1;
  bf = tv - static_cast<float>(bi);
  e = F.tf + bi * 4;
  return e[3] + bf * (e[7] - e[3]);
}

// The colour between table entries e and e + 4: the four channels lerped at once (per lane
// the same IEEE operations as one at a time).
inline v4 colourAt(const float* e, float bf) {
  v4 lo, hi;
  __builtin_memcpy(&lo, e, 16);
  __builtin_memcpy(&hi, e + 4, 16);
  return lo + bf * (hi - lo);
}

// The head-light of docs/rendering-model.md section 3 at gradient g: false where |g| < 1e-6
// (the sample keeps its colour), else diff = ka + kd |n.l| and spec = ks |n.h|^p (h = l).
inline bool headLight(const Frame& F, const float* g, float& diff, float& spec) {
  const float len = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
  if (!(len >= 1e-6f)) return false;
  const float ndl = std::abs(g[0] * F.light.x + g[1] * F.light.y + g[2] * F.light.z) / len;
  const float n2 = ndl * ndl, n4 = n2 * n2, n8 = n4 * n4, n16 = n8 * n8;
  spec = 0.2f * (n16 * n4);  // ks |n.h|^20
  diff = 0.3f + 0.7f * ndl;
  return true;
}

template <bool Shade, class Grad>
inline bool composite(const Frame& F, float val, Grad&& grad, Accum& acc) {
  const float* e;
  float bf;
  const float alpha = classify(F, val, e, bf);
  if (alpha <= 0.f) return false;
  v4 c = colourAt(e, bf);
  if constexpr (Shade) {
    alignas(16) float g[4];
    grad(g);
    float diff, spec;
    if (headLight(F, g, diff, spec)) c = c * diff + spec;
  }
  const float wgt = (1.f - acc.A) * alpha;
  v4 C;
  __builtin_memcpy(&C, acc.C, 16);
  C += wgt * c;  // lane 3 is not used
  __builtin_memcpy(acc.C, &C, 16);
  acc.A += wgt;
  return acc.A >= F.ert;
}

// Pre-integrated classification of the segment whose value goes from sf to sb (code units):
// the premultiplied colour and the opacity (lane 3) of the segment, bilinear in the table
// between its nodes. A segment over values where the TF table has no opaque entry (those the
// post-classified lookup would weigh) is zero exactly, as its samples would be: so a segment
// between two samples in empty cells adds nothing, and skipping them stays exact.
inline v4 classifySegment(const Frame& F, float sf, float sb) {
  const float one = 1.f, zero = 0.f;
  float a = sf * F.scale, b = sb * F.scale;
  a = a < zero ? zero : (one < a ? one : a);
  b = b < zero ? zero : (one < b ? one : b);
  // The TF table entries with weight in [min, max]: the floor of the lower, the ceiling of
  // the upper (clamped like classify()).
  const float lo = a < b ? a : b, hi = a < b ? b : a;
  const float xl = lo * static_cast<float>(TfTable::kBins), xh = hi * static_cast<float>(TfTable::kBins);
  int el = static_cast<int>(xl), eh = static_cast<int>(xh);
  if (el > TfTable::kBins - 1) el = TfTable::kBins - 1;
  if (eh > TfTable::kBins - 1) eh = TfTable::kBins - 1;
  if (xh - static_cast<float>(eh) > zero) ++eh;
  if (F.opaque[eh + 1] - F.opaque[el] <= 0) return v4{0, 0, 0, 0};
  const float yf = a * static_cast<float>(F.preN), yb = b * static_cast<float>(F.preN);
  int i = static_cast<int>(yf), j = static_cast<int>(yb);
  if (i > F.preN - 1) i = F.preN - 1;
  if (j > F.preN - 1) j = F.preN - 1;
  const float fi = yf - static_cast<float>(i), fj = yb - static_cast<float>(j);
  const std::size_t row = static_cast<std::size_t>(F.preN + 1) * 4;
  const float* e = F.pre + static_cast<std::size_t>(i) * row + static_cast<std::size_t>(j) * 4;
  v4 e00, e01, e10, e11;
  __builtin_memcpy(&e00, e, 16);
  __builtin_memcpy(&e01, e + 4, 16);
  __builtin_memcpy(&e10, e + row, 16);
  __builtin_memcpy(&e11, e + row + 4, 16);
  const v4 x0 = e00 + fj * (e01 - e00);
  const v4 x1 = e10 + fj * (e11 - e10);
  return x0 + fi * (x1 - x0);
}

// composite() for a pre-integrated segment from sf to sb: shaded with the gradient at the
// back sample (grad), the premultiplied colour c becomes c (ka + kd |n.l|) + alpha ks |n.h|^p.
template <bool Shade, class Grad>
inline bool compositeSegment(const Frame& F, float sf, float sb, Grad&& grad, Accum& acc) {
  v4 c = classifySegment(F, sf, sb);
  const float alpha = c[3];
  if (alpha <= 0.f) return false;
  if constexpr (Shade) {
    alignas(16) float g[4];
    grad(g);
    float diff, spec;
    if (headLight(F, g, diff, spec)) c = c * diff + alpha * spec;
  }
  const float wgt = 1.f - acc.A;
  v4 C;
  __builtin_memcpy(&C, acc.C, 16);
  C += wgt * c;  // lane 3 is not used
  __builtin_memcpy(acc.C, &C, 16);
  acc.A += wgt * alpha;
  return acc.A >= F.ert;
}

// One sample's classification and compositing, post-classified or (Pre) as the segment from
// the previous sample's value sf.
template <bool Pre, bool Shade, class Grad>
inline bool compositeSample(const Frame& F, float sf, float val, Grad&& grad, Accum& acc) {
  if constexpr (Pre) return compositeSegment<Shade>(F, sf, val, grad, acc);
  else return composite<Shade>(F, val, grad, acc);
}

// Cell and fraction along one axis. Samples lie inside the box of voxel centres (the lattice
// is clipped to it), up to float rounding: a position a hair below 0 truncates to cell 0 with
// a tiny negative fraction, one a hair above n - 1 lands in the last cell with f a hair above 1.
inline void cellOf(float p, int n, int& i0, float& f) {
  // Clamping p before truncation gives the same cell as clamping the truncated index.
  const int i = static_cast<int>(std::max(std::min(p, static_cast<float>(n - 2)), 0.f));
  i0 = i;
  f = p - static_cast<float>(i);
}

// The value (code units) interpolated on one voxel layer over the in-plane axes with strides
// su, sv.
template <class T>
inline float bilinear(const T* v, std::size_t base, std::size_t su, std::size_t sv, float fu, float fv) {
  const T* c = v + base;
  const float c00 = c[0], c10 = c[su], c01 = c[sv], c11 = c[sv + su];
  const float a = c00 + fu * (c10 - c00);
  const float b = c01 + fu * (c11 - c01);
  return a + fv * (b - a);
}

// The contract's gradient at one voxel (docs/rendering-model.md section 3) in difference
// units: the central difference of the codes, or twice the one-sided difference on the border
// voxels, so that gradient = units * scale / (2 s_a) everywhere. c: the voxel's coordinates.
template <class T>
inline void voxelGradUnits(const Frame& F, const T* v, std::size_t idx, const int c[3], int* d) {
  for (int a = 0; a < 3; ++a) {
    const std::size_t s = F.vs[a];
    const int here = v[idx];
    if (c[a] > 0 && c[a] < F.n[a] - 1) d[a] = static_cast<int>(v[idx + s]) - static_cast<int>(v[idx - s]);
    else if (c[a] == 0) d[a] = 2 * (static_cast<int>(v[idx + s]) - here);
    else d[a] = 2 * (here - static_cast<int>(v[idx - s]));
  }
}

// The gradient differences at the 4 corners of a cell face on one voxel layer: corner (base,
// coordinates c) and its in-plane neighbours along axes U, V, as floats (exact integers),
// unscaled: what gradBilinear() interpolates, and what castOptimal keeps for the next samples.
struct CornerSet {
  std::size_t base = ~std::size_t(0);
  alignas(16) float d[4][4];  // corners (0,0), (1,0), (0,1), (1,1) in (U, V); xyz and 0
};

template <class T>
inline void cornerDiffs(const Frame& F, const T* v, std::size_t base, const int c[3], int U, int V, CornerSet& out) {
  const std::size_t sU = F.vs[U], sV = F.vs[V];
  const int A = 3 - U - V;
  out.base = base;
  // Interior: 1 <= c[U], c[U] + 2 <= n[U] - 1 (likewise V), 1 <= c[A] <= n[A] - 2.
  // (Not the unsigned x - 1 <= hi - 1: for hi <= 0, a grid of 2 or 3 voxels along the axis,
  // hi - 1 wraps and every cell would pass, reading outside the codes.)
  auto within = [](int x, int hi) { return x >= 1 && x <= hi; };
  if (within(c[U], F.n[U] - 3) && within(c[V], F.n[V] - 3) && within(c[A], F.n[A] - 2)) [[likely]] {
    // Every corner is interior on every axis: central differences only, converted to floats
    // four at a time (exact: differences of codes).
    const std::ptrdiff_t s1 = static_cast<std::ptrdiff_t>(F.vs[1]), s2 = static_cast<std::ptrdiff_t>(F.vs[2]);
    auto corner = [&](std::size_t idx, float* e) {
      const T* q = v + idx;
      const v4i di = {static_cast<int>(q[1]) - static_cast<int>(q[-1]), static_cast<int>(q[s1]) - static_cast<int>(q[-s1]),
                      static_cast<int>(q[s2]) - static_cast<int>(q[-s2]), 0};
      const v4 df = __builtin_convertvector(di, v4);
      __builtin_memcpy(e, &df, 16);
    };
    corner(base, out.d[0]);
    corner(base + sU, out.d[1]);
    corner(base + sV, out.d[2]);
    corner(base + sU + sV, out.d[3]);
    return;
  }
  alignas(16) int d[4][4] = {};
  int q[3] = {c[0], c[1], c[2]};
  voxelGradUnits(F, v, base, q, d[0]);
  q[U] += 1;
  voxelGradUnits(F, v, base + sU, q, d[1]);
  q[V] += 1;
  voxelGradUnits(F, v, base + sU + sV, q, d[3]);
  q[U] -= 1;
  voxelGradUnits(F, v, base + sV, q, d[2]);
  for (int k = 0; k < 4; ++k)
    for (int a = 0; a < 4; ++a) out.d[k][a] = static_cast<float>(d[k][a]);
}

// The bilinear interpolation of a corner set at (fu, fv), scaled to world units. Simd: the
// same IEEE operations per component with vector extensions, so both give equal results.
template <bool Simd>
inline void interpCorners(const Frame& F, const CornerSet& cs, float fu, float fv, float* out) {
  if constexpr (Simd) {
    v4 a00, a10, a01, a11;
    __builtin_memcpy(&a00, cs.d[0], 16);
    __builtin_memcpy(&a10, cs.d[1], 16);
    __builtin_memcpy(&a01, cs.d[2], 16);
    __builtin_memcpy(&a11, cs.d[3], 16);
    const v4 a = a00 + fu * (a10 - a00);
    const v4 b = a01 + fu * (a11 - a01);
    const v4 r = (a + fv * (b - a)) * F.gcv;
    __builtin_memcpy(out, &r, 16);
  } else {
    for (int k = 0; k < 4; ++k) {
      const float a = cs.d[0][k] + fu * (cs.d[1][k] - cs.d[0][k]);
      const float b = cs.d[2][k] + fu * (cs.d[3][k] - cs.d[2][k]);
      out[k] = (a + fv * (b - a)) * (k < 3 ? F.gc[k] : 0.f);
    }
  }
}

// The gradient interpolated on one voxel layer like bilinear(), in world units.
template <class T, bool Simd>
inline void gradBilinear(const Frame& F, const T* v, std::size_t base, const int c[3], int U, int V, float fu, float fv,
                         float* out) {
  CornerSet cs;
  cornerDiffs(F, v, base, c, U, V, cs);
  interpCorners<Simd>(F, cs, fu, fv, out);
}

// The corner sets the rays of one row (or one block of rows) computed, direct-mapped by base:
// consecutive samples of a ray mostly stand in the same cells (a step moves 1/m of a cell),
// and neighbouring rays cross the same cells where pixels are smaller than cells, so a set is
// computed once for all of them. A set is a function of its base alone (the frame fixes the
// face's axes), so the table changes no bit.
struct FaceTable {
  static constexpr int kBits = 9;
  CornerSet sets[1 << kBits];
  template <class T>
  const CornerSet& get(const Frame& F, const T* v, std::size_t base, const int c[3], int U, int V) {
    CornerSet& s = sets[(base * 0x9E3779B97F4A7C15ull) >> (64 - kBits)];
    if (s.base != base) [[unlikely]]
      cornerDiffs(F, v, base, c, U, V, s);
    return s;
  }
};

// MIP / MinIP (castExtreme, renderer/traversal.cpp): whether no sample of cell c (whole-grid
// cell indices) can beat the extreme `best` found so far: the cell's brick's codes all lie
// below it (MinIP: above), the bound widened by 2^-18 of itself and 2^-18 code, more than the
// float rounding of an interpolated value beyond its corners' codes.
template <bool Max>
inline bool extremeCannotChange(const Frame& F, const int c[3], float best) {
  if (!F.brickHi) return false;
  constexpr int kShift = 3;
  static_assert(BrickRanges::kBrickCells == 1 << kShift);
  const std::size_t b = static_cast<std::size_t>((c[0] - F.brickOff[0]) >> kShift) * F.bs[0] +
                        static_cast<std::size_t>((c[1] - F.brickOff[1]) >> kShift) * F.bs[1] +
                        static_cast<std::size_t>((c[2] - F.brickOff[2]) >> kShift) * F.bs[2];
  constexpr float kRel = 0x1p-18f;
  if constexpr (Max) {
    const float hi = static_cast<float>(F.brickHi[b]);
    return hi + (hi * kRel + kRel) < best;
  } else {
    const float lo = static_cast<float>(F.brickLo[b]);
    return lo - (lo * kRel + kRel) > best;
  }
}

// The first sample after n, on the optimal lattice (reference axis A, m samples a layer
// interval, N layers), that may lie outside the brick of n's cell c: along the reference axis
// exactly from the layer index; in the plane from n's position (pu, pv) and the steps (su,
// sv), less a margin of 1/32 cell and 2^-20 of the position for its float rounding.
inline long extremeBrickExit(const Frame& F, int A, bool up, long m, long N, long n, const int c[3], float pu, float pv,
                             float su, float sv) {
  constexpr int kB = BrickRanges::kBrickCells;
  auto lowOf = [&](int a) { return ((c[a] - F.brickOff[a]) / kB) * kB + F.brickOff[a]; };
  const long loA = lowOf(A);
  long e = up ? (loA + kB) * m : (N - 1 - loA) * m + 1;
  auto inPlane = [&](int a, double p, double s) {
    if (s == 0) return;
    const double lo = lowOf(a), margin = 1.0 / 32 + std::abs(p) * 0x1p-20;
    const double dist = (s > 0 ? lo + kB - p : p - lo) - margin;
    if (dist <= 0) {
      e = std::min(e, n + 1);
      return;
    }
    const double steps = std::floor(dist / std::abs(s));  // huge for a step nearly 0: no limit then
    if (steps < static_cast<double>(e - n - 1)) e = n + 1 + static_cast<long>(steps);
  };
  inPlane((A + 1) % 3, pu, su);
  inPlane((A + 2) % 3, pv, sv);
  return e;
}

template <bool Simd>
inline void lerp4(const float* a, const float* b, float f, float* out) {
  if constexpr (Simd) {
    v4 va, vb;
    __builtin_memcpy(&va, a, 16);
    __builtin_memcpy(&vb, b, 16);
    const v4 r = va + f * (vb - va);
    __builtin_memcpy(out, &r, 16);
  } else {
    for (int k = 0; k < 4; ++k) out[k] = a[k] + f * (b[k] - a[k]);
  }
}

}  // namespace tcvol::traversal_detail
