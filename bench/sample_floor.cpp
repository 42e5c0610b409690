#include "bench/sample_floor.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <immintrin.h>

#include "renderer/avx2_region.h"
#include "renderer/clock.h"

namespace tcvol::bench {

namespace {
constexpr int kLanes = 8;
constexpr float kStep = 0.4f;  // voxels, the default step on a 1-voxel L0
constexpr float kErt = 0.99f;
}  // namespace

struct FloorScene {
  const void* codes = nullptr;
  bool u16 = false;
  bool shading = false;
  float scale = 1;
  float gc[3] = {1, 1, 1};  // scale / (2 s_a)
  float light[3] = {0, 0, 1};
  std::size_t sy = 0, sz = 0;
  const float* tf = nullptr;
  // Corner differences (x, y, z, 0) of the block's voxels, block-local, x fastest.
  std::vector<float> diff;
  int lo[3] = {0, 0, 0};  // block origin in the grid
  int side = 0;           // voxels a side of the block
  std::size_t dy = 0, dz = 0;  // strides of `diff` in voxels
  float dir[3] = {0, 0, 0};    // step in voxels
  std::vector<float> start;    // rays x 3, grid voxel coordinates
  int rays = 0, length = 0;
};

namespace {

template <class T>
inline float code(const FloorScene& s, std::size_t i) {
  return static_cast<float>(static_cast<const T*>(s.codes)[i]);
}

// One sample of one ray: p in grid voxel coordinates, inside the block.
template <class T>
inline void sampleScalar(const FloorScene& s, float px, float py, float pz, float acc[4]) {
  const int i = static_cast<int>(px), j = static_cast<int>(py), k = static_cast<int>(pz);
  const float fx = px - static_cast<float>(i), fy = py - static_cast<float>(j), fz = pz - static_cast<float>(k);
  const std::size_t b = static_cast<std::size_t>(i) + s.sy * j + s.sz * k;
  auto lerp = [](float a, float c, float f) { return a + f * (c - a); };
  const float c00 = lerp(code<T>(s, b), code<T>(s, b + 1), fx), c10 = lerp(code<T>(s, b + s.sy), code<T>(s, b + s.sy + 1), fx);
  const float c01 = lerp(code<T>(s, b + s.sz), code<T>(s, b + s.sz + 1), fx);
  const float c11 = lerp(code<T>(s, b + s.sz + s.sy), code<T>(s, b + s.sz + s.sy + 1), fx);
  const float val = lerp(lerp(c00, c10, fy), lerp(c01, c11, fy), fz);
  const float tv = std::min(std::max(val * s.scale, 0.f), 1.f) * static_cast<float>(TfTable::kBins);
  const int bi = std::min(static_cast<int>(tv), TfTable::kBins - 1);
  const float bf = tv - static_cast<float>(bi);
  const float* e = s.tf + bi * 4;
  float c[4];
  for (int q = 0; q < 4; ++q) c[q] = lerp(e[q], e[q + 4], bf);
  if (s.shading) {
    const std::size_t d = static_cast<std::size_t>(i - s.lo[0]) + s.dy * (j - s.lo[1]) + s.dz * (k - s.lo[2]);
    float g[3];
    for (int a = 0; a < 3; ++a) {
      auto at = [&](std::size_t o) { return s.diff[(d + o) * 4 + a]; };
      const float g00 = lerp(at(0), at(1), fx), g10 = lerp(at(s.dy), at(s.dy + 1), fx);
      const float g01 = lerp(at(s.dz), at(s.dz + 1), fx), g11 = lerp(at(s.dz + s.dy), at(s.dz + s.dy + 1), fx);
      g[a] = lerp(lerp(g00, g10, fy), lerp(g01, g11, fy), fz) * s.gc[a];
    }
    const float len = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]) + 1e-30f;
    const float ndl = std::abs(g[0] * s.light[0] + g[1] * s.light[1] + g[2] * s.light[2]) / len;
    const float n2 = ndl * ndl, n4 = n2 * n2, n8 = n4 * n4, n16 = n8 * n8;
    const float spec = 0.2f * (n16 * n4), diffuse = 0.3f + 0.7f * ndl;
    for (int q = 0; q < 3; ++q) c[q] = c[q] * diffuse + spec;
  }
  const float w = (1.f - acc[3]) * c[3];
  for (int q = 0; q < 3; ++q) acc[q] += w * c[q];
  acc[3] += w;
  if (acc[3] >= kErt)  // restart: every sample does the same work
    for (int q = 0; q < 4; ++q) acc[q] = 0;
}

