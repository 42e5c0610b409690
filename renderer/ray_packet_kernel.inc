// The packet kernel (renderer/ray_packet.h), included twice by renderer/ray_packet.cpp: once
// for baseline x86-64 and once under `#pragma GCC target("avx2")`, each in its own namespace
// (TCVOL_PACKET_NS). TCVOL_PACKET_AVX2 picks the 256-bit builtins for the mask and the square
// root. Every lane does the operations of castOptimal (renderer/traversal.cpp) on its ray, in
// the same order, with -ffp-contract=off (no fused multiply-add): the same floats.
namespace TCVOL_PACKET_NS {

typedef float v8f __attribute__((vector_size(32)));
typedef int v8i __attribute__((vector_size(32)));
typedef float v4f __attribute__((vector_size(16)));
constexpr int L = kPacketLanes;

[[gnu::always_inline]] inline v8f splat(float x) { return v8f{} + x; }
[[gnu::always_inline]] inline v8i splati(int x) { return v8i{} + x; }

// Lane l's bit is set where m's lane is true (all ones).
[[gnu::always_inline]] inline unsigned bitsOf(v8i m) {
#if TCVOL_PACKET_AVX2
  return static_cast<unsigned>(__builtin_ia32_movmskps256(reinterpret_cast<v8f>(m)));
#elif defined(__x86_64__) || defined(__i386__)
  v4f lo, hi;
  __builtin_memcpy(&lo, &m, 16);
  __builtin_memcpy(&hi, reinterpret_cast<const char*>(&m) + 16, 16);
  return static_cast<unsigned>(__builtin_ia32_movmskps(lo)) | static_cast<unsigned>(__builtin_ia32_movmskps(hi)) << 4;
#else
  unsigned b = 0;
  for (int l = 0; l < L; ++l) b |= static_cast<unsigned>(m[l] != 0) << l;
  return b;
#endif
}
// The lane mask of bits b.
[[gnu::always_inline]] inline v8i maskOf(unsigned b) {
  const v8i lane = {1, 2, 4, 8, 16, 32, 64, 128};
  return (splati(static_cast<int>(b)) & lane) != 0;
}
[[gnu::always_inline]] inline v8f sqrt8(v8f x) {
#if TCVOL_PACKET_AVX2
  return __builtin_ia32_sqrtps256(x);
#elif defined(__x86_64__) || defined(__i386__)
  v4f lo, hi;
  __builtin_memcpy(&lo, &x, 16);
  __builtin_memcpy(&hi, reinterpret_cast<const char*>(&x) + 16, 16);
  lo = __builtin_ia32_sqrtps(lo);
  hi = __builtin_ia32_sqrtps(hi);
  v8f r;
  __builtin_memcpy(&r, &lo, 16);
  __builtin_memcpy(reinterpret_cast<char*>(&r) + 16, &hi, 16);
  return r;
#else
  for (int l = 0; l < L; ++l) x[l] = std::sqrt(x[l]);
  return x;
#endif
}

// cellOf() lane by lane: std::min(p, hi) is (hi < p ? hi : p), std::max(c, 0) is (c < 0 ? 0 : c).
// The cells are clamped to the grid's own, [lo, hi] (Frame::cellLo / cellHi): the whole grid's
// [0, n - 2], or a part's, so that a lane that takes no sample at this step (finished, not yet
// started, or idle) still reads only codes the grid holds; a lane taking a sample lies in the
// grid's cells, where the clamp is castOptimal's.
[[gnu::always_inline]] inline void cellOf8(v8f p, float lo, float hi, v8i& i, v8f& f) {
  const v8f h = splat(hi), l = splat(lo);
  v8f c = h < p ? h : p;
  c = c < l ? l : c;
  i = __builtin_convertvector(c, v8i);
  f = p - __builtin_convertvector(i, v8f);
}

// bilinear() lane by lane on one layer: lane l's cell at voxel index idx[l] (32 bits: the
// packet path takes grids of fewer than 2^31 voxels).
template <class T>
[[gnu::always_inline]] inline v8f bilinear8(const T* v, v8i idx, std::size_t vU, std::size_t vV, v8f fu, v8f fv) {
  alignas(32) int at[L];
  __builtin_memcpy(at, &idx, 32);
  const std::size_t vUV = vU + vV;
  const v8i c00 = {v[at[0]], v[at[1]], v[at[2]], v[at[3]], v[at[4]], v[at[5]], v[at[6]], v[at[7]]};
  const v8i c10 = {v[at[0] + vU], v[at[1] + vU], v[at[2] + vU], v[at[3] + vU],
                   v[at[4] + vU], v[at[5] + vU], v[at[6] + vU], v[at[7] + vU]};
  const v8i c01 = {v[at[0] + vV], v[at[1] + vV], v[at[2] + vV], v[at[3] + vV],
                   v[at[4] + vV], v[at[5] + vV], v[at[6] + vV], v[at[7] + vV]};
  const v8i c11 = {v[at[0] + vUV], v[at[1] + vUV], v[at[2] + vUV], v[at[3] + vUV],
                   v[at[4] + vUV], v[at[5] + vUV], v[at[6] + vUV], v[at[7] + vUV]};
  const v8f f00 = __builtin_convertvector(c00, v8f), f10 = __builtin_convertvector(c10, v8f);
  const v8f f01 = __builtin_convertvector(c01, v8f), f11 = __builtin_convertvector(c11, v8f);
  const v8f a = f00 + fu * (f10 - f00);
  const v8f b = f01 + fu * (f11 - f01);
  return a + fv * (b - a);
}

// Where a lane's layer sample is, for its gradient (LayerSample of castOptimal).
struct LaneLayer {
  std::size_t base = 0;
  int c[3] = {0, 0, 0};
  float fu = 0, fv = 0;
  bool hasGrad = false;
  alignas(16) float g[4] = {0, 0, 0, 0};
};

struct Lanes {
  v8f R = {}, G = {}, B = {}, A = {};
  unsigned done = 0;
};

// composite() for the lanes in `act`: classify, shade (grad(l, g) fills lane l's gradient),
// composite; lanes reaching the ERT are added to done.
// classify() lane by lane: the opacity at `val`; bin[l] the table offset of lane l's entry
// (entry 0 for the lanes not in act), bf the fraction toward the next.
[[gnu::always_inline]] inline v8f classify8(const Frame& F, unsigned act, v8f val, v8f& bf, int* bin) {
  const v8f zero = splat(0.f), one = splat(1.f);
  v8f tv = val * F.scale;
  tv = tv < zero ? zero : tv;
  tv = one < tv ? one : tv;
  tv = tv * static_cast<float>(TfTable::kBins);
  v8i bi = __builtin_convertvector(tv, v8i);
  const v8i lastBin = splati(TfTable::kBins - 1);
  bi = bi > lastBin ? lastBin : bi;
  bf = tv - __builtin_convertvector(bi, v8f);
  const v8i at = maskOf(act) ? bi * 4 : splati(0);  // lanes not taking the sample read entry 0
  __builtin_memcpy(bin, &at, 32);
  const float* t = F.tf;
  const v8f lo3 = {t[bin[0] + 3], t[bin[1] + 3], t[bin[2] + 3], t[bin[3] + 3], t[bin[4] + 3], t[bin[5] + 3], t[bin[6] + 3], t[bin[7] + 3]};
  const v8f hi3 = {t[bin[0] + 7], t[bin[1] + 7], t[bin[2] + 7], t[bin[3] + 7], t[bin[4] + 7], t[bin[5] + 7], t[bin[6] + 7], t[bin[7] + 7]};
  return lo3 + bf * (hi3 - lo3);
}

template <bool Shade, class Grad>
[[gnu::always_inline]] inline void compositeLanes(const Frame& F, unsigned act, v8f val, Grad&& grad, Lanes& acc) {
  const v8f zero = splat(0.f), one = splat(1.f);
  v8f bf;
  alignas(32) int bin[L];
  const v8f alpha = classify8(F, act, val, bf, bin);
  const float* t = F.tf;
  const unsigned vis = act & bitsOf(alpha > zero);
  if (!vis) return;
  v8f gx = {}, gy = {}, gz = {};
  if constexpr (Shade) {
    alignas(16) float gl[3][L] = {};
    for (unsigned b = vis; b; b &= b - 1) {
      const int l = __builtin_ctz(b);
      alignas(16) float g[4];
      grad(l, g);
      gl[0][l] = g[0];
      gl[1][l] = g[1];
      gl[2][l] = g[2];
    }
    __builtin_memcpy(&gx, gl[0], 32);
    __builtin_memcpy(&gy, gl[1], 32);
    __builtin_memcpy(&gz, gl[2], 32);
  }
  // The colour, lerped between the entries (every lane reads its own entry; only the lanes in
  // vis count).
  v8f c[3];
  for (int k = 0; k < 3; ++k) {
    const v8f lo = {t[bin[0] + k], t[bin[1] + k], t[bin[2] + k], t[bin[3] + k], t[bin[4] + k], t[bin[5] + k], t[bin[6] + k], t[bin[7] + k]};
    const v8f hi = {t[bin[0] + k + 4], t[bin[1] + k + 4], t[bin[2] + k + 4], t[bin[3] + k + 4],
                    t[bin[4] + k + 4], t[bin[5] + k + 4], t[bin[6] + k + 4], t[bin[7] + k + 4]};
    c[k] = lo + bf * (hi - lo);
  }
  if constexpr (Shade) {
    const v8f len = sqrt8(gx * gx + gy * gy + gz * gz);
    const v8i lit = len >= 1e-6f;
    v8f dot = gx * F.light.x + gy * F.light.y + gz * F.light.z;
    dot = dot < zero ? -dot : dot;
    const v8f ndl = dot / len;
    const v8f n2 = ndl * ndl, n4 = n2 * n2, n8 = n4 * n4, n16 = n8 * n8;
    const v8f spec = 0.2f * (n16 * n4);
    const v8f diff = 0.3f + 0.7f * ndl;
    for (int k = 0; k < 3; ++k) c[k] = lit ? c[k] * diff + spec : c[k];
  }
  const v8i vm = maskOf(vis);
  const v8f wgt = (one - acc.A) * alpha;
  acc.R = vm ? acc.R + wgt * c[0] : acc.R;
  acc.G = vm ? acc.G + wgt * c[1] : acc.G;
  acc.B = vm ? acc.B + wgt * c[2] : acc.B;
  acc.A = vm ? acc.A + wgt : acc.A;
  acc.done |= vis & bitsOf(acc.A >= F.ert);
}

// compositeSegment() for the lanes in `act`: each lane's segment from sf to val classified as
// classifySegment() does it (lane by lane), then shaded and composited 8-wide.
template <bool Shade, class Grad>
[[gnu::always_inline]] inline void compositeLanesPre(const Frame& F, unsigned act, v8f sf, v8f val, Grad&& grad, Lanes& acc) {
  const v8f zero = splat(0.f), one = splat(1.f);
  alignas(32) float seg[4][L] = {};
  for (unsigned b = act; b; b &= b - 1) {
    const int l = __builtin_ctz(b);
    const v4 e = classifySegment(F, sf[l], val[l]);
    for (int k = 0; k < 4; ++k) seg[k][l] = e[k];
  }
  v8f c[3], alpha;
  for (int k = 0; k < 3; ++k) __builtin_memcpy(&c[k], seg[k], 32);
  __builtin_memcpy(&alpha, seg[3], 32);
  const unsigned vis = act & bitsOf(alpha > zero);
  if (!vis) return;
  if constexpr (Shade) {
    alignas(16) float gl[3][L] = {};
    for (unsigned b = vis; b; b &= b - 1) {
      const int l = __builtin_ctz(b);
      alignas(16) float g[4];
      grad(l, g);
      gl[0][l] = g[0];
      gl[1][l] = g[1];
      gl[2][l] = g[2];
    }
    v8f gx, gy, gz;
    __builtin_memcpy(&gx, gl[0], 32);
    __builtin_memcpy(&gy, gl[1], 32);
    __builtin_memcpy(&gz, gl[2], 32);
    const v8f len = sqrt8(gx * gx + gy * gy + gz * gz);
    const v8i lit = len >= 1e-6f;
    v8f dot = gx * F.light.x + gy * F.light.y + gz * F.light.z;
    dot = dot < zero ? -dot : dot;
    const v8f ndl = dot / len;
    const v8f n2 = ndl * ndl, n4 = n2 * n2, n8 = n4 * n4, n16 = n8 * n8;
    const v8f spec = alpha * (0.2f * (n16 * n4));
    const v8f diff = 0.3f + 0.7f * ndl;
    for (int k = 0; k < 3; ++k) c[k] = lit ? c[k] * diff + spec : c[k];
  }
  const v8i vm = maskOf(vis);
  const v8f wgt = one - acc.A;
  acc.R = vm ? acc.R + wgt * c[0] : acc.R;
  acc.G = vm ? acc.G + wgt * c[1] : acc.G;
  acc.B = vm ? acc.B + wgt * c[2] : acc.B;
  acc.A = vm ? acc.A + wgt * alpha : acc.A;
  acc.done |= vis & bitsOf(acc.A >= F.ert);
}

// Each live lane's sample range [first, last] and in-plane start, as castOptimal computes
// them, and the samples it casts, [n0, n1]: the range narrowed by the clip region (the whole
// range without one; adaptive depth and pre-integration decide on [first, last], as on the
// unclipped ray). Returns the lanes with a sample to cast; nStart: the first n0 among them.
inline unsigned laneSpans(const Frame& F, const PacketRays& R, int A, bool up, long N, long m, int* first, int* last,
                          int* n0, int* n1, float* bu0, float* bv0, long& nStart) {
  const int U = (A + 1) % 3, V = (A + 2) % 3;
  const double d = F.lat.delta;
  const double c0 = up ? 0.0 : N - 1.0;
  const long nMax = m * (N - 1);
  unsigned live = 0;
  nStart = nMax + 1;
  for (int l = 0; l < L; ++l) {
    first[l] = n0[l] = 1;
    last[l] = n1[l] = 0;
    bu0[l] = bv0[l] = 0;
    if (!R.live[l]) continue;
    const glm::dvec3 p0 = (R.o[l] - F.origin) * F.invSpacing;
    const double tA = (c0 - p0[A]) / F.dw[A];
    const long nFirst = std::max(0L, static_cast<long>(std::ceil((R.tLo[l] - tA) / d)));
    const long nLast = std::min(nMax, static_cast<long>(std::floor((R.tHi[l] - tA) / d)));
    if (nLast < nFirst) continue;
    SampleSpan kept{nFirst, nLast};
    if (F.clip) {
      kept = keptSamples(*F.clip, F.halfExtent, R.o[l], F.w, tA, d, kept);
      if (kept.empty()) continue;
    }
    first[l] = static_cast<int>(nFirst);
    last[l] = static_cast<int>(nLast);
    n0[l] = static_cast<int>(kept.first);
    n1[l] = static_cast<int>(kept.last);
    bu0[l] = static_cast<float>(p0[U] + tA * F.dw[U]);
    bv0[l] = static_cast<float>(p0[V] + tA * F.dw[V]);
    live |= 1u << l;
    nStart = std::min(nStart, kept.first);
  }
  return live;
}

// No lane of `alive` takes sample n: the first sample one of them takes (its start n0, or the
// end of its jump, skipUntil + 1).
inline long nextTaken(unsigned alive, const int* n0, v8i skipUntil, long nMax) {
  alignas(32) int su0[L];
  __builtin_memcpy(su0, &skipUntil, 32);
  long next = nMax + 1;
  for (unsigned b = alive; b; b &= b - 1) {
    const int l = __builtin_ctz(b);
    next = std::min(next, static_cast<long>(std::max(n0[l], su0[l] + 1)));
  }
  return next;
}

// Pre: each lane as castOptimal's pre-integrated ray (renderer/traversal.cpp): the segment from
// the lane's previous sample, or from the value interpolated at n - 1 where the lane did not
// compute it; a lane's sample in an empty block is skipped unless its previous sample was
// computed in a non-empty block.
template <class T, bool Shade, bool Adaptive, bool Skip, bool Pre>
void castPacket(const Frame& F, PacketRays& R, Counts& cnt) {
  const T* v = static_cast<const T*>(F.codes);
  const int A = F.lat.axis, U = (A + 1) % 3, V = (A + 2) % 3;
  const long m = F.lat.perLayer;
  const long N = F.n[A];
  const double d = F.lat.delta;
  const bool up = F.dw[A] > 0;
  const long nMax = m * (N - 1);
  alignas(32) int first[L], last[L], n0[L], n1[L];
  alignas(32) float bu0[L], bv0[L];
  long nStart;
  const unsigned live = laneSpans(F, R, A, up, N, m, first, last, n0, n1, bu0, bv0, nStart);
  if (!live) return;
  v8i vFirst, vLast, vN0, vN1;
  v8f bu, bv;
  __builtin_memcpy(&vFirst, first, 32);
  __builtin_memcpy(&vLast, last, 32);
  __builtin_memcpy(&vN0, n0, 32);
  __builtin_memcpy(&vN1, n1, 32);
  __builtin_memcpy(&bu, bu0, 32);
  __builtin_memcpy(&bv, bv0, 32);
  const float su = static_cast<float>(d * F.dw[U]), sv = static_cast<float>(d * F.dw[V]);
  const std::size_t vA = F.vs[A], vU = F.vs[U], vV = F.vs[V];
  const int viU = static_cast<int>(vU), viV = static_cast<int>(vV);
  const std::size_t dA = F.ds[A], dU = F.ds[U], dV = F.ds[V];
  const int diU = static_cast<int>(dU), diV = static_cast<int>(dV);
  const int nU = F.n[U], nV = F.n[V];
  const float invM = 1.f / static_cast<float>(m);
  const std::uint8_t* dist = F.dist;
  const float dens = F.dens;
  constexpr int kB = BoundaryCells::kBlockCells;

  Lanes acc;
  v8i skipUntil = splati(-1);  // a lane skips the samples up to here (empty space)
  v8i leftN = splati(-1), rightN = splati(-1);
  v8f leftVal = {}, rightVal = {};
  LaneLayer left[Shade ? L : 1], right[Shade ? L : 1];
  std::uint64_t taken = 0, needed = 0;
  // Pre: each lane's last computed sample, its value, whether it was in an empty block.
  v8i prevN = vFirst - 2;
  v8f prevVal = {};
  unsigned prevEmpty = 0;
  // Sample nn of every lane as castOptimal's valueAt (no adaptive depth).
  auto valueAt8 = [&](long nn) {
    const long kk = nn / m, rr = nn - kk * m;
    const float fq = static_cast<float>(nn);
    v8i ju, jv;
    v8f gu, gv;
    cellOf8(bu + fq * su, F.cellLo[U], F.cellHi[U], ju, gu);
    cellOf8(bv + fq * sv, F.cellLo[V], F.cellHi[V], jv, gv);
    const v8i inPl = ju * viU + jv * viV;
    if (rr == 0) return bilinear8(v, inPl + static_cast<int>((up ? kk : N - 1 - kk) * vA), vU, vV, gu, gv);
    const v8i b0 = inPl + static_cast<int>((up ? kk : N - 2 - kk) * vA);
    const v8f s0 = bilinear8(v, b0, vU, vV, gu, gv);
    const v8f s1 = bilinear8(v, b0 + static_cast<int>(vA), vU, vV, gu, gv);
    const float fr = static_cast<float>(rr) * invM;
    const float f = up ? fr : 1.f - fr;
    return s0 + f * (s1 - s0);
  };
  // The fronts of the segments of the lanes in `act` at sample n, whose values are `val`.
  auto fronts = [&](long nn, unsigned act, v8f val, unsigned curEmpty) {
    v8f sf = val;
    if constexpr (Pre) {
      const v8i nm1 = splati(static_cast<int>(nn - 1));
      const unsigned have = act & bitsOf(prevN == nm1);
      const unsigned lazy = act & ~have & bitsOf(nm1 >= vFirst);
      if (lazy) {
        const v8f pv = valueAt8(nn - 1);
        sf = maskOf(lazy) ? pv : sf;
        taken += static_cast<unsigned>(__builtin_popcount(lazy));
      }
      sf = maskOf(have) ? prevVal : sf;
      const v8i am = maskOf(act);
      prevN = am ? splati(static_cast<int>(nn)) : prevN;
      prevVal = am ? val : prevVal;
      prevEmpty = (prevEmpty & ~act) | (curEmpty & act);
    }
    return sf;
  };

  FaceTable* faces = nullptr;
  if constexpr (Shade) {
    if (!cnt.faces) cnt.faces.reset(new FaceTable);
    faces = cnt.faces.get();
  }
  auto gradAt = [&](std::size_t base, const int c[3], float gu, float gv, float* out) {
    interpCorners<true>(F, faces->get(F, v, base, c, U, V), gu, gv, out);
  };
  auto layerGrad = [&](LaneLayer& ls) {
    if (!ls.hasGrad) gradAt(ls.base, ls.c, ls.fu, ls.fv, ls.g);
    ls.hasGrad = true;
  };
  // Lane l's layer sample on voxel layer Lr at its cell (iu, iv), fractions (fu, fv).
  auto keepLayer = [&](LaneLayer& ls, long Lr, int iu, int iv, float fu, float fv) {
    ls.base = static_cast<std::size_t>(Lr) * vA + static_cast<std::size_t>(iu) * vU + static_cast<std::size_t>(iv) * vV;
    ls.c[A] = static_cast<int>(Lr);
    ls.c[U] = iu;
    ls.c[V] = iv;
    ls.fu = fu;
    ls.fv = fv;
    ls.hasGrad = false;
  };

  long n = nStart, k = 0, r = 0, layer = 0, lower = 0;
  std::size_t layerBlock = 0, lowerBlock = 0;
  auto offsets = [&] {
    layer = up ? k : N - 1 - k;
    lower = up ? k : N - 2 - k;
    if constexpr (Skip) {
      layerBlock = static_cast<std::size_t>(std::min(layer, N - 2) >> kBlockShift) * dA;
      lowerBlock = static_cast<std::size_t>(lower >> kBlockShift) * dA;
    }
  };
  auto enter = [&](long at) {
    k = at / m;
    r = at - k * m;
    offsets();
  };
  enter(n);
  if constexpr (Adaptive) {
    // A lane cut by the clip region inside a layer interval: as castOptimal, the layer sample
    // of that interval, where it is on the ray and in a non-empty block, decides the lane's
    // samples after it.
    alignas(32) int lN[L];
    alignas(32) float lVal[L];
    __builtin_memcpy(lN, &leftN, 32);
    __builtin_memcpy(lVal, &leftVal, 32);
    for (unsigned b = F.clip ? live : 0u; b; b &= b - 1) {
      const int l = __builtin_ctz(b);
      const long Ln = n0[l] - n0[l] % m;
      if (Ln == n0[l] || Ln < first[l]) continue;
      const long kL = Ln / m;
      const long lay = up ? kL : N - 1 - kL;
      const float fl = static_cast<float>(Ln);
      int iu, iv;
      float fu, fv;
      cellOf(bu0[l] + fl * su, nU, iu, fu);
      cellOf(bv0[l] + fl * sv, nV, iv, fv);
      if constexpr (Skip) {
        const std::size_t blk = static_cast<std::size_t>(std::min(lay, N - 2) >> kBlockShift) * dA;
        if (dist[blk + static_cast<std::size_t>(iu >> kBlockShift) * dU + static_cast<std::size_t>(iv >> kBlockShift) * dV]) continue;
      }
      const std::size_t base = static_cast<std::size_t>(lay) * vA + static_cast<std::size_t>(iu) * vU + static_cast<std::size_t>(iv) * vV;
      lVal[l] = bilinear(v, base, vU, vV, fu, fv);
      lN[l] = static_cast<int>(Ln);
      ++taken;
      if constexpr (Shade) keepLayer(left[l], lay, iu, iv, fu, fv);
    }
    __builtin_memcpy(&leftN, lN, 32);
    __builtin_memcpy(&leftVal, lVal, 32);
  }
  for (;; ++n, ++r) {
    if (r == m) {
      ++k;
      r = 0;
      offsets();
    }
    const v8i vn = splati(static_cast<int>(n));
    const unsigned alive = live & ~acc.done & bitsOf(vn <= vN1);
    if (!alive) break;
    unsigned act = alive & bitsOf((vn >= vN0) & (vn > skipUntil));
    if (!act) {
      // No lane takes this sample: go to the first one a lane takes.
      n = nextTaken(alive, n0, skipUntil, nMax);
      enter(n);
      --n;  // the loop's ++n, ++r land on it
      --r;
      continue;
    }
    const float fn = static_cast<float>(n);
    v8i iu, iv;
    v8f fu, fv;
    cellOf8(bu + fn * su, F.cellLo[U], F.cellHi[U], iu, fu);
    cellOf8(bv + fn * sv, F.cellLo[V], F.cellHi[V], iv, fv);
    alignas(32) int iuA[L], ivA[L];
    __builtin_memcpy(iuA, &iu, 32);
    __builtin_memcpy(ivA, &iv, 32);
    const v8i inPlane = iu * viU + iv * viV;
    unsigned curEmpty = 0;
    if constexpr (Skip) {
      const int blk = static_cast<int>(r == 0 ? layerBlock : lowerBlock);
      const v8i bidx = (iu >> kBlockShift) * diU + (iv >> kBlockShift) * diV + blk;
      alignas(32) int bi[L];
      __builtin_memcpy(bi, &bidx, 32);
      const v8i d8 = {dist[bi[0]], dist[bi[1]], dist[bi[2]], dist[bi[3]], dist[bi[4]], dist[bi[5]], dist[bi[6]], dist[bi[7]]};
      const v8i vD = maskOf(act) ? d8 : splati(0);
      const unsigned empty = bitsOf(vD != 0);
      unsigned skipped = empty;
      if constexpr (Pre) {
        // Kept: the lanes whose previous sample was computed in a non-empty block.
        skipped &= ~(bitsOf(prevN == splati(static_cast<int>(n - 1))) & ~prevEmpty);
        curEmpty = empty & ~skipped;
      }
      if (skipped) {
        // castOptimal: a sample at empty distance D >= 2 skips the next m ((D - 1) b - 1).
        const v8i jump = splati(static_cast<int>(n)) + static_cast<int>(m) * ((vD - 1) * kB - 1);
        skipUntil = (vD >= 2) & maskOf(skipped) ? jump : skipUntil;
        act &= ~skipped;
        if (!act) continue;
      }
    }
    needed += static_cast<unsigned>(__builtin_popcount(act));
    const v8i actM = maskOf(act);
    if (r == 0) {
      const unsigned reuse = act & bitsOf(rightN == vn);
      const unsigned fresh = act & ~reuse;
      if (fresh) {
        const v8f val = bilinear8(v, inPlane + static_cast<int>(layer * vA), vU, vV, fu, fv);
        leftVal = maskOf(fresh) ? val : leftVal;
        taken += static_cast<unsigned>(__builtin_popcount(fresh));
        if constexpr (Shade)
          for (unsigned b = fresh; b; b &= b - 1) {
            const int l = __builtin_ctz(b);
            keepLayer(left[l], layer, iuA[l], ivA[l], fu[l], fv[l]);
          }
      }
      if (reuse) {
        leftVal = maskOf(reuse) ? rightVal : leftVal;
        if constexpr (Shade)
          for (unsigned b = reuse; b; b &= b - 1) {
            const int l = __builtin_ctz(b);
            left[l] = right[l];
          }
      }
      leftN = actM ? vn : leftN;
      auto grad = [&](int l, float* g) {
        layerGrad(left[l]);
        std::copy(left[l].g, left[l].g + 4, g);
      };
      if constexpr (Pre) compositeLanesPre<Shade>(F, act, fronts(n, act, leftVal, curEmpty), leftVal, grad, acc);
      else compositeLanes<Shade>(F, act, leftVal, grad, acc);
      continue;
    }
    const float fr = static_cast<float>(r) * invM;
    const long nextLayer = n - r + m;
    unsigned adapt = 0;
    if constexpr (Adaptive) {
      const unsigned cand = act & bitsOf((leftN == splati(static_cast<int>(n - r))) & (splati(static_cast<int>(nextLayer)) <= vLast));
      if (cand) {
        const v8i vNext = splati(static_cast<int>(nextLayer));
        const unsigned need = cand & bitsOf(rightN != vNext);
        if (need) {
          // The next layer sample, at its own in-plane position.
          const float fnl = static_cast<float>(nextLayer);
          v8i ju, jv;
          v8f gu, gv;
          cellOf8(bu + fnl * su, F.cellLo[U], F.cellHi[U], ju, gu);
          cellOf8(bv + fnl * sv, F.cellLo[V], F.cellHi[V], jv, gv);
          alignas(32) int juA[L], jvA[L];
          __builtin_memcpy(juA, &ju, 32);
          __builtin_memcpy(jvA, &jv, 32);
          const long nextL = up ? k + 1 : N - 2 - k;
          const v8f val = bilinear8(v, ju * viU + jv * viV + static_cast<int>(nextL * vA), vU, vV, gu, gv);
          const v8i needM = maskOf(need);
          rightVal = needM ? val : rightVal;
          rightN = needM ? vNext : rightN;
          taken += static_cast<unsigned>(__builtin_popcount(need));
          if constexpr (Shade)
            for (unsigned b = need; b; b &= b - 1) {
              const int l = __builtin_ctz(b);
              keepLayer(right[l], nextL, juA[l], jvA[l], gu[l], gv[l]);
            }
        }
        v8f diff = rightVal - leftVal;
        diff = diff < splat(0.f) ? -diff : diff;
        adapt = cand & bitsOf(diff < dens);
      }
    }
    const unsigned tri = act & ~adapt;
    taken += static_cast<unsigned>(__builtin_popcount(tri));
    const float f = up ? fr : 1.f - fr;
    v8f val = {};
    if (tri) {
      const v8i b0 = inPlane + static_cast<int>(lower * vA);
      const v8f s0 = bilinear8(v, b0, vU, vV, fu, fv);
      const v8f s1 = bilinear8(v, b0 + static_cast<int>(vA), vU, vV, fu, fv);
      val = s0 + f * (s1 - s0);
    }
    if (adapt) val = maskOf(adapt) ? leftVal + fr * (rightVal - leftVal) : val;
    auto grad = [&](int l, float* g) {
      if (adapt >> l & 1) {
        layerGrad(left[l]);
        layerGrad(right[l]);
        lerp4<true>(left[l].g, right[l].g, fr, g);
        return;
      }
      alignas(16) float g0[4], g1[4];
      int c[3];
      c[A] = static_cast<int>(lower);
      c[U] = iuA[l];
      c[V] = ivA[l];
      const std::size_t b0 = static_cast<std::size_t>(lower) * vA + static_cast<std::size_t>(iuA[l]) * vU +
                             static_cast<std::size_t>(ivA[l]) * vV;
      gradAt(b0, c, fu[l], fv[l], g0);
      c[A] += 1;
      gradAt(b0 + vA, c, fu[l], fv[l], g1);
      lerp4<true>(g0, g1, f, g);
    };
    if constexpr (Pre) compositeLanesPre<Shade>(F, act, fronts(n, act, val, curEmpty), val, grad, acc);
    else compositeLanes<Shade>(F, act, val, grad, acc);
  }
  for (int l = 0; l < L; ++l) {
    R.acc[l].C[0] = acc.R[l];
    R.acc[l].C[1] = acc.G[l];
    R.acc[l].C[2] = acc.B[l];
    R.acc[l].A = acc.A[l];
  }
  cnt.samples += taken;
  cnt.needed += needed;
}

// castExtreme (renderer/traversal.cpp) on the optimal lattice for the live lanes: each lane's
// extreme over its kept samples with opacity > 0, skipping empty blocks and (once the lane
// has an extreme) the bricks that cannot beat it, in castExtreme's order and with its bounds;
// acc[l] is lane l's pixel as castPixel colours it (the TF's colour at the extreme, opaque).
template <class T, bool Max>
void castExtremePacket(const Frame& F, PacketRays& R, Counts& cnt) {
  const T* v = static_cast<const T*>(F.codes);
  const int A = F.lat.axis, U = (A + 1) % 3, V = (A + 2) % 3;
  const long m = F.lat.perLayer;
  const long N = F.n[A];
  const double d = F.lat.delta;
  const bool up = F.dw[A] > 0;
  const long nMax = m * (N - 1);
  // Each lane's kept samples [n0, n1] (MIP has no adaptive depth: the unclipped range is unused).
  alignas(32) int first[L], last[L], n0[L], n1[L];
  alignas(32) float bu0[L], bv0[L];
  long nStart;
  const unsigned live = laneSpans(F, R, A, up, N, m, first, last, n0, n1, bu0, bv0, nStart);
  alignas(32) float best[L] = {};
  unsigned found = 0;
  std::uint64_t taken = 0;
  if (live) {
    v8i vN0, vN1;
    v8f bu, bv;
    __builtin_memcpy(&vN0, n0, 32);
    __builtin_memcpy(&vN1, n1, 32);
    __builtin_memcpy(&bu, bu0, 32);
    __builtin_memcpy(&bv, bv0, 32);
    const float su = static_cast<float>(d * F.dw[U]), sv = static_cast<float>(d * F.dw[V]);
    const std::size_t vA = F.vs[A], vU = F.vs[U], vV = F.vs[V];
    const int viU = static_cast<int>(vU), viV = static_cast<int>(vV);
    const float invM = 1.f / static_cast<float>(m);
    const std::size_t dA = F.ds[A];
    const int diU = static_cast<int>(F.ds[U]), diV = static_cast<int>(F.ds[V]);
    const int bsU = static_cast<int>(F.bs[U]), bsV = static_cast<int>(F.bs[V]);
    v8i skipUntil = splati(-1);
    long n = nStart, k = n / m, r = n - k * m;
    for (;; ++n, ++r) {
      if (r == m) {
        ++k;
        r = 0;
      }
      const v8i vn = splati(static_cast<int>(n));
      const unsigned alive = live & bitsOf(vn <= vN1);
      if (!alive) break;
      unsigned act = alive & bitsOf((vn >= vN0) & (vn > skipUntil));
      if (!act) {
        n = nextTaken(alive, n0, skipUntil, nMax) - 1;  // the loop's ++n, ++r land on it
        k = n / m;
        r = n - k * m;
        continue;
      }
      const float fn = static_cast<float>(n);
      const v8f pu = bu + fn * su, pv = bv + fn * sv;
      v8i iu, iv;
      v8f fu, fv;
      cellOf8(pu, F.cellLo[U], F.cellHi[U], iu, fu);
      cellOf8(pv, F.cellLo[V], F.cellHi[V], iv, fv);
      // The sample's layer (r == 0), else the lower layer of its cell.
      const long Lr = r == 0 ? (up ? k : N - 1 - k) : (up ? k : N - 2 - k);
      if (F.dist) {
        // Empty blocks: as the compositing kernel, the block's empty distance lane by lane.
        const int cA = static_cast<int>(std::min(Lr, N - 2));
        const v8i bidx = (iu >> kBlockShift) * diU + (iv >> kBlockShift) * diV + static_cast<int>((cA >> kBlockShift) * dA);
        alignas(32) int bi[L];
        __builtin_memcpy(bi, &bidx, 32);
        const v8i d8 = {F.dist[bi[0]], F.dist[bi[1]], F.dist[bi[2]], F.dist[bi[3]],
                        F.dist[bi[4]], F.dist[bi[5]], F.dist[bi[6]], F.dist[bi[7]]};
        const v8i vD = maskOf(act) ? d8 : splati(0);
        const unsigned empty = bitsOf(vD != 0);
        if (empty) {
          const v8i jump = splati(static_cast<int>(n)) + static_cast<int>(m) * ((vD - 1) * BoundaryCells::kBlockCells - 1);
          skipUntil = (vD >= 2) & maskOf(empty) ? jump : skipUntil;
          act &= ~empty;
        }
        // Bricks that cannot beat the lane's extreme (extremeCannotChange, lane by lane).
        const unsigned check = act & found;
        if (check && F.brickHi) {
          const v8i bu3 = (iu - splati(F.brickOff[U])) >> 3, bv3 = (iv - splati(F.brickOff[V])) >> 3;
          const v8i brk = bu3 * bsU + bv3 * bsV + static_cast<int>(((cA - F.brickOff[A]) >> 3) * F.bs[A]);
          alignas(32) int bk[L];
          __builtin_memcpy(bk, &brk, 32);
          const std::uint16_t* bound = Max ? F.brickHi : F.brickLo;
          const v8f bnd = {float(bound[bk[0]]), float(bound[bk[1]]), float(bound[bk[2]]), float(bound[bk[3]]),
                           float(bound[bk[4]]), float(bound[bk[5]]), float(bound[bk[6]]), float(bound[bk[7]])};
          const v8f kRel = splat(0x1p-18f);
          v8f bestV;
          __builtin_memcpy(&bestV, best, 32);
          const v8i no = Max ? bnd + (bnd * kRel + kRel) < bestV : bnd - (bnd * kRel + kRel) > bestV;
          const unsigned skip = check & bitsOf(no);
          if (skip) {
            alignas(32) int su0[L], iuA[L], ivA[L];
            __builtin_memcpy(su0, &skipUntil, 32);
            __builtin_memcpy(iuA, &iu, 32);
            __builtin_memcpy(ivA, &iv, 32);
            int c[3];
            c[A] = cA;
            for (unsigned b = skip; b; b &= b - 1) {
              const int l = __builtin_ctz(b);
              c[U] = iuA[l];
              c[V] = ivA[l];
              su0[l] = static_cast<int>(extremeBrickExit(F, A, up, m, N, n, c, pu[l], pv[l], su, sv) - 1);
            }
            __builtin_memcpy(&skipUntil, su0, 32);
            act &= ~skip;
          }
        }
        if (!act) continue;
      }
      const v8i inPlane = iu * viU + iv * viV;
      v8f val = bilinear8(v, inPlane + static_cast<int>(Lr * vA), vU, vV, fu, fv);
      if (r != 0) {
        const v8f s1 = bilinear8(v, inPlane + static_cast<int>((Lr + 1) * vA), vU, vV, fu, fv);
        const float fr = static_cast<float>(r) * invM;
        const float f = up ? fr : 1.f - fr;
        val = val + f * (s1 - val);
      }
      taken += static_cast<unsigned>(__builtin_popcount(act));
      v8f bf;
      alignas(32) int bin[L];
      const unsigned vis = act & bitsOf(classify8(F, act, val, bf, bin) > splat(0.f));
      for (unsigned b = vis; b; b &= b - 1) {
        const int l = __builtin_ctz(b);
        if (!(found >> l & 1) || (Max ? val[l] > best[l] : val[l] < best[l])) best[l] = val[l];
        found |= 1u << l;
      }
    }
  }
  for (int l = 0; l < L; ++l) {
    R.acc[l] = Accum{};
    if (!(found >> l & 1)) continue;
    const float* e;
    float bf;
    classify(F, best[l], e, bf);
    const v4 c = colourAt(e, bf);
    __builtin_memcpy(R.acc[l].C, &c, 16);
    R.acc[l].A = 1;
  }
  cnt.samples += taken;
  cnt.needed += taken;
}

template <class T, bool Adaptive, bool Skip>
void castWith(const Frame& F, bool shading, PacketRays& R, Counts& cnt) {
  if (F.pre) {
    if (shading) castPacket<T, true, Adaptive, Skip, true>(F, R, cnt);
    else castPacket<T, false, Adaptive, Skip, true>(F, R, cnt);
  } else {
    if (shading) castPacket<T, true, Adaptive, Skip, false>(F, R, cnt);
    else castPacket<T, false, Adaptive, Skip, false>(F, R, cnt);
  }
}

template <class T>
void castFor(const Frame& F, bool shading, PacketRays& R, Counts& cnt) {
  const bool skip = F.dist != nullptr;
  if (F.adaptive) {
    if (skip) castWith<T, true, true>(F, shading, R, cnt);
    else castWith<T, true, false>(F, shading, R, cnt);
  } else {
    if (skip) castWith<T, false, true>(F, shading, R, cnt);
    else castWith<T, false, false>(F, shading, R, cnt);
  }
}

void cast(const Frame& F, bool shading, bool u16, PacketRays& R, Counts& cnt) {
  if (F.composite != Composite::Over) {
    const bool max = F.composite == Composite::Mip;
    if (u16) (max ? castExtremePacket<std::uint16_t, true> : castExtremePacket<std::uint16_t, false>)(F, R, cnt);
    else (max ? castExtremePacket<std::uint8_t, true> : castExtremePacket<std::uint8_t, false>)(F, R, cnt);
    return;
  }
  if (u16) castFor<std::uint16_t>(F, shading, R, cnt);
  else castFor<std::uint8_t>(F, shading, R, cnt);
}

}  // namespace TCVOL_PACKET_NS
