#include "renderer/traversal.h"

#include <algorithm>
#include <cmath>

namespace tcvol {
namespace {

// Per-frame constants in voxel-index space.
struct Frame {
  const float* v;
  const float* grad;
  const float* tf;
  int nx, ny, nz;
  std::size_t sy, sz;  // strides
  float maxX, maxY, maxZ;
  glm::dvec3 origin, invSpacing, halfExtent;
  glm::dvec3 w;
  double delta;
  float ert;
  glm::vec3 light;  // head-light l = h = -w
};

inline void cellOf(float p, float maxP, int n, int& i0, float& f) {
  p = std::min(std::max(p, 0.f), maxP);
  int i = static_cast<int>(p);
  if (i > n - 2) i = n - 2;
  i0 = i;
  f = p - static_cast<float>(i);
}

template <bool Shade>
inline void castRay(const Frame& F, const glm::dvec3& o, double tLo, double tHi, double tIn, float out[4],
                    std::uint64_t& samples) {
  const double anchor = tIn + 0.5 * F.delta;
  const double nLo = std::ceil((tLo - anchor) / F.delta), nHi = std::floor((tHi - anchor) / F.delta);
  float C[3] = {0, 0, 0}, A = 0;
  if (nHi >= nLo) {
    // Sample n sits at base + n * step in voxel-index coordinates.
    const glm::dvec3 b = (o + anchor * F.w - F.origin) * F.invSpacing;
    const glm::dvec3 s = F.delta * F.w * F.invSpacing;
    const float bx = static_cast<float>(b.x), by = static_cast<float>(b.y), bz = static_cast<float>(b.z);
    const float stx = static_cast<float>(s.x), sty = static_cast<float>(s.y), stz = static_cast<float>(s.z);
    const long n0 = static_cast<long>(nLo), n1 = static_cast<long>(nHi);
    long n = n0;
    for (; n <= n1; ++n) {
      const float fn = static_cast<float>(n);
      int i, j, k;
      float fx, fy, fz;
      cellOf(bx + fn * stx, F.maxX, F.nx, i, fx);
      cellOf(by + fn * sty, F.maxY, F.ny, j, fy);
      cellOf(bz + fn * stz, F.maxZ, F.nz, k, fz);
      const std::size_t base = static_cast<std::size_t>(i) + F.sy * j + F.sz * k;
      const float* c = F.v + base;
      const float c00 = c[0] + fx * (c[1] - c[0]);
      const float c10 = c[F.sy] + fx * (c[F.sy + 1] - c[F.sy]);
      const float c01 = c[F.sz] + fx * (c[F.sz + 1] - c[F.sz]);
      const float c11 = c[F.sz + F.sy] + fx * (c[F.sz + F.sy + 1] - c[F.sz + F.sy]);
      const float c0 = c00 + fy * (c10 - c00), c1 = c01 + fy * (c11 - c01);
      const float val = c0 + fz * (c1 - c0);
      // Classification: linear between table entries.
      float tv = std::min(std::max(val, 0.f), 1.f) * static_cast<float>(TfTable::kBins);
      int bi = static_cast<int>(tv);
      if (bi > TfTable::kBins - 1) bi = TfTable::kBins - 1;
      const float bf = tv - static_cast<float>(bi);
      const float* e = F.tf + bi * 4;
      const float alpha = e[3] + bf * (e[7] - e[3]);
      if (alpha <= 0.f) continue;
      float r = e[0] + bf * (e[4] - e[0]), g = e[1] + bf * (e[5] - e[1]), bl = e[2] + bf * (e[6] - e[2]);
      if constexpr (Shade) {
        float gr[3];
        for (int a = 0; a < 3; ++a) {
          const float* q = F.grad + base * 3 + a;
          const std::size_t sy3 = F.sy * 3, sz3 = F.sz * 3;
          const float g00 = q[0] + fx * (q[3] - q[0]);
          const float g10 = q[sy3] + fx * (q[sy3 + 3] - q[sy3]);
          const float g01 = q[sz3] + fx * (q[sz3 + 3] - q[sz3]);
          const float g11 = q[sz3 + sy3] + fx * (q[sz3 + sy3 + 3] - q[sz3 + sy3]);
          const float g0 = g00 + fy * (g10 - g00), g1 = g01 + fy * (g11 - g01);
          gr[a] = g0 + fz * (g1 - g0);
        }
        const float len = std::sqrt(gr[0] * gr[0] + gr[1] * gr[1] + gr[2] * gr[2]);
        if (len >= 1e-6f) {
          const float ndl = std::abs(gr[0] * F.light.x + gr[1] * F.light.y + gr[2] * F.light.z) / len;
          const float n2 = ndl * ndl, n4 = n2 * n2, n8 = n4 * n4, n16 = n8 * n8;
          const float spec = n16 * n4;  // ndl^20 (l = h: the head-light)
          const float diff = 0.3f + 0.7f * ndl;
          r = r * diff + 0.2f * spec;
          g = g * diff + 0.2f * spec;
          bl = bl * diff + 0.2f * spec;
        }
      }
      const float wgt = (1.f - A) * alpha;
      C[0] += wgt * r;
      C[1] += wgt * g;
      C[2] += wgt * bl;
      A += wgt;
      if (A >= F.ert) { ++n; break; }
    }
    samples += static_cast<std::uint64_t>(n - n0);
  }
  out[0] = C[0];
  out[1] = C[1];
  out[2] = C[2];
  out[3] = A;
}

}  // namespace

TraversalCounts traverseImage(const TraversalParams& p, const DepthBuffers* depth, Image& out, int threads) {
  const Grid& g = *p.grid;
  const int W = p.camera.width, H = p.camera.height;
  if (out.width != W || out.height != H) out = Image(W, H);
  Frame F;
  F.v = g.v.data();
  F.grad = p.gradient;
  F.tf = p.table->rgba.data();
  F.nx = g.nx;
  F.ny = g.ny;
  F.nz = g.nz;
  F.sy = static_cast<std::size_t>(g.nx);
  F.sz = static_cast<std::size_t>(g.nx) * g.ny;
  F.maxX = static_cast<float>(g.nx - 1);
  F.maxY = static_cast<float>(g.ny - 1);
  F.maxZ = static_cast<float>(g.nz - 1);
  F.origin = g.origin();
  F.invSpacing = 1.0 / g.spacing;
  F.halfExtent = g.halfExtent();
  F.w = p.camera.w;
  F.delta = p.delta;
  F.ert = p.ert;
  F.light = glm::vec3(-p.camera.w);
  const bool hasCells = g.nx > 1 && g.ny > 1 && g.nz > 1;
  TraversalCounts total;
  std::uint64_t samples = 0, cast = 0, viable = 0;
#pragma omp parallel for num_threads(std::max(1, threads)) schedule(dynamic, 1) reduction(+ : samples, cast, viable)
  for (int y = 0; y < H; ++y) {
    for (int x = 0; x < W; ++x) {
      float px[4] = {0, 0, 0, 0};
      double tIn, tOut;
      const glm::dvec3 o = p.camera.rayOrigin(x + 0.5, y + 0.5);
      if (hasCells && intersectBox(o, F.w, F.halfExtent, tIn, tOut)) {
        double tLo = tIn, tHi = tOut;
        bool go = true;
        if (depth) {
          const std::size_t i = static_cast<std::size_t>(y) * W + x;
          go = depth->zn[i] <= depth->zf[i];
          tLo = std::max(tLo, static_cast<double>(depth->zn[i]));
          tHi = std::min(tHi, static_cast<double>(depth->zf[i]));
          viable += go;
        }
        if (go) {
          ++cast;
          if (p.shading) castRay<true>(F, o, tLo, tHi, tIn, px, samples);
          else castRay<false>(F, o, tLo, tHi, tIn, px, samples);
        }
      }
      float* q = out.pixel(x, y);
      for (int c = 0; c < 3; ++c) q[c] = px[c] + (1.f - px[3]) * p.background[c];
      q[3] = px[3];
    }
  }
  total.samples = samples;
  total.castPixels = cast;
  total.viablePixels = depth ? viable : cast;
  return total;
}

}  // namespace tcvol
