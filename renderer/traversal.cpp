#include "renderer/traversal.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

#include <omp.h>

#include "renderer/clock.h"
#include "renderer/parallel_guard.h"
#include "renderer/ray_packet.h"
#include "renderer/work_stealing.h"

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

using namespace traversal_detail;

// The plain lattice of one ray, t = tIn + (n + 1/2) delta: the samples in [tLo, tHi] that the
// clip region keeps, sample n at grid position b + n s (floats).
struct PlainRay {
  SampleSpan span;
  long first = 0;  // the first sample before clipping
  float b[3], s[3];
};
inline PlainRay plainRay(const Frame& F, const glm::dvec3& o, double tLo, double tHi, double tIn) {
  PlainRay r;
  const double d = F.lat.delta;
  const double anchor = tIn + 0.5 * d;
  const double nLo = std::ceil((tLo - anchor) / d), nHi = std::floor((tHi - anchor) / d);
  if (nHi < nLo) return r;
  r.span = {static_cast<long>(nLo), static_cast<long>(nHi)};
  r.first = r.span.first;
  if (F.clip) r.span = keptSamples(*F.clip, F.halfExtent, o, F.w, anchor, d, r.span);
  const glm::dvec3 b = (o + anchor * F.w - F.origin) * F.invSpacing;
  const glm::dvec3 s = d * F.dw;
  for (int a = 0; a < 3; ++a) {
    r.b[a] = static_cast<float>(b[a]);
    r.s[a] = static_cast<float>(s[a]);
  }
  return r;
}

// Plain lattice: t = tIn + (n + 1/2) delta, trilinear everywhere.
//
// Pre: sample n classifies the segment from sample n - 1's value (docs/renderer.md,
// "Pre-integrated classification"): the value this ray computed for n - 1, or, where it did
// not (the first sample cast, or n - 1 skipped), the value interpolated there now; the ray's
// first sample (from [tLo, tHi], which pixelRay widened by one step) is a segment of its own
// value alone. A sample in an empty block is skipped unless the sample before it was computed
// in a non-empty block: the segment between two samples in empty cells is zero exactly.
template <class T, bool Shade, bool Simd, bool Pre>
void castPlain(const Frame& F, const glm::dvec3& o, double tLo, double tHi, double tIn, Accum& acc, Counts& cnt) {
  const T* v = static_cast<const T*>(F.codes);
  const PlainRay ray = plainRay(F, o, tLo, tHi, tIn);
  if (ray.span.empty()) return;
  const float bx = ray.b[0], by = ray.b[1], bz = ray.b[2], sx = ray.s[0], sy = ray.s[1], sz = ray.s[2];
  std::uint64_t taken = 0, needed = 0;
  struct At {  // sample n's cell, fractions and first voxel
    int i, j, k;
    float fx, fy, fz;
    std::size_t base;
  };
  auto locate = [&](long n) {
    const float fn = static_cast<float>(n);
    At a;
    cellOf(bx + fn * sx, F.n[0], a.i, a.fx);
    cellOf(by + fn * sy, F.n[1], a.j, a.fy);
    cellOf(bz + fn * sz, F.n[2], a.k, a.fz);
    a.base = a.i + F.vs[1] * a.j + F.vs[2] * a.k;
    return a;
  };
  auto valueOf = [&](const At& a) {
    const float s0 = bilinear(v, a.base, 1, F.vs[1], a.fx, a.fy);
    const float s1 = bilinear(v, a.base + F.vs[2], 1, F.vs[1], a.fx, a.fy);
    return s0 + a.fz * (s1 - s0);
  };
  long prevN = ray.first - 2;  // the last sample computed, its value, whether in an empty block
  float prevVal = 0;
  bool prevEmpty = false;
  for (long n = ray.span.first; n <= ray.span.last; ++n) {
    const At at = locate(n);
    const int i = at.i, j = at.j, k = at.k;
    const float fx = at.fx, fy = at.fy, fz = at.fz;
    // A sample in an empty block has zero opacity exactly: skip it.
    const bool empty = F.dist && F.dist[blockOf(F, i, j, k)];
    if (empty && !(Pre && prevN == n - 1 && !prevEmpty)) continue;
    const std::size_t base = at.base;
    ++needed;
    ++taken;
    const float val = valueOf(at);
    float sf = val;
    if constexpr (Pre) {
      if (prevN == n - 1) sf = prevVal;
      else if (n - 1 >= ray.first) {
        sf = valueOf(locate(n - 1));
        ++taken;
      }
      prevN = n;
      prevVal = val;
      prevEmpty = empty;
    }
    auto grad = [&](float* g) {
      alignas(16) float g0[4], g1[4];
      const int c0[3] = {i, j, k}, c1[3] = {i, j, k + 1};
      gradBilinear<T, Simd>(F, v, base, c0, 0, 1, fx, fy, g0);
      gradBilinear<T, Simd>(F, v, base + F.vs[2], c1, 0, 1, fx, fy, g1);
      lerp4<Simd>(g0, g1, fz, g);
    };
    if (compositeSample<Pre, Shade>(F, sf, val, grad, acc)) break;
  }
  cnt.samples += taken;
  cnt.needed += needed;
}