template <class T>
void runScalarT(const FloorScene& s, float* out) {
  for (int r = 0; r < s.rays; ++r) {
    float acc[4] = {0, 0, 0, 0};
    const float* o = &s.start[r * 3];
    for (int n = 0; n < s.length; ++n) {
      const float fn = static_cast<float>(n);
      sampleScalar<T>(s, o[0] + fn * s.dir[0], o[1] + fn * s.dir[1], o[2] + fn * s.dir[2], acc);
    }
    std::copy(acc, acc + 4, out + r * 4);
  }
}

// The 8 lanes' rgba as rays r0 .. r0 + 7 (those below `rays`).
inline void storeRays(float* out, int r0, int rays, const float* r, const float* g, const float* b, const float* a) {
  for (int l = 0; l < kLanes && r0 + l < rays; ++l) {
    float* o = out + (r0 + l) * 4;
    o[0] = r[l];
    o[1] = g[l];
    o[2] = b[l];
    o[3] = a[l];
  }
}

typedef float v8f __attribute__((vector_size(32)));
typedef int v8i __attribute__((vector_size(32)));

// Always inlined into the kernel (also into its AVX2 clone), so no 32-byte vector crosses a
// call: GCC's note on the ABI of such calls without AVX (-Wpsabi) does not apply and is off
// for this file (bench/CMakeLists.txt).
[[gnu::always_inline]] inline v8f lerp8(v8f a, v8f c, v8f f) { return a + f * (c - a); }

