#include "renderer/traversal.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tcvol {

SampleLattice chooseLattice(const Camera& cam, const Grid& g, const Settings& s) {
  SampleLattice lat;
  const double L0 = std::min({g.spacing.x, g.spacing.y, g.spacing.z});
  const double target = s.effectiveStep() * L0;
  lat.delta = target;
  if (!s.optimalInterpolation) return lat;
  int axis = 0;
  double best = -1;
  for (int a = 0; a < 3; ++a) {
    double rate = std::abs(cam.w[a]) / g.spacing[a];  // layers crossed per unit t
    if (rate > best * (1 + 1e-12)) {
      best = rate;
      axis = a;
    }
  }
  lat.optimal = true;
  lat.axis = axis;
  lat.deltaLayer = 1.0 / best;
  lat.perLayer = std::max(2, static_cast<int>(std::ceil(lat.deltaLayer / target - 1e-9)));
  lat.delta = lat.deltaLayer / lat.perLayer;
  return lat;
}

namespace {

struct Frame {
  const float* v;
  const float* vg;  // value and gradient, 4 floats a voxel (shading)
  const std::uint8_t* dist;  // empty distance per cell, voxel strides (null: no skipping)
  const float* tf;
  int n[3];
  std::size_t vs[3];  // voxel strides
  glm::dvec3 origin, invSpacing, halfExtent, w, dw;
  SampleLattice lat;
  float ert;
  glm::vec3 light;
  bool adaptive;
  float dens;
  bool simd;
};

struct Accum {
  float C[3] = {0, 0, 0};
  float A = 0;
};

struct Counts {
  std::uint64_t samples = 0, needed = 0, cast = 0, viable = 0;
};

// Classify, shade and composite one sample; true once the ray is opaque enough to stop.
template <bool Shade>
inline bool composite(const Frame& F, float val, const float* g, Accum& acc) {
  float tv = std::min(std::max(val, 0.f), 1.f) * static_cast<float>(TfTable::kBins);
  int bi = static_cast<int>(tv);
  if (bi > TfTable::kBins - 1) bi = TfTable::kBins - 1;
  const float bf = tv - static_cast<float>(bi);
  const float* e = F.tf + bi * 4;
  const float alpha = e[3] + bf * (e[7] - e[3]);
  if (alpha <= 0.f) return false;
  float r = e[0] + bf * (e[4] - e[0]), gg = e[1] + bf * (e[5] - e[1]), b = e[2] + bf * (e[6] - e[2]);
  if constexpr (Shade) {
    const float len = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
    if (len >= 1e-6f) {
      const float ndl = std::abs(g[0] * F.light.x + g[1] * F.light.y + g[2] * F.light.z) / len;
      const float n2 = ndl * ndl, n4 = n2 * n2, n8 = n4 * n4, n16 = n8 * n8;
      const float spec = 0.2f * (n16 * n4);  // ks |n.h|^20 with h = l (head-light)
      const float diff = 0.3f + 0.7f * ndl;
      r = r * diff + spec;
      gg = gg * diff + spec;
      b = b * diff + spec;
    }
  }
  const float wgt = (1.f - acc.A) * alpha;
  acc.C[0] += wgt * r;
  acc.C[1] += wgt * gg;
  acc.C[2] += wgt * b;
  acc.A += wgt;
  return acc.A >= F.ert;
}

// Cell and fraction along one axis. Samples lie inside the box of voxel centres (the lattice
// is clipped to it), up to float rounding: a position a hair below 0 truncates to cell 0 with
// a tiny negative fraction, one a hair above n - 1 lands in the last cell with f a hair above 1.
inline void cellOf(float p, int n, int& i0, float& f) {
  int i = static_cast<int>(p);
  if (i > n - 2) i = n - 2;
  if (i < 0) i = 0;
  i0 = i;
  f = p - static_cast<float>(i);
}

// Interpolation of what a sample needs: the value alone (unshaded, F.v) or the value and
// its gradient (shaded, F.vg: 4 floats a voxel), with GCC vector extensions (Simd) or a
// scalar loop. Both do the same IEEE operations per component, so their results are equal.
typedef float v4 __attribute__((vector_size(16)));
inline v4 load4(const float* p) {
  v4 r;
  __builtin_memcpy(&r, p, 16);
  return r;
}

template <bool Shade, bool Simd>
inline void bilinear(const Frame& F, std::size_t base, std::size_t su, std::size_t sv, float fu, float fv, float* out) {
  if constexpr (!Shade) {
    const float* c = F.v + base;
    const float a = c[0] + fu * (c[su] - c[0]);
    const float b = c[sv] + fu * (c[sv + su] - c[sv]);
    out[0] = a + fv * (b - a);
  } else if constexpr (Simd) {
    const float* c = F.vg + base * 4;
    const v4 c00 = load4(c), c10 = load4(c + su * 4), c01 = load4(c + sv * 4), c11 = load4(c + (su + sv) * 4);
    const v4 a = c00 + fu * (c10 - c00);
    const v4 b = c01 + fu * (c11 - c01);
    const v4 r = a + fv * (b - a);
    __builtin_memcpy(out, &r, 16);
  } else {
    const float* c = F.vg + base * 4;
    for (int k = 0; k < 4; ++k) {
      const float a = c[k] + fu * (c[su * 4 + k] - c[k]);
      const float b = c[sv * 4 + k] + fu * (c[(su + sv) * 4 + k] - c[sv * 4 + k]);
      out[k] = a + fv * (b - a);
    }
  }
}

template <bool Shade, bool Simd>
inline void lerpSample(const float* a, const float* b, float f, float* out) {
  if constexpr (Shade && Simd) {
    const v4 va = load4(a), vb = load4(b);
    const v4 r = va + f * (vb - va);
    __builtin_memcpy(out, &r, 16);
  } else {
    for (int k = 0; k < (Shade ? 4 : 1); ++k) out[k] = a[k] + f * (b[k] - a[k]);
  }
}

// Plain lattice: t = tIn + (n + 1/2) delta, trilinear everywhere.
template <bool Shade, bool Simd>
void castPlain(const Frame& F, const glm::dvec3& o, double tLo, double tHi, double tIn, Accum& acc, Counts& cnt) {
  const double d = F.lat.delta;
  const double anchor = tIn + 0.5 * d;
  const double nLo = std::ceil((tLo - anchor) / d), nHi = std::floor((tHi - anchor) / d);
  if (nHi < nLo) return;
  const glm::dvec3 b = (o + anchor * F.w - F.origin) * F.invSpacing;
  const glm::dvec3 s = d * F.dw;
  const float bx = static_cast<float>(b.x), by = static_cast<float>(b.y), bz = static_cast<float>(b.z);
  const float sx = static_cast<float>(s.x), sy = static_cast<float>(s.y), sz = static_cast<float>(s.z);
  const long n0 = static_cast<long>(nLo), n1 = static_cast<long>(nHi);
  std::uint64_t taken = 0, needed = 0;
  for (long n = n0; n <= n1; ++n) {
    const float fn = static_cast<float>(n);
    int i, j, k;
    float fx, fy, fz;
    cellOf(bx + fn * sx, F.n[0], i, fx);
    cellOf(by + fn * sy, F.n[1], j, fy);
    cellOf(bz + fn * sz, F.n[2], k, fz);
    // A sample in an empty cell has zero opacity exactly: skip it.
    const std::size_t base = i + F.vs[1] * j + F.vs[2] * k;
    if (F.dist && F.dist[base]) continue;
    ++needed;
    ++taken;
    alignas(16) float s0[4], s1[4], smp[4];
    bilinear<Shade, Simd>(F, base, 1, F.vs[1], fx, fy, s0);
    bilinear<Shade, Simd>(F, base + F.vs[2], 1, F.vs[1], fx, fy, s1);
    lerpSample<Shade, Simd>(s0, s1, fz, smp);
    if (composite<Shade>(F, smp[0], smp + 1, acc)) break;
  }
  cnt.samples += taken;
  cnt.needed += needed;
}

// Optimal interpolation (docs/renderer.md, "Optimal interpolation"): samples n sit at layer coordinate c0 + sigma n / m along
// the reference axis; every m-th is on a layer (bilinear), the others trilinear between the
// two layers, or (adaptive depth) the lerp of the neighbouring layer samples when those
// differ by less than the density threshold.
//
// Empty space: a sample in a cell at empty distance D >= 3 skips the next m (D - 2) samples.
// Each step moves 1/m of a cell along the reference axis and at most 1/m in the plane (the
// reference axis is the fastest), so those samples stay within ceil(j / m) <= D - 2 cells,
// plus one for float rounding of the in-plane position: inside the empty cube.
template <bool Shade, bool Simd, bool Adaptive, bool Skip>
void castOptimal(const Frame& F, const glm::dvec3& o, double tLo, double tHi, Accum& accOut, Counts& cnt) {
  const int A = F.lat.axis, U = (A + 1) % 3, V = (A + 2) % 3;
  const long m = F.lat.perLayer;
  const long N = F.n[A];
  const double d = F.lat.delta;
  const glm::dvec3 p0 = (o - F.origin) * F.invSpacing;
  const bool up = F.dw[A] > 0;
  const double c0 = up ? 0.0 : N - 1.0;
  const double tA = (c0 - p0[A]) / F.dw[A];
  const long nMax = m * (N - 1);
  const long n0 = std::max(0L, static_cast<long>(std::ceil((tLo - tA) / d)));
  const long n1 = std::min(nMax, static_cast<long>(std::floor((tHi - tA) / d)));
  if (n1 < n0) return;
  const float bu = static_cast<float>(p0[U] + tA * F.dw[U]), bv = static_cast<float>(p0[V] + tA * F.dw[V]);
  const float su = static_cast<float>(d * F.dw[U]), sv = static_cast<float>(d * F.dw[V]);
  const std::size_t vA = F.vs[A], vU = F.vs[U], vV = F.vs[V];
  const int nU = F.n[U], nV = F.n[V];
  const float invM = 1.f / static_cast<float>(m);
  const std::uint8_t* dist = F.dist;
  const float dens = F.dens;

  // The layer samples around the current interval (adaptive depth): value (and gradient) at
  // layer sample leftN (valid only when it was non-empty) and rightN (the next layer).
  alignas(16) float leftS[4] = {0, 0, 0, 0}, rightS[4] = {0, 0, 0, 0};
  long leftN = -1, rightN = -1;

  Accum acc = accOut;
  std::uint64_t taken = 0, needed = 0;
  alignas(16) float smp[4] = {0, 0, 0, 0};
  // Layer interval k, sample r within it (n = k m + r).
  long k = 0, r = 0;
  std::size_t layerV = 0, lowerV = 0, layerCell = 0;
  auto offsets = [&] {  // of interval k
    const long L = up ? k : N - 1 - k;
    layerV = static_cast<std::size_t>(L) * vA;
    lowerV = static_cast<std::size_t>(up ? k : N - 2 - k) * vA;  // unused on the last layer
    layerCell = static_cast<std::size_t>(std::min(L, N - 2)) * vA;
  };
  auto enter = [&](long n) {  // at sample n: a division, only at the start and after a jump
    k = n / m;
    r = n - k * m;
    offsets();
  };
  enter(n0);
  for (long n = n0; n <= n1; ++n, ++r) {
    if (r == m) {
      ++k;
      r = 0;
      offsets();
    }
    const float fn = static_cast<float>(n);
    int iu, iv;
    float fu, fv;
    cellOf(bu + fn * su, nU, iu, fu);
    cellOf(bv + fn * sv, nV, iv, fv);
    const std::size_t inPlane = iu * vU + iv * vV;
    if constexpr (Skip) {
      const int D = dist[(r == 0 ? layerCell : lowerV) + inPlane];
      if (D) {
        if (D >= 3) {
          n += m * (D - 2);  // the loop's ++n lands on the first sample not known to be empty
          enter(n + 1);
          --r;
        }
        continue;
      }
    }
    ++needed;
    if (r == 0) {
      if (Adaptive && rightN == n) {
        std::copy(rightS, rightS + 4, smp);  // computed ahead for the samples before it
      } else {
        ++taken;
        bilinear<Shade, Simd>(F, layerV + inPlane, vU, vV, fu, fv, smp);
      }
      if constexpr (Adaptive) {
        leftN = n;
        std::copy(smp, smp + 4, leftS);
      }
    } else {
      const float fr = static_cast<float>(r) * invM;
      bool done = false;
      const long nextLayer = n - r + m;
      if (Adaptive && leftN == n - r && nextLayer <= n1) {
        if (rightN != nextLayer) {
          // The next layer sample, at its own in-plane position.
          const float fnl = static_cast<float>(nextLayer);
          int ju, jv;
          float gu, gv;
          cellOf(bu + fnl * su, nU, ju, gu);
          cellOf(bv + fnl * sv, nV, jv, gv);
          const std::size_t L = up ? static_cast<std::size_t>(k + 1) : static_cast<std::size_t>(N - 2 - k);
          bilinear<Shade, Simd>(F, L * vA + ju * vU + jv * vV, vU, vV, gu, gv, rightS);
          rightN = nextLayer;
          ++taken;
        }
        if (std::abs(rightS[0] - leftS[0]) < dens) {
          lerpSample<Shade, Simd>(leftS, rightS, fr, smp);
          done = true;
        }
      }
      if (!done) {
        ++taken;
        alignas(16) float s0[4], s1[4];
        bilinear<Shade, Simd>(F, lowerV + inPlane, vU, vV, fu, fv, s0);
        bilinear<Shade, Simd>(F, lowerV + vA + inPlane, vU, vV, fu, fv, s1);
        lerpSample<Shade, Simd>(s0, s1, up ? fr : 1.f - fr, smp);
      }
    }
    if (composite<Shade>(F, smp[0], smp + 1, acc)) break;
  }
  accOut = acc;
  cnt.samples += taken;
  cnt.needed += needed;
}

// The castOptimal instance for this frame's switches.
template <bool Adaptive, bool Skip>
void castOptimalWith(const Frame& F, bool shading, const glm::dvec3& o, double tLo, double tHi, Accum& acc, Counts& cnt) {
  if (!shading) castOptimal<false, false, Adaptive, Skip>(F, o, tLo, tHi, acc, cnt);
  else if (F.simd) castOptimal<true, true, Adaptive, Skip>(F, o, tLo, tHi, acc, cnt);
  else castOptimal<true, false, Adaptive, Skip>(F, o, tLo, tHi, acc, cnt);
}

void castOptimalFor(const Frame& F, bool shading, const glm::dvec3& o, double tLo, double tHi, Accum& acc, Counts& cnt) {
  const bool skip = F.dist != nullptr;
  if (F.adaptive) {
    if (skip) castOptimalWith<true, true>(F, shading, o, tLo, tHi, acc, cnt);
    else castOptimalWith<true, false>(F, shading, o, tLo, tHi, acc, cnt);
  } else {
    if (skip) castOptimalWith<false, true>(F, shading, o, tLo, tHi, acc, cnt);
    else castOptimalWith<false, false>(F, shading, o, tLo, tHi, acc, cnt);
  }
}

// One pixel: its ray, clipped to the box and to [Zn, Zf]. A pixel is viable when its
// [Zn, Zf] is not empty (every pixel, for brute force).
void castPixel(const Frame& F, const TraversalParams& p, const DepthBuffers* depth, int x, int y, float* out,
               Counts& cnt) {
  Accum acc;
  double tIn, tOut, tLo = -1e300, tHi = 1e300;
  bool go = true;
  if (depth) {
    const std::size_t i = static_cast<std::size_t>(y) * depth->width + x;
    go = depth->zn[i] <= depth->zf[i];
    tLo = depth->zn[i];
    tHi = depth->zf[i];
  }
  cnt.viable += go;
  const glm::dvec3 o = p.camera.rayOrigin(x + 0.5, y + 0.5);
  go = go && F.n[0] > 1 && F.n[1] > 1 && F.n[2] > 1 && intersectBox(o, F.w, F.halfExtent, tIn, tOut);
  if (go) {
    tLo = std::max(tLo, tIn);
    tHi = std::min(tHi, tOut);
    ++cnt.cast;
    if (F.lat.optimal) {
      castOptimalFor(F, p.shading, o, tLo, tHi, acc, cnt);
    } else {
      if (!p.shading) castPlain<false, false>(F, o, tLo, tHi, tIn, acc, cnt);
      else if (F.simd) castPlain<true, true>(F, o, tLo, tHi, tIn, acc, cnt);
      else castPlain<true, false>(F, o, tLo, tHi, tIn, acc, cnt);
    }
  }
  for (int c = 0; c < 3; ++c) out[c] = acc.C[c] + (1.f - acc.A) * p.background[c];
  out[3] = acc.A;
}

bool viableAt(const DepthBuffers* depth, int x, int y) {
  if (!depth) return true;
  const std::size_t i = static_cast<std::size_t>(y) * depth->width + x;
  return depth->zn[i] <= depth->zf[i];
}

// Row blocks for the balanced schedule: contiguous ranges of `rows` with equal predicted work
// (the sum of Zf - Zn over viable pixels, plus one per row so empty rows are cheap, not free).
std::vector<int> balancedBlocks(const std::vector<int>& rows, const DepthBuffers* depth, int W, int blocks) {
  std::vector<double> work(rows.size());
  double total = 0;
  for (std::size_t r = 0; r < rows.size(); ++r) {
    double w = 1;
    if (depth)
      for (int x = 0; x < W; ++x) {
        const std::size_t i = static_cast<std::size_t>(rows[r]) * W + x;
        if (depth->zn[i] <= depth->zf[i]) w += 1 + (depth->zf[i] - depth->zn[i]);
      }
    else w += W;
    work[r] = w;
    total += w;
  }
  std::vector<int> bounds(blocks + 1, static_cast<int>(rows.size()));
  bounds[0] = 0;
  double acc = 0;
  int b = 1;
  for (std::size_t r = 0; r < rows.size() && b < blocks; ++r) {
    acc += work[r];
    while (b < blocks && acc >= total * b / blocks) bounds[b++] = static_cast<int>(r + 1);
  }
  return bounds;
}

// Runs body(row) for every row in `rows` on `threads` threads with the chosen schedule.
template <class Body>
Counts forRows(const std::vector<int>& rows, const DepthBuffers* depth, int W, int threads, Schedule sched, Body body) {
  std::uint64_t samples = 0, needed = 0, cast = 0, viable = 0;
  const int nRows = static_cast<int>(rows.size());
  if (sched == Schedule::Balanced && threads > 1) {
    std::vector<int> bounds = balancedBlocks(rows, depth, W, threads);
#pragma omp parallel for num_threads(threads) schedule(static, 1) reduction(+ : samples, needed, cast, viable)
    for (int b = 0; b < threads; ++b) {
      Counts c;
      for (int r = bounds[b]; r < bounds[b + 1]; ++r) body(rows[r], c);
      samples += c.samples;
      needed += c.needed;
      cast += c.cast;
      viable += c.viable;
    }
  } else {
#pragma omp parallel for num_threads(threads) schedule(dynamic, 1) reduction(+ : samples, needed, cast, viable)
    for (int r = 0; r < nRows; ++r) {
      Counts c;
      body(rows[r], c);
      samples += c.samples;
      needed += c.needed;
      cast += c.cast;
      viable += c.viable;
    }
  }
  Counts out;
  out.samples = samples;
  out.needed = needed;
  out.cast = cast;
  out.viable = viable;
  return out;
}

bool similar(const float* const* corners, int count, float threshold) {
  for (int c = 0; c < 4; ++c) {
    float lo = corners[0][c], hi = lo;
    for (int k = 1; k < count; ++k) {
      lo = std::min(lo, corners[k][c]);
      hi = std::max(hi, corners[k][c]);
    }
    if (hi - lo > threshold) return false;
  }
  return true;
}

}  // namespace