// A sample on a voxel layer: where it is (for its gradient, computed when first needed) and
// its value.
struct LayerSample {
  std::size_t base = 0;
  int c[3] = {0, 0, 0};
  float fu = 0, fv = 0;
  float val = 0;
  bool hasGrad = false;
  alignas(16) float g[4] = {0, 0, 0, 0};
};

// Optimal interpolation: samples n sit at layer coordinate c0 + sigma n / m along the
// reference axis; every m-th is on a layer (bilinear), the others trilinear between the two
// layers, or (adaptive depth) the lerp of the neighbouring layer samples when those differ by
// less than the density threshold (docs/renderer.md, "Optimal interpolation").
//
// Empty space: a sample in a block at empty distance D >= 2 skips the next m ((D - 1) b - 1)
// samples, b = kBlockCells: every cell within (D - 1) b cells of the sample's cell is empty.
// Each step moves 1/m of a cell along the reference axis and at most 1/m in the plane (the
// reference axis is the fastest), so those samples stay within ceil(j / m) <= (D - 1) b - 1
// cells, plus one for float rounding of the in-plane position: inside the empty cube.
//
// Pre: as castPlain's (the segment from sample n - 1's value; a lazily computed n - 1 is
// bilinear or trilinear, never the adaptive lerp).
template <class T, bool Shade, bool Simd, bool Adaptive, bool Skip, bool Pre>
void castOptimal(const Frame& F, const glm::dvec3& o, double tLo, double tHi, Accum& accOut, Counts& cnt) {
  const T* v = static_cast<const T*>(F.codes);
  const int A = F.lat.axis, U = (A + 1) % 3, V = (A + 2) % 3;
  const long m = F.lat.perLayer;
  const long N = F.n[A];
  const double d = F.lat.delta;
  const glm::dvec3 p0 = (o - F.origin) * F.invSpacing;
  const bool up = F.dw[A] > 0;
  const double c0 = up ? 0.0 : N - 1.0;
  const double tA = (c0 - p0[A]) / F.dw[A];
  const long nMax = m * (N - 1);
  const long nFirst = std::max(0L, static_cast<long>(std::ceil((tLo - tA) / d)));
  const long nLast = std::min(nMax, static_cast<long>(std::floor((tHi - tA) / d)));
  if (nLast < nFirst) return;
  // The clip region narrows the samples cast to [n0, n1]; adaptive depth still decides as on
  // the whole ray [nFirst, nLast], so the kept samples are bitwise those of the unclipped ray
  // (without early termination).
  long n0 = nFirst, n1 = nLast;
  if (F.clip) {
    const SampleSpan kept = keptSamples(*F.clip, F.halfExtent, o, F.w, tA, d, {nFirst, nLast});
    if (kept.empty()) return;
    n0 = kept.first;
    n1 = kept.last;
  }
  const float bu = static_cast<float>(p0[U] + tA * F.dw[U]), bv = static_cast<float>(p0[V] + tA * F.dw[V]);
  const float su = static_cast<float>(d * F.dw[U]), sv = static_cast<float>(d * F.dw[V]);
  const std::size_t vA = F.vs[A], vU = F.vs[U], vV = F.vs[V];
  const std::size_t dA = F.ds[A], dU = F.ds[U], dV = F.ds[V];
  const int nU = F.n[U], nV = F.n[V];
  const float invM = 1.f / static_cast<float>(m);
  const std::uint8_t* dist = F.dist;
  const float dens = F.dens;
  constexpr long kB = BoundaryCells::kBlockCells;

  // The layer samples around the current interval: at layer sample leftN (valid only when it
  // was non-empty) and rightN (the next layer), for adaptive depth and for gradients.
  LayerSample left, right;
  long leftN = -1, rightN = -1;

  Accum acc = accOut;
  std::uint64_t taken = 0, needed = 0;
  // Layer interval k, sample r within it (n = k m + r).
  long k = 0, r = 0;
  long layer = 0, lower = 0;  // voxel layer of interval k, its lower layer
  std::size_t layerBlock = 0, lowerBlock = 0;  // empty-distance offsets of the cell layers at r == 0 and r > 0
  auto offsets = [&] {  // of interval k
    layer = up ? k : N - 1 - k;
    lower = up ? k : N - 2 - k;  // unused on the last layer
    if constexpr (Skip) {
      layerBlock = static_cast<std::size_t>(std::min(layer, N - 2) >> kBlockShift) * dA;
      lowerBlock = static_cast<std::size_t>(lower >> kBlockShift) * dA;
    }
  };
  auto enter = [&](long n) {  // at sample n: a division, only at the start and after a jump
    k = n / m;
    r = n - k * m;
    offsets();
  };
  auto layerSample = [&](LayerSample& ls, long L, int iu, int iv, float fu, float fv) {
    ls.base = static_cast<std::size_t>(L) * vA + iu * vU + iv * vV;
    ls.c[A] = static_cast<int>(L);
    ls.c[U] = iu;
    ls.c[V] = iv;
    ls.fu = fu;
    ls.fv = fv;
    ls.val = bilinear(v, ls.base, vU, vV, fu, fv);
    ls.hasGrad = false;
  };
  FaceTable* faces = nullptr;
  if constexpr (Shade) {
    if (!cnt.faces) cnt.faces.reset(new FaceTable);  // default-initialised: only the keys are written
    faces = cnt.faces.get();
  }
  auto gradAt = [&](std::size_t base, const int c[3], float gu, float gv, float* out) {
    interpCorners<Simd>(F, faces->get(F, v, base, c, U, V), gu, gv, out);
  };
  // Pre: the last sample computed (its index, value, whether in an empty block).
  long prevN = nFirst - 2;
  float prevVal = 0;
  bool prevEmpty = false, curEmpty = false;
  auto valueAt = [&](long nn) {  // sample nn as the loop values it without adaptive depth
    const long kk = nn / m, rr = nn - kk * m;
    const float fq = static_cast<float>(nn);
    int ju, jv;
    float gu, gv;
    cellOf(bu + fq * su, nU, ju, gu);
    cellOf(bv + fq * sv, nV, jv, gv);
    const std::size_t inPl = ju * vU + jv * vV;
    if (rr == 0) return bilinear(v, static_cast<std::size_t>(up ? kk : N - 1 - kk) * vA + inPl, vU, vV, gu, gv);
    const std::size_t b0 = static_cast<std::size_t>(up ? kk : N - 2 - kk) * vA + inPl;
    const float s0 = bilinear(v, b0, vU, vV, gu, gv);
    const float s1 = bilinear(v, b0 + vA, vU, vV, gu, gv);
    const float fr = static_cast<float>(rr) * invM;
    const float f = up ? fr : 1.f - fr;
    return s0 + f * (s1 - s0);
  };
  auto front = [&](long nn, float val) {  // the value at the front of sample nn's segment
    float sf = val;
    if constexpr (Pre) {
      if (prevN == nn - 1) {
        sf = prevVal;
      } else if (nn - 1 >= nFirst) {
        sf = valueAt(nn - 1);
        ++taken;
      }
      prevN = nn;
      prevVal = val;
      prevEmpty = curEmpty;
    }
    return sf;
  };
  auto layerGrad = [&](LayerSample& ls) {
    if (!ls.hasGrad) gradAt(ls.base, ls.c, ls.fu, ls.fv, ls.g);
    ls.hasGrad = true;
  };
  enter(n0);
  if constexpr (Adaptive) {
    // A ray cut inside a layer interval: the unclipped ray took that interval's layer sample
    // when it was on the ray and in a non-empty block (skipping steps over empty blocks only),
    // and decides the samples after it from it: so does this one.
    const long L = n0 - r;
    if (r != 0 && L >= nFirst) {
      const float fl = static_cast<float>(L);
      int iu, iv;
      float fu, fv;
      cellOf(bu + fl * su, nU, iu, fu);
      cellOf(bv + fl * sv, nV, iv, fv);
      bool empty = false;
      if constexpr (Skip)
        empty = dist[layerBlock + static_cast<std::size_t>(iu >> kBlockShift) * dU +
                     static_cast<std::size_t>(iv >> kBlockShift) * dV] != 0;
      if (!empty) {
        ++taken;
        layerSample(left, layer, iu, iv, fu, fv);
        leftN = L;
      }
    }
  }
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
    if constexpr (Skip) {
      const int D = dist[(r == 0 ? layerBlock : lowerBlock) + static_cast<std::size_t>(iu >> kBlockShift) * dU +
                         static_cast<std::size_t>(iv >> kBlockShift) * dV];
      curEmpty = D != 0;
      if (D && !(Pre && prevN == n - 1 && !prevEmpty)) {
        if (D >= 2) {
          n += m * ((D - 1) * kB - 1);  // the loop's ++n lands on the first sample not known to be empty
          enter(n + 1);
          --r;
        }
        continue;
      }
    }
    ++needed;
    if (r == 0) {
      if (rightN == n) {
        left = right;  // computed ahead for the samples before it
      } else {
        ++taken;
        layerSample(left, layer, iu, iv, fu, fv);
      }
      leftN = n;
      if (compositeSample<Pre, Shade>(F, front(n, left.val), left.val,
                                      [&](float* g) { layerGrad(left); std::copy(left.g, left.g + 4, g); }, acc))
        break;
      continue;
    }
    const float fr = static_cast<float>(r) * invM;
    const long nextLayer = n - r + m;
    auto ensureRight = [&] {
      if (rightN == nextLayer) return;
      // The next layer sample, at its own in-plane position.
      const float fnl = static_cast<float>(nextLayer);
      int ju, jv;
      float gu, gv;
      cellOf(bu + fnl * su, nU, ju, gu);
      cellOf(bv + fnl * sv, nV, jv, gv);
      layerSample(right, up ? k + 1 : N - 2 - k, ju, jv, gu, gv);
      rightN = nextLayer;
      ++taken;
    };
    if (Adaptive && leftN == n - r && nextLayer <= nLast) {
      ensureRight();
      if (std::abs(right.val - left.val) < dens) {
        // Adaptive depth: value and gradient are the lerp of the two layer samples.
        const float val = left.val + fr * (right.val - left.val);
        auto grad = [&](float* g) {
          layerGrad(left);
          layerGrad(right);
          lerp4<Simd>(left.g, right.g, fr, g);
        };
        if (compositeSample<Pre, Shade>(F, front(n, val), val, grad, acc)) break;
        continue;
      }
    }
    ++taken;
    const std::size_t inPlane = iu * vU + iv * vV;
    const std::size_t b0 = static_cast<std::size_t>(lower) * vA + inPlane;
    const float s0 = bilinear(v, b0, vU, vV, fu, fv);
    const float s1 = bilinear(v, b0 + vA, vU, vV, fu, fv);
    const float f = up ? fr : 1.f - fr;
    const float val = s0 + f * (s1 - s0);
    auto grad = [&](float* g) {  // trilinear: the two layers' bilinear gradients, lerped
      alignas(16) float g0[4], g1[4];
      int c[3];
      c[A] = static_cast<int>(lower);
      c[U] = iu;
      c[V] = iv;
      gradAt(b0, c, fu, fv, g0);
      c[A] += 1;
      gradAt(b0 + vA, c, fu, fv, g1);
      lerp4<Simd>(g0, g1, f, g);
    };
    if (compositeSample<Pre, Shade>(F, front(n, val), val, grad, acc)) break;
  }
  accOut = acc;
  cnt.samples += taken;
  cnt.needed += needed;
}