// 8 rays a step: the lanes are rays; the loads are per lane, the arithmetic is the scalar
// kernel's, lane by lane. The kernel for CPUs without AVX2.
template <class T>
void runSimdT(const FloorScene& s, float* out) {
  const T* v = static_cast<const T*>(s.codes);
  for (int r0 = 0; r0 < s.rays; r0 += kLanes) {
    v8f ox, oy, oz;
    for (int l = 0; l < kLanes; ++l) {
      const int r = std::min(r0 + l, s.rays - 1);
      ox[l] = s.start[r * 3];
      oy[l] = s.start[r * 3 + 1];
      oz[l] = s.start[r * 3 + 2];
    }
    v8f aR = {}, aG = {}, aB = {}, aA = {};
    for (int n = 0; n < s.length; ++n) {
      const float fn = static_cast<float>(n);
      const v8f px = ox + fn * s.dir[0], py = oy + fn * s.dir[1], pz = oz + fn * s.dir[2];
      const v8i i = __builtin_convertvector(px, v8i), j = __builtin_convertvector(py, v8i), k = __builtin_convertvector(pz, v8i);
      const v8f fx = px - __builtin_convertvector(i, v8f), fy = py - __builtin_convertvector(j, v8f),
                fz = pz - __builtin_convertvector(k, v8f);
      v8f c000, c100, c010, c110, c001, c101, c011, c111;
      for (int l = 0; l < kLanes; ++l) {
        const std::size_t b = static_cast<std::size_t>(i[l]) + s.sy * j[l] + s.sz * k[l];
        c000[l] = v[b];
        c100[l] = v[b + 1];
        c010[l] = v[b + s.sy];
        c110[l] = v[b + s.sy + 1];
        c001[l] = v[b + s.sz];
        c101[l] = v[b + s.sz + 1];
        c011[l] = v[b + s.sz + s.sy];
        c111[l] = v[b + s.sz + s.sy + 1];
      }
      const v8f val = lerp8(lerp8(lerp8(c000, c100, fx), lerp8(c010, c110, fx), fy),
                            lerp8(lerp8(c001, c101, fx), lerp8(c011, c111, fx), fy), fz);
      v8f tv = val * s.scale;
      tv = tv < 0.f ? 0.f : tv;
      tv = tv > 1.f ? 1.f : tv;
      tv = tv * static_cast<float>(TfTable::kBins);
      v8i bi = __builtin_convertvector(tv, v8i);
      bi = bi > TfTable::kBins - 1 ? TfTable::kBins - 1 : bi;
      const v8f bf = tv - __builtin_convertvector(bi, v8f);
      v8f e[8];
      for (int l = 0; l < kLanes; ++l) {
        const float* t = s.tf + bi[l] * 4;
        for (int q = 0; q < 8; ++q) e[q][l] = t[q];
      }
      v8f cR = lerp8(e[0], e[4], bf), cG = lerp8(e[1], e[5], bf), cB = lerp8(e[2], e[6], bf);
      const v8f cA = lerp8(e[3], e[7], bf);
      if (s.shading) {
        v8f g[3];
        for (int a = 0; a < 3; ++a) {
          v8f q000, q100, q010, q110, q001, q101, q011, q111;
          for (int l = 0; l < kLanes; ++l) {
            const std::size_t d = static_cast<std::size_t>(i[l] - s.lo[0]) + s.dy * (j[l] - s.lo[1]) + s.dz * (k[l] - s.lo[2]);
            const float* t = s.diff.data() + a;
            q000[l] = t[d * 4];
            q100[l] = t[(d + 1) * 4];
            q010[l] = t[(d + s.dy) * 4];
            q110[l] = t[(d + s.dy + 1) * 4];
            q001[l] = t[(d + s.dz) * 4];
            q101[l] = t[(d + s.dz + 1) * 4];
            q011[l] = t[(d + s.dz + s.dy) * 4];
            q111[l] = t[(d + s.dz + s.dy + 1) * 4];
          }
          g[a] = lerp8(lerp8(lerp8(q000, q100, fx), lerp8(q010, q110, fx), fy),
                       lerp8(lerp8(q001, q101, fx), lerp8(q011, q111, fx), fy), fz) *
                 s.gc[a];
        }
        v8f len = {};
        const v8f sq = g[0] * g[0] + g[1] * g[1] + g[2] * g[2];
        for (int l = 0; l < kLanes; ++l) len[l] = std::sqrt(sq[l]);
        len = len + 1e-30f;
        v8f dot = g[0] * s.light[0] + g[1] * s.light[1] + g[2] * s.light[2];
        dot = dot < 0.f ? -dot : dot;
        const v8f ndl = dot / len;
        const v8f n2 = ndl * ndl, n4 = n2 * n2, n8 = n4 * n4, n16 = n8 * n8;
        const v8f spec = 0.2f * (n16 * n4), diffuse = 0.3f + 0.7f * ndl;
        cR = cR * diffuse + spec;
        cG = cG * diffuse + spec;
        cB = cB * diffuse + spec;
      }
      const v8f w = (1.f - aA) * cA;
      aR += w * cR;
      aG += w * cG;
      aB += w * cB;
      aA += w;
      const v8i done = aA >= kErt;
      aR = done ? 0.f : aR;
      aG = done ? 0.f : aG;
      aB = done ? 0.f : aB;
      aA = done ? 0.f : aA;
    }
    storeRays(out, r0, s.rays, reinterpret_cast<const float*>(&aR), reinterpret_cast<const float*>(&aG),
              reinterpret_cast<const float*>(&aB), reinterpret_cast<const float*>(&aA));
  }
}