TraversalCounts traverseImage(const TraversalParams& p, const DepthBuffers* depth, Image& out, int threads) {
  const Grid& g = *p.grid;
  const int W = p.camera.width, H = p.camera.height;
  if (out.width != W || out.height != H) out = Image(W, H);
  threads = std::max(1, threads);
  Frame F;
  F.v = g.v.data();
  F.vg = p.valueGradient;
  F.simd = p.simd;
  F.dist = p.emptyDistance;
  F.tf = p.table->rgba.data();
  F.n[0] = g.nx;
  F.n[1] = g.ny;
  F.n[2] = g.nz;
  F.vs[0] = 1;
  F.vs[1] = static_cast<std::size_t>(g.nx);
  F.vs[2] = static_cast<std::size_t>(g.nx) * g.ny;
  F.origin = g.origin();
  F.invSpacing = 1.0 / g.spacing;
  F.halfExtent = g.halfExtent();
  F.w = p.camera.w;
  F.dw = p.camera.w * F.invSpacing;
  F.lat = p.lattice;
  F.ert = p.ert;
  F.light = glm::vec3(-p.camera.w);
  F.adaptive = p.adaptiveDepth && p.lattice.optimal;
  F.dens = p.densityThreshold;

  const int step = p.imageRegion > 1 ? p.imageRegion - 1 : 1;
  // Full regions cover x, y in [0, lastX], [0, lastY]; pixels beyond are cast directly.
  const int lastX = ((W - 1) / step) * step, lastY = ((H - 1) / step) * step;
  auto isCorner = [&](int x, int y) {
    return step == 1 || x > lastX || y > lastY || (x % step == 0 && y % step == 0);
  };

  // Pass 1: region corners (every pixel without adaptive image sampling).
  std::vector<int> rows1, rows2;
  for (int y = 0; y < H; ++y) {
    if (step == 1 || y % step == 0 || y > lastY) rows1.push_back(y);
    if (step > 1) rows2.push_back(y);
  }
  Counts c1 = forRows(rows1, depth, W, threads, p.schedule, [&](int y, Counts& c) {
    const bool fullRow = step == 1 || y > lastY;
    for (int x = 0; x < W; ++x)
      if (fullRow || isCorner(x, y)) castPixel(F, p, depth, x, y, out.pixel(x, y), c);
  });
  Counts c2;
  if (step > 1) {
    // Pass 2: every other pixel of a full region, decided by its region's corners only.
    c2 = forRows(rows2, depth, W, threads, p.schedule, [&](int y, Counts& c) {
      if (y > lastY) return;
      const int ry = (y / step) * step, ly = y - ry;
      for (int x = 0; x < W; ++x) {
        if (isCorner(x, y)) {
          // Corners were cast in pass 1, and so was the strip right of the last full region on
          // corner rows; on the other rows that strip is cast here.
          if (x > lastX && ly != 0) castPixel(F, p, depth, x, y, out.pixel(x, y), c);
          continue;
        }
        float* q = out.pixel(x, y);
        if (!viableAt(depth, x, y)) {  // nothing along this ray: background, exactly
          for (int k = 0; k < 3; ++k) q[k] = p.background[k];
          q[3] = 0;
          continue;
        }
        const int rx = (x / step) * step, lx = x - rx;
        const int x1 = std::min(rx + step, lastX), y1 = std::min(ry + step, lastY);
        const float* cs[4];
        int count = 0;
        bool cornersViable = true;
        auto add = [&](int cx, int cy) {
          cs[count++] = out.pixel(cx, cy);
          cornersViable = cornersViable && viableAt(depth, cx, cy);
        };
        if (ly == 0) add(rx, ry), add(x1, ry);
        else if (lx == 0) add(rx, ry), add(rx, y1);
        else add(rx, ry), add(x1, ry), add(rx, y1), add(x1, y1);
        if (cornersViable && similar(cs, count, p.colorThreshold)) {
          const float fx = static_cast<float>(lx) / step, fy = static_cast<float>(ly) / step;
          for (int k = 0; k < 4; ++k) {
            if (count == 2) q[k] = cs[0][k] + (ly == 0 ? fx : fy) * (cs[1][k] - cs[0][k]);
            else {
              const float top = cs[0][k] + fx * (cs[1][k] - cs[0][k]);
              const float bot = cs[2][k] + fx * (cs[3][k] - cs[2][k]);
              q[k] = top + fy * (bot - top);
            }
          }
          ++c.viable;
        } else {
          castPixel(F, p, depth, x, y, q, c);
        }
      }
    });
  }
  TraversalCounts total;
  total.samples = c1.samples + c2.samples;
  total.samplesNeeded = c1.needed + c2.needed;
  total.castPixels = c1.cast + c2.cast;
  total.viablePixels = c1.viable + c2.viable;
  return total;
}

}  // namespace tcvol