// The castOptimal instance for this frame's switches.
template <class T, bool Adaptive, bool Skip, bool Pre>
void castOptimalWith(const Frame& F, bool shading, const glm::dvec3& o, double tLo, double tHi, Accum& acc, Counts& cnt) {
  if (!shading) castOptimal<T, false, false, Adaptive, Skip, Pre>(F, o, tLo, tHi, acc, cnt);
  else if (F.simd) castOptimal<T, true, true, Adaptive, Skip, Pre>(F, o, tLo, tHi, acc, cnt);
  else castOptimal<T, true, false, Adaptive, Skip, Pre>(F, o, tLo, tHi, acc, cnt);
}

template <class T, bool Adaptive, bool Skip>
void castOptimalPre(const Frame& F, bool shading, const glm::dvec3& o, double tLo, double tHi, Accum& acc, Counts& cnt) {
  if (F.pre) castOptimalWith<T, Adaptive, Skip, true>(F, shading, o, tLo, tHi, acc, cnt);
  else castOptimalWith<T, Adaptive, Skip, false>(F, shading, o, tLo, tHi, acc, cnt);
}

template <class T>
void castOptimalFor(const Frame& F, bool shading, const glm::dvec3& o, double tLo, double tHi, Accum& acc, Counts& cnt) {
  const bool skip = F.dist != nullptr;
  if (F.adaptive) {
    if (skip) castOptimalPre<T, true, true>(F, shading, o, tLo, tHi, acc, cnt);
    else castOptimalPre<T, true, false>(F, shading, o, tLo, tHi, acc, cnt);
  } else {
    if (skip) castOptimalPre<T, false, true>(F, shading, o, tLo, tHi, acc, cnt);
    else castOptimalPre<T, false, false>(F, shading, o, tLo, tHi, acc, cnt);
  }
}