// The same 8 rays with AVX2 gathers: the codes of two x-neighbours come in one 32-bit gather
// (u8: the bytes at b - 2 .. b + 1, so nothing past the voxels is read), TF entries and corner
// differences in 32-bit float gathers. The arithmetic is runSimdT's, operation for operation.
// Compiled for AVX2 (the lambdas too), called only where the CPU has it.
TCVOL_AVX2_BEGIN
template <class T>
void runAvx2T(const FloorScene& s, float* out) {
  const auto* bytes = static_cast<const unsigned char*>(s.codes);
  const __m256 zero = _mm256_setzero_ps(), one = _mm256_set1_ps(1.f), bins = _mm256_set1_ps(static_cast<float>(TfTable::kBins));
  const __m256i lastBin = _mm256_set1_epi32(TfTable::kBins - 1), byteMask = _mm256_set1_epi32(0xff),
                halfMask = _mm256_set1_epi32(0xffff);
  const __m256 signMask = _mm256_set1_ps(-0.f);
  auto lerp = [](__m256 a, __m256 c, __m256 f) { return _mm256_add_ps(a, _mm256_mul_ps(f, _mm256_sub_ps(c, a))); };
  // The codes at voxel indices idx and idx + 1, as floats.
  auto pair = [&](__m256i idx, __m256& lo, __m256& hi) {
    __m256i w;
    if constexpr (sizeof(T) == 1) {
      w = _mm256_i32gather_epi32(reinterpret_cast<const int*>(bytes - 2), idx, 1);
      lo = _mm256_cvtepi32_ps(_mm256_and_si256(_mm256_srli_epi32(w, 16), byteMask));
      hi = _mm256_cvtepi32_ps(_mm256_srli_epi32(w, 24));
    } else {
      w = _mm256_i32gather_epi32(reinterpret_cast<const int*>(bytes), idx, 2);
      lo = _mm256_cvtepi32_ps(_mm256_and_si256(w, halfMask));
      hi = _mm256_cvtepi32_ps(_mm256_srli_epi32(w, 16));
    }
  };
  const __m256i sy = _mm256_set1_epi32(static_cast<int>(s.sy)), sz = _mm256_set1_epi32(static_cast<int>(s.sz));
  const __m256i dy = _mm256_set1_epi32(static_cast<int>(s.dy)), dz = _mm256_set1_epi32(static_cast<int>(s.dz));
  const __m256i lo0 = _mm256_set1_epi32(s.lo[0]), lo1 = _mm256_set1_epi32(s.lo[1]), lo2 = _mm256_set1_epi32(s.lo[2]);
  for (int r0 = 0; r0 < s.rays; r0 += kLanes) {
    alignas(32) float sx[kLanes], sy0[kLanes], sz0[kLanes];
    for (int l = 0; l < kLanes; ++l) {
      const int r = std::min(r0 + l, s.rays - 1);
      sx[l] = s.start[r * 3];
      sy0[l] = s.start[r * 3 + 1];
      sz0[l] = s.start[r * 3 + 2];
    }
    const __m256 ox = _mm256_load_ps(sx), oy = _mm256_load_ps(sy0), oz = _mm256_load_ps(sz0);
    __m256 aR = zero, aG = zero, aB = zero, aA = zero;
    for (int n = 0; n < s.length; ++n) {
      const float fn = static_cast<float>(n);
      const __m256 px = _mm256_add_ps(ox, _mm256_set1_ps(fn * s.dir[0]));
      const __m256 py = _mm256_add_ps(oy, _mm256_set1_ps(fn * s.dir[1]));
      const __m256 pz = _mm256_add_ps(oz, _mm256_set1_ps(fn * s.dir[2]));
      const __m256i i = _mm256_cvttps_epi32(px), j = _mm256_cvttps_epi32(py), k = _mm256_cvttps_epi32(pz);
      const __m256 fx = _mm256_sub_ps(px, _mm256_cvtepi32_ps(i)), fy = _mm256_sub_ps(py, _mm256_cvtepi32_ps(j)),
                   fz = _mm256_sub_ps(pz, _mm256_cvtepi32_ps(k));
      const __m256i b = _mm256_add_epi32(i, _mm256_add_epi32(_mm256_mullo_epi32(j, sy), _mm256_mullo_epi32(k, sz)));
      __m256 c000, c100, c010, c110, c001, c101, c011, c111;
      pair(b, c000, c100);
      pair(_mm256_add_epi32(b, sy), c010, c110);
      pair(_mm256_add_epi32(b, sz), c001, c101);
      pair(_mm256_add_epi32(b, _mm256_add_epi32(sy, sz)), c011, c111);
      const __m256 val = lerp(lerp(lerp(c000, c100, fx), lerp(c010, c110, fx), fy), lerp(lerp(c001, c101, fx), lerp(c011, c111, fx), fy), fz);
      __m256 tv = _mm256_mul_ps(val, _mm256_set1_ps(s.scale));
      tv = _mm256_blendv_ps(tv, zero, _mm256_cmp_ps(tv, zero, _CMP_LT_OQ));
      tv = _mm256_blendv_ps(tv, one, _mm256_cmp_ps(tv, one, _CMP_GT_OQ));
      tv = _mm256_mul_ps(tv, bins);
      __m256i bi = _mm256_cvttps_epi32(tv);
      bi = _mm256_min_epi32(bi, lastBin);
      const __m256 bf = _mm256_sub_ps(tv, _mm256_cvtepi32_ps(bi));
      const __m256i e0 = _mm256_slli_epi32(bi, 2);
      __m256 e[8];
      for (int q = 0; q < 8; ++q) e[q] = _mm256_i32gather_ps(s.tf + q, e0, 4);
      __m256 cR = lerp(e[0], e[4], bf), cG = lerp(e[1], e[5], bf), cB = lerp(e[2], e[6], bf);
      const __m256 cA = lerp(e[3], e[7], bf);
      if (s.shading) {
        const __m256i d = _mm256_add_epi32(
            _mm256_sub_epi32(i, lo0),
            _mm256_add_epi32(_mm256_mullo_epi32(_mm256_sub_epi32(j, lo1), dy), _mm256_mullo_epi32(_mm256_sub_epi32(k, lo2), dz)));
        const __m256i d4 = _mm256_slli_epi32(d, 2), one4 = _mm256_set1_epi32(4);
        const __m256i dy4 = _mm256_slli_epi32(dy, 2), dz4 = _mm256_slli_epi32(dz, 2);
        const __m256i o[8] = {d4,
                              _mm256_add_epi32(d4, one4),
                              _mm256_add_epi32(d4, dy4),
                              _mm256_add_epi32(d4, _mm256_add_epi32(dy4, one4)),
                              _mm256_add_epi32(d4, dz4),
                              _mm256_add_epi32(d4, _mm256_add_epi32(dz4, one4)),
                              _mm256_add_epi32(d4, _mm256_add_epi32(dz4, dy4)),
                              _mm256_add_epi32(d4, _mm256_add_epi32(_mm256_add_epi32(dz4, dy4), one4))};
        __m256 g[3];
        for (int a = 0; a < 3; ++a) {
          const float* t = s.diff.data() + a;
          __m256 q[8];
          for (int c = 0; c < 8; ++c) q[c] = _mm256_i32gather_ps(t, o[c], 4);
          g[a] = _mm256_mul_ps(lerp(lerp(lerp(q[0], q[1], fx), lerp(q[2], q[3], fx), fy), lerp(lerp(q[4], q[5], fx), lerp(q[6], q[7], fx), fy), fz),
                               _mm256_set1_ps(s.gc[a]));
        }
        const __m256 sq = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(g[0], g[0]), _mm256_mul_ps(g[1], g[1])), _mm256_mul_ps(g[2], g[2]));
        const __m256 len = _mm256_add_ps(_mm256_sqrt_ps(sq), _mm256_set1_ps(1e-30f));
        __m256 dot = _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(g[0], _mm256_set1_ps(s.light[0])), _mm256_mul_ps(g[1], _mm256_set1_ps(s.light[1]))),
                                   _mm256_mul_ps(g[2], _mm256_set1_ps(s.light[2])));
        dot = _mm256_andnot_ps(signMask, dot);
        const __m256 ndl = _mm256_div_ps(dot, len);
        const __m256 n2 = _mm256_mul_ps(ndl, ndl), n4 = _mm256_mul_ps(n2, n2), n8 = _mm256_mul_ps(n4, n4), n16 = _mm256_mul_ps(n8, n8);
        const __m256 spec = _mm256_mul_ps(_mm256_set1_ps(0.2f), _mm256_mul_ps(n16, n4));
        const __m256 diffuse = _mm256_add_ps(_mm256_set1_ps(0.3f), _mm256_mul_ps(_mm256_set1_ps(0.7f), ndl));
        cR = _mm256_add_ps(_mm256_mul_ps(cR, diffuse), spec);
        cG = _mm256_add_ps(_mm256_mul_ps(cG, diffuse), spec);
        cB = _mm256_add_ps(_mm256_mul_ps(cB, diffuse), spec);
      }
      const __m256 w = _mm256_mul_ps(_mm256_sub_ps(one, aA), cA);
      aR = _mm256_add_ps(aR, _mm256_mul_ps(w, cR));
      aG = _mm256_add_ps(aG, _mm256_mul_ps(w, cG));
      aB = _mm256_add_ps(aB, _mm256_mul_ps(w, cB));
      aA = _mm256_add_ps(aA, w);
      const __m256 done = _mm256_cmp_ps(aA, _mm256_set1_ps(kErt), _CMP_GE_OQ);
      aR = _mm256_andnot_ps(done, aR);
      aG = _mm256_andnot_ps(done, aG);
      aB = _mm256_andnot_ps(done, aB);
      aA = _mm256_andnot_ps(done, aA);
    }
    alignas(32) float lr[kLanes], lg[kLanes], lb[kLanes], la[kLanes];
    _mm256_store_ps(lr, aR);
    _mm256_store_ps(lg, aG);
    _mm256_store_ps(lb, aB);
    _mm256_store_ps(la, aA);
    storeRays(out, r0, s.rays, lr, lg, lb, la);
  }
}
TCVOL_AVX2_END

}  // namespace

SampleFloorKernels::SampleFloorKernels(const Grid& g, const TfTable& table, bool shading) : s_(new FloorScene) {
  FloorScene& s = *s_;
  if (g.empty() || std::min({g.nx, g.ny, g.nz}) < 8 || table.rgba.size() < (TfTable::kBins + 1) * 4u) return;
  s.codes = g.code == VoxelCode::U8 ? static_cast<const void*>(g.u8()) : static_cast<const void*>(g.u16());
  s.u16 = g.code == VoxelCode::U16;
  s.shading = shading;
  s.scale = g.scale;
  for (int a = 0; a < 3; ++a) s.gc[a] = static_cast<float>(g.scale / (2 * g.spacing[a]));
  const float l[3] = {0.3f, 0.5f, 0.81f};
  const float ln = std::sqrt(l[0] * l[0] + l[1] * l[1] + l[2] * l[2]);
  for (int a = 0; a < 3; ++a) s.light[a] = l[a] / ln;
  s.sy = static_cast<std::size_t>(g.nx);
  s.sz = s.sy * static_cast<std::size_t>(g.ny);
  s.tf = table.rgba.data();
  // The block: up to 32 voxels a side around the centre, one voxel inside the border.
  const int n[3] = {g.nx, g.ny, g.nz};
  s.side = std::min({32, g.nx - 2, g.ny - 2, g.nz - 2});
  for (int a = 0; a < 3; ++a) s.lo[a] = std::max(1, (n[a] - s.side) / 2);
  s.dy = static_cast<std::size_t>(s.side);
  s.dz = s.dy * s.side;
  s.diff.assign(s.dz * s.side * 4, 0.f);
  for (int k = 0; k < s.side; ++k)
    for (int j = 0; j < s.side; ++j)
      for (int i = 0; i < s.side; ++i) {
        const std::size_t gi = g.index(s.lo[0] + i, s.lo[1] + j, s.lo[2] + k);
        float* d = &s.diff[(i + s.dy * j + s.dz * k) * 4];
        d[0] = static_cast<float>(g.codeAt(gi + 1)) - static_cast<float>(g.codeAt(gi - 1));
        d[1] = static_cast<float>(g.codeAt(gi + s.sy)) - static_cast<float>(g.codeAt(gi - s.sy));
        d[2] = static_cast<float>(g.codeAt(gi + s.sz)) - static_cast<float>(g.codeAt(gi - s.sz));
      }
  // Rays along a fixed oblique direction, starts on a lattice in the block's lower corner
  // region, each short enough to stay inside the block's cells.
  const float w[3] = {0.36f, 0.48f, 0.8f};  // unit length
  for (int a = 0; a < 3; ++a) s.dir[a] = kStep * w[a];
  const float span = static_cast<float>(s.side - 1) * 0.5f;
  s.length = std::max(1, static_cast<int>(span / kStep));
  const int per = 16;
  for (int b = 0; b < per; ++b)
    for (int c = 0; c < per; ++c) {
      const float u = 0.03f + (span - 0.06f) * (b + 0.37f) / per, t = 0.03f + (span - 0.06f) * (c + 0.61f) / per;
      s.start.push_back(static_cast<float>(s.lo[0]) + u);
      s.start.push_back(static_cast<float>(s.lo[1]) + t);
      s.start.push_back(static_cast<float>(s.lo[2]) + 0.05f);
    }
  s.rays = per * per;
}