// The extreme value of one ray (docs/rendering-model.md section 5, "MIP and MinIP"): over
// the kept samples whose opacity is > 0, the largest (Max) or smallest value, in code units;
// `found` whether any counted. The samples are those of the frame's lattice, valued as the
// compositing path values them without adaptive depth (trilinear; bilinear on the layers of
// the optimal lattice). A sample in an empty block has opacity zero: skipped. So is a sample
// in cell c whose brick's codes all lie below the extreme found so far (MinIP: above), which
// cannot change it (extremeCannotChange: an interpolated value lies between its corners'
// codes up to float rounding, a dozen roundings of magnitudes at most the brick's bound, so
// relative error under 2^-19 of it, and the bound is widened by more): skipping changes no
// bit of the pixel (docs/renderer.md, "MIP / MinIP").
template <class T, bool Max>
void castExtreme(const Frame& F, const glm::dvec3& o, double tLo, double tHi, double tIn, float& best, bool& found,
                 Counts& cnt) {
  const T* v = static_cast<const T*>(F.codes);
  std::uint64_t taken = 0;
  auto cannotChange = [&](int i, int j, int k) {
    const int c[3] = {i, j, k};
    return found && extremeCannotChange<Max>(F, c, best);
  };
  auto consider = [&](float val) {
    ++taken;
    const float* e;
    float bf;
    if (classify(F, val, e, bf) <= 0.f) return;
    if (!found || (Max ? val > best : val < best)) best = val;
    found = true;
  };
  if (!F.lat.optimal) {
    const PlainRay ray = plainRay(F, o, tLo, tHi, tIn);
    for (long n = ray.span.first; n <= ray.span.last; ++n) {
      const float fn = static_cast<float>(n);
      int i, j, k;
      float fx, fy, fz;
      cellOf(ray.b[0] + fn * ray.s[0], F.n[0], i, fx);
      cellOf(ray.b[1] + fn * ray.s[1], F.n[1], j, fy);
      cellOf(ray.b[2] + fn * ray.s[2], F.n[2], k, fz);
      if (F.dist && F.dist[blockOf(F, i, j, k)]) continue;
      if (cannotChange(i, j, k)) continue;
      const std::size_t base = i + F.vs[1] * j + F.vs[2] * k;
      const float s0 = bilinear(v, base, 1, F.vs[1], fx, fy);
      const float s1 = bilinear(v, base + F.vs[2], 1, F.vs[1], fx, fy);
      consider(s0 + fz * (s1 - s0));
    }
  } else {
    const double d = F.lat.delta;
    const int A = F.lat.axis, U = (A + 1) % 3, V = (A + 2) % 3;
    const long m = F.lat.perLayer, N = F.n[A];
    const glm::dvec3 p0 = (o - F.origin) * F.invSpacing;
    const bool up = F.dw[A] > 0;
    const double tA = ((up ? 0.0 : N - 1.0) - p0[A]) / F.dw[A];
    SampleSpan span{std::max(0L, static_cast<long>(std::ceil((tLo - tA) / d))),
                    std::min(m * (N - 1), static_cast<long>(std::floor((tHi - tA) / d)))};
    if (span.empty()) return;
    if (F.clip) span = keptSamples(*F.clip, F.halfExtent, o, F.w, tA, d, span);
    const float bu = static_cast<float>(p0[U] + tA * F.dw[U]), bv = static_cast<float>(p0[V] + tA * F.dw[V]);
    const float su = static_cast<float>(d * F.dw[U]), sv = static_cast<float>(d * F.dw[V]);
    const std::size_t vA = F.vs[A], vU = F.vs[U], vV = F.vs[V];
    const float invM = 1.f / static_cast<float>(m);
    long k = span.first / m, r = span.first - k * m;
    // Continue at sample e (the loop's ++n, ++r land on it).
    auto jumpTo = [&](long& n, long e) {
      n = e - 1;
      k = n / m;
      r = n - k * m;
    };
    for (long n = span.first; n <= span.last; ++n, ++r) {
      if (r == m) {
        ++k;
        r = 0;
      }
      const float fn = static_cast<float>(n);
      int iu, iv;
      float fu, fv;
      const float pu = bu + fn * su, pv = bv + fn * sv;
      cellOf(pu, F.n[U], iu, fu);
      cellOf(pv, F.n[V], iv, fv);
      // The sample's layer (r == 0), else the lower layer of its cell.
      const long L = r == 0 ? (up ? k : N - 1 - k) : (up ? k : N - 2 - k);
      if (F.dist) {
        int c[3];
        c[A] = static_cast<int>(std::min(L, N - 2));
        c[U] = iu;
        c[V] = iv;
        if (const int D = F.dist[blockOf(F, c[0], c[1], c[2])]) {
          // As castOptimal: at empty distance D >= 2 the next m ((D - 1) b - 1) samples are
          // in empty cells too.
          if (D >= 2) jumpTo(n, n + 1 + m * ((D - 1) * BoundaryCells::kBlockCells - 1));
          continue;
        }
        if (cannotChange(c[0], c[1], c[2])) {
          const long e = extremeBrickExit(F, A, up, m, N, n, c, pu, pv, su, sv);
          if (e > n + 1) jumpTo(n, e);
          continue;
        }
      }
      const std::size_t base = static_cast<std::size_t>(L) * vA + iu * vU + iv * vV;
      const float s0 = bilinear(v, base, vU, vV, fu, fv);
      if (r == 0) {
        consider(s0);
        continue;
      }
      const float s1 = bilinear(v, base + vA, vU, vV, fu, fv);
      const float fr = static_cast<float>(r) * invM;
      const float f = up ? fr : 1.f - fr;
      consider(s0 + f * (s1 - s0));
    }
  }
  cnt.samples += taken;
  cnt.needed += taken;
}

template <class T, bool Pre>
void castPlainFor(const Frame& F, bool shading, const glm::dvec3& o, double tLo, double tHi, double tIn, Accum& acc, Counts& cnt) {
  if (!shading) castPlain<T, false, false, Pre>(F, o, tLo, tHi, tIn, acc, cnt);
  else if (F.simd) castPlain<T, true, true, Pre>(F, o, tLo, tHi, tIn, acc, cnt);
  else castPlain<T, true, false, Pre>(F, o, tLo, tHi, tIn, acc, cnt);
}

template <class T>
void castRay(const Frame& F, bool shading, const glm::dvec3& o, double tLo, double tHi, double tIn, Accum& acc, Counts& cnt) {
  if (F.lat.optimal) castOptimalFor<T>(F, shading, o, tLo, tHi, acc, cnt);
  else if (F.pre) castPlainFor<T, true>(F, shading, o, tLo, tHi, tIn, acc, cnt);
  else castPlainFor<T, false>(F, shading, o, tLo, tHi, tIn, acc, cnt);
}

// The ray of pixel (x, y), clipped to the box and to [Zn, Zf]; counts the pixel as viable when
// its [Zn, Zf] is not empty (every pixel, for brute force) and as cast when `go`.
struct PixelRay {
  bool go = false;
  glm::dvec3 o;
  double tLo = -1e300, tHi = 1e300, tIn = 0;
};
PixelRay pixelRay(const Frame& F, const TraversalParams& p, const DepthBuffers* depth, int x, int y, Counts& cnt) {
  PixelRay r;
  double tOut;
  bool go = true;
  if (depth) {
    const std::size_t i = static_cast<std::size_t>(y) * depth->width + x;
    go = depth->zn[i] <= depth->zf[i];
    r.tLo = depth->zn[i];
    r.tHi = depth->zf[i];
  }
  cnt.viable += go;
  r.o = p.camera.rayOrigin(x + 0.5, y + 0.5);
  r.go = go && F.n[0] > 1 && F.n[1] > 1 && F.n[2] > 1 && intersectBox(r.o, F.w, F.halfExtent, r.tIn, tOut);
  if (r.go) {
    if (F.pre && F.composite == Composite::Over) {
      // Pre-integration: one step more at each end of [Zn, Zf] (still inside the box), so
      // that the segments from the last empty sample before Zn and to the first after Zf
      // are composited as the brute-force ray composites them.
      r.tLo -= F.lat.delta;
      r.tHi += F.lat.delta;
    }
    r.tLo = std::max(r.tLo, r.tIn);
    r.tHi = std::min(r.tHi, tOut);
    ++cnt.cast;
  }
  return r;
}