SampleFloorKernels::~SampleFloorKernels() { delete s_; }
int SampleFloorKernels::rays() const { return s_->rays; }
int SampleFloorKernels::length() const { return s_->length; }
void SampleFloorKernels::ray(int r, float o[3], float step[3]) const {
  for (int a = 0; a < 3; ++a) {
    o[a] = s_->start[r * 3 + a];
    step[a] = s_->dir[a];
  }
}
const float* SampleFloorKernels::light() const { return s_->light; }

void SampleFloorKernels::runScalar(std::vector<float>& out) const {
  out.assign(static_cast<std::size_t>(s_->rays) * 4, 0.f);
  if (!s_->rays) return;
  if (s_->u16) runScalarT<std::uint16_t>(*s_, out.data());
  else runScalarT<std::uint8_t>(*s_, out.data());
}

bool SampleFloorKernels::hasAvx2() { return __builtin_cpu_supports("avx2"); }

void SampleFloorKernels::runSimd(std::vector<float>& out, bool allowAvx2) const {
  out.assign(static_cast<std::size_t>(s_->rays) * 4, 0.f);
  if (!s_->rays) return;
  const bool avx2 = allowAvx2 && hasAvx2();
  if (s_->u16) (avx2 ? runAvx2T<std::uint16_t> : runSimdT<std::uint16_t>)(*s_, out.data());
  else (avx2 ? runAvx2T<std::uint8_t> : runSimdT<std::uint8_t>)(*s_, out.data());
}

SampleFloor measureSampleFloor(const Grid& g, const TfTable& table, bool shading, double minMs, int repeats) {
  SampleFloor f;
  SampleFloorKernels k(g, table, shading);
  if (!k.rays()) return f;
  f.samples = static_cast<std::uint64_t>(k.rays()) * k.length();
  std::vector<float> out;
  auto time = [&](bool simd) {
    double best = std::numeric_limits<double>::infinity();
    for (int r = 0; r < std::max(1, repeats); ++r) {
      std::uint64_t passes = 0;
      const auto t0 = Clock::now();
      double ms = 0;
      do {
        if (simd) k.runSimd(out);
        else k.runScalar(out);
        ++passes;
        ms = msSince(t0);
      } while (ms < minMs);
      best = std::min(best, ms * 1e6 / (static_cast<double>(passes) * f.samples));
    }
    return best;
  };
  f.scalarNs = time(false);
  f.simdNs = time(true);
  return f;
}

double frameFloorMs(double samples, double nsPerSample, int threads, double projectionMs) {
  return samples * nsPerSample * 1e-6 / std::max(1, threads) + projectionMs;
}

}  // namespace tcvol::bench