// A ray's colour over the background.
void writePixel(const Accum& acc, const float* background, float* out) {
  for (int c = 0; c < 3; ++c) out[c] = acc.C[c] + (1.f - acc.A) * background[c];
  out[3] = acc.A;
}

// One pixel: its ray cast one ray at a time.
void castPixel(const Frame& F, const TraversalParams& p, const DepthBuffers* depth, int x, int y, float* out,
               Counts& cnt) {
  Accum acc;
  const PixelRay ray = pixelRay(F, p, depth, x, y, cnt);
  if (ray.go) {
    const glm::dvec3& o = ray.o;
    const double tLo = ray.tLo, tHi = ray.tHi, tIn = ray.tIn;
    const bool u8 = p.grid->code == VoxelCode::U8;
    if (F.composite == Composite::Over) {
      if (u8) castRay<std::uint8_t>(F, p.shading, o, tLo, tHi, tIn, acc, cnt);
      else castRay<std::uint16_t>(F, p.shading, o, tLo, tHi, tIn, acc, cnt);
    } else {
      // The pixel is the TF's colour at the extreme value, opaque; background where no
      // sample counted.
      float best = 0;
      bool found = false;
      const bool max = F.composite == Composite::Mip;
      if (u8) (max ? castExtreme<std::uint8_t, true> : castExtreme<std::uint8_t, false>)(F, o, tLo, tHi, tIn, best, found, cnt);
      else (max ? castExtreme<std::uint16_t, true> : castExtreme<std::uint16_t, false>)(F, o, tLo, tHi, tIn, best, found, cnt);
      if (found) {
        const float* e;
        float bf;
        classify(F, best, e, bf);
        const v4 c = colourAt(e, bf);
        __builtin_memcpy(acc.C, &c, 16);
        acc.A = 1;
      }
    }
  }
  writePixel(acc, p.background, out);
}

// The pixels of one row cast one ray at a time (castPixel) or, where the frame takes them, in
// ray packets: the rays of the pixels added, in the order added, kPacketLanes at a time (the
// lanes need not be adjacent pixels: every ray of the frame shares the lattice, and a ray's
// result does not depend on its lane or its packet's other rays); a pixel without a sample
// gets the background as castPixel gives it, at once. Packing only the live rays keeps the
// lanes of a packet full at the silhouette, across holes and between the corners adaptive
// image sampling casts, where 8 adjacent pixels would leave lanes idle. A packet pixel's
// colour is written when its packet is cast: at the latest by flush(), which the caller runs
// before anything reads the pixels it added.
class PixelCaster {
 public:
  PixelCaster(const Frame& F, const TraversalParams& p, const DepthBuffers* depth, bool packets, bool avx2, Counts& cnt)
      : F_(F), p_(p), depth_(depth), packets_(packets), avx2_(avx2), cnt_(cnt), u16_(p.grid->code == VoxelCode::U16) {}
  PixelCaster(const PixelCaster&) = delete;
  PixelCaster& operator=(const PixelCaster&) = delete;

  void add(int x, int y, float* out) {
    if (!packets_) {
      castPixel(F_, p_, depth_, x, y, out, cnt_);
      return;
    }
    const PixelRay ray = pixelRay(F_, p_, depth_, x, y, cnt_);
    if (!ray.go) {
      writePixel(Accum{}, p_.background, out);
      return;
    }
    rays_.live[count_] = true;
    rays_.o[count_] = ray.o;
    rays_.tLo[count_] = ray.tLo;
    rays_.tHi[count_] = ray.tHi;
    out_[count_++] = out;
    ++cnt_.packed;
    if (count_ == kPacketLanes) flush();
  }

  void flush() {
    if (!count_) return;
    castOptimalPacket(F_, p_.shading, u16_, avx2_, rays_, cnt_);
    for (int l = 0; l < count_; ++l) writePixel(rays_.acc[l], p_.background, out_[l]);
    rays_ = PacketRays{};
    count_ = 0;
  }

 private:
  const Frame& F_;
  const TraversalParams& p_;
  const DepthBuffers* depth_;
  bool packets_, avx2_;
  Counts& cnt_;
  bool u16_;
  PacketRays rays_;
  float* out_[kPacketLanes] = {};
  int count_ = 0;
};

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

// Runs body(row) for every row in `rows` on `threads` threads with the chosen schedule (one
// thread: in order). busyMs: the time spent inside body, summed over the threads.
template <class Body>
Counts forRows(const std::vector<int>& rows, const DepthBuffers* depth, int W, int threads, Schedule sched, double& busyMs, Body body) {
  std::uint64_t samples = 0, needed = 0, cast = 0, viable = 0, packed = 0;
  double busy = 0;
  const int nRows = static_cast<int>(rows.size());
  if (threads <= 1) sched = Schedule::Dynamic;
  std::vector<int> bounds;
  if (sched == Schedule::Balanced) bounds = balancedBlocks(rows, depth, W, threads);
  std::unique_ptr<StealingRanges> ranges;
  if (sched == Schedule::Stealing) ranges = std::make_unique<StealingRanges>(equalRanges(nRows, threads));
  ParallelGuard guard(sched == Schedule::Balanced   ? "traversal.balanced"
                      : sched == Schedule::Stealing ? "traversal.stealing"
                                                    : "traversal.rows");  // renderer/parallel_guard.h
#pragma omp parallel num_threads(threads) reduction(+ : samples, needed, cast, viable, packed, busy)
  {
    Counts c;
    auto row = [&](int r) {
      guard.run([&] {
        const auto t0 = Clock::now();
        body(rows[r], c);
        busy += msSince(t0);
      });
    };
    // Every thread of the team takes the same branch, so each worksharing loop is met by all.
    if (sched == Schedule::Balanced) {
#pragma omp for schedule(static, 1)
      for (int b = 0; b < threads; ++b)
        for (int r = bounds[b]; r < bounds[b + 1]; ++r) row(r);
    } else if (sched == Schedule::Stealing) {
      const int t = omp_get_thread_num();
      for (int r; ranges->next(t, r);) row(r);
    } else {
#pragma omp for schedule(dynamic, 1)
      for (int r = 0; r < nRows; ++r) row(r);
    }
    samples += c.samples;
    needed += c.needed;
    cast += c.cast;
    viable += c.viable;
    packed += c.packed;
  }
  guard.rethrow();
  Counts out;
  out.samples = samples;
  out.needed = needed;
  out.cast = cast;
  out.viable = viable;
  out.packed = packed;
  busyMs = busy;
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
  out.reshape(W, H);
  threads = std::max(1, threads);
  Frame F;
  F.codes = g.code == VoxelCode::U8 ? static_cast<const void*>(g.u8()) : static_cast<const void*>(g.u16());
  F.scale = g.scale;
  F.simd = p.simd;
  F.dist = p.emptyDistance ? p.emptyDistance->d.data() : nullptr;
  if (p.emptyDistance) {
    F.ds[0] = 1;
    F.ds[1] = static_cast<std::size_t>(p.emptyDistance->bx);
    F.ds[2] = static_cast<std::size_t>(p.emptyDistance->bx) * p.emptyDistance->by;
  } else {
    F.ds[0] = F.ds[1] = F.ds[2] = 0;
  }
  for (int a = 0; a < 3; ++a) {
    F.gc[a] = static_cast<float>(g.scale / (2 * g.spacing[a]));
    F.g1[a] = static_cast<float>(g.scale / g.spacing[a]);
  }
  F.gcv = v4{F.gc[0], F.gc[1], F.gc[2], 0.f};
  F.tf = p.table->rgba.data();
  const std::array<int, 3> whole = g.wholeDims();
  F.n[0] = whole[0];
  F.n[1] = whole[1];
  F.n[2] = whole[2];
  F.vs[0] = 1;
  F.vs[1] = static_cast<std::size_t>(g.nx);
  F.vs[2] = static_cast<std::size_t>(g.nx) * g.ny;
  F.origin = g.wholeOrigin();
  // This grid's voxel (0,0,0) in the whole grid's indices (a part's offset; 0 for a whole).
  const std::array<int, 3> own{g.nx, g.ny, g.nz}, off = g.isPart() ? g.offset : std::array<int, 3>{0, 0, 0};
  for (int a = 0; a < 3; ++a) {
    F.cellLo[a] = static_cast<float>(off[a]);
    F.cellHi[a] = static_cast<float>(off[a] + own[a] - 2);
  }
  if (g.isPart()) {
    // A part of a larger grid (renderer/grid.h): the frame indexes the whole grid's voxels
    // and blocks, its codes and empty distances seen through the part's offset (even, so that
    // blocks align), so that the part casts the whole grid's lattice with the whole grid's
    // border rules. The part holds every voxel its samples read (docs/parallel-ranks.md).
    const auto& o = g.offset;
    if ((o[0] | o[1] | o[2]) & 1) throw Error("internal: a grid part's offset must be even");
    auto shifted = [](const void* ptr, std::size_t bytes) {
      return reinterpret_cast<const void*>(reinterpret_cast<std::uintptr_t>(ptr) - bytes);
    };
    F.codes = shifted(F.codes, (o[0] + F.vs[1] * o[1] + F.vs[2] * o[2]) * g.codeBytes());
    if (F.dist)
      F.dist = static_cast<const std::uint8_t*>(
          shifted(F.dist, (o[0] >> kBlockShift) * F.ds[0] + (o[1] >> kBlockShift) * F.ds[1] + (o[2] >> kBlockShift) * F.ds[2]));
  }
  F.invSpacing = 1.0 / g.spacing;
  F.halfExtent = g.halfExtent();
  F.w = p.camera.w;
  F.dw = p.camera.w * F.invSpacing;
  F.lat = p.lattice;
  F.ert = p.ert;
  F.light = glm::vec3(-p.camera.w);
  F.adaptive = p.adaptiveDepth && p.lattice.optimal;
  F.dens = p.densityThreshold / g.scale;  // in code units, like the interpolated values
  F.clip = p.clip.clipsNothing() ? nullptr : &p.clip;
  F.composite = p.composite;
  if (p.composite != Composite::Over && F.dist && g.summarised() && !g.bricks.hi.empty()) {
    F.brickLo = g.bricks.lo.data();
    F.brickHi = g.bricks.hi.data();
    F.bs[0] = 1;
    F.bs[1] = static_cast<std::size_t>(g.bricks.bx);
    F.bs[2] = static_cast<std::size_t>(g.bricks.bx) * g.bricks.by;
    for (int a = 0; a < 3; ++a) F.brickOff[a] = off[a];
  }
  if (p.preintegration && p.composite == Composite::Over) {
    if (!p.opaqueBins || p.preintegration->size < 1) throw Error("internal: pre-integration without its table or bins");
    F.pre = p.preintegration->rgba.data();
    F.preN = p.preintegration->size;
    F.opaque = p.opaqueBins->prefix.data();
  }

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
  // Ray packets where they apply (renderer/ray_packet.h): on the optimal lattice.
  // Auto takes them only with AVX2: the portable build is slower than one ray at a time
  // (docs/renderer.md, "Ray packets").
  const bool avx2 = p.packets == Packets::Auto && packetAvx2Available();
  // Lane indices are 32-bit: grids of fewer than 2^31 voxels.
  const bool packets = (avx2 || p.packets == Packets::Portable) && F.lat.optimal && g.voxelCount() < (std::size_t(1) << 31);
  double busy1 = 0, busy2 = 0;
  Counts c1 = forRows(rows1, depth, W, threads, p.schedule, busy1, [&](int y, Counts& c) {
    const bool fullRow = step == 1 || y > lastY;
    PixelCaster cast(F, p, depth, packets, avx2, c);
    for (int x = 0; x < W; ++x)
      if (fullRow || isCorner(x, y)) cast.add(x, y, out.pixel(x, y));
    cast.flush();
  });
  Counts c2;
  if (step > 1) {
    // Pass 2: every other pixel of a full region, decided by its region's corners only.
    c2 = forRows(rows2, depth, W, threads, p.schedule, busy2, [&](int y, Counts& c) {
      if (y > lastY) return;
      // Pass 2 reads only pass 1's corners, so a pixel's colour may wait for its packet.
      PixelCaster cast(F, p, depth, packets, avx2, c);
      const int ry = (y / step) * step, ly = y - ry;
      for (int x = 0; x < W; ++x) {
        if (isCorner(x, y)) {
          // Corners were cast in pass 1, and so was the strip right of the last full region on
          // corner rows; on the other rows that strip is cast here.
          if (x > lastX && ly != 0) cast.add(x, y, out.pixel(x, y));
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
          cast.add(x, y, q);
        }
      }
      cast.flush();
    });
  }
  TraversalCounts total;
  total.samples = c1.samples + c2.samples;
  total.samplesNeeded = c1.needed + c2.needed;
  total.castPixels = c1.cast + c2.cast;
  total.viablePixels = c1.viable + c2.viable;
  total.packetRays = c1.packed + c2.packed;
  total.busyMs = busy1 + busy2;
  return total;
}

}  // namespace tcvol
