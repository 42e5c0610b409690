#include "renderer/reference_renderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <glm/geometric.hpp>

#include "renderer/fast_renderer.h"
#include "renderer/gradient.h"
#include "renderer/parallel_guard.h"

namespace tcvol {

ReferenceRenderer::ReferenceRenderer(const Volume& vol) {
  n_[0] = static_cast<int>(vol.nx());
  n_[1] = static_cast<int>(vol.ny());
  n_[2] = static_cast<int>(vol.nz());
  spacing_ = vol.spacing();
  const std::int64_t n = static_cast<std::int64_t>(vol.voxelCount());
  v_.resize(static_cast<std::size_t>(n));
  ParallelGuard guard("reference.copy");  // renderer/parallel_guard.h
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) guard.run([&] { v_[i] = vol.value(static_cast<std::size_t>(i)); });
  guard.rethrow();
}

namespace {

struct Corner {
  std::size_t base;
  double f[3];
};

inline Corner locate(const int n[3], const glm::dvec3& p) {
  Corner c;
  int idx[3];
  for (int a = 0; a < 3; ++a) {
    double x = std::min(std::max(p[a], 0.0), static_cast<double>(n[a] - 1));
    int i = std::min(static_cast<int>(x), n[a] - 2);
    idx[a] = i;
    c.f[a] = x - i;
  }
  c.base = static_cast<std::size_t>(idx[0]) + static_cast<std::size_t>(n[0]) * (idx[1] + static_cast<std::size_t>(n[1]) * idx[2]);
  return c;
}

inline double trilinear(const double* v, std::size_t sy, std::size_t sz, std::size_t stride, const Corner& c) {
  auto at = [&](int dx, int dy, int dz) { return v[(c.base + dx + sy * dy + sz * dz) * stride]; };
  const double fx = c.f[0], fy = c.f[1], fz = c.f[2];
  double c00 = at(0, 0, 0) * (1 - fx) + at(1, 0, 0) * fx;
  double c10 = at(0, 1, 0) * (1 - fx) + at(1, 1, 0) * fx;
  double c01 = at(0, 0, 1) * (1 - fx) + at(1, 0, 1) * fx;
  double c11 = at(0, 1, 1) * (1 - fx) + at(1, 1, 1) * fx;
  double c0 = c00 * (1 - fy) + c10 * fy, c1 = c01 * (1 - fy) + c11 * fy;
  return c0 * (1 - fz) + c1 * fz;
}

}  // namespace

FrameStats ReferenceRenderer::render(const Settings& s, const Camera& cam, const TransferFunction& tf, Image& out) {
  auto t0 = std::chrono::steady_clock::now();
  FrameStats st;
  const int W = cam.width, H = cam.height;
  out.reshape(W, H);
  const bool hasCells = n_[0] > 1 && n_[1] > 1 && n_[2] > 1;
  if (s.shading && grad_.empty() && hasCells) {
    grad_ = centralDifferences(v_, n_, spacing_);
  }
  const double L0 = std::min({spacing_.x, spacing_.y, spacing_.z});
  const double ratio = s.effectiveStep();
  const double delta = ratio * L0;
  const glm::dvec3 h((n_[0] - 1) * 0.5 * spacing_.x, (n_[1] - 1) * 0.5 * spacing_.y, (n_[2] - 1) * 0.5 * spacing_.z);
  const glm::dvec3 origin = -h;
  const glm::dvec3 inv = 1.0 / spacing_;
  const glm::dvec3 light = -cam.w;
  const std::size_t sy = static_cast<std::size_t>(n_[0]), sz = sy * n_[1];
  std::uint64_t samples = 0, cast = 0;
  ParallelGuard guard("reference.render");
#pragma omp parallel for num_threads(resolveThreads(s.threads)) schedule(dynamic, 1) reduction(+ : samples, cast)
  for (int y = 0; y < H; ++y) guard.run([&] {
    for (int x = 0; x < W; ++x) {
      double C[3] = {0, 0, 0}, A = 0, tIn, tOut;
      const glm::dvec3 o = cam.rayOrigin(x + 0.5, y + 0.5);
      if (hasCells && intersectBox(o, cam.w, h, tIn, tOut)) {
        ++cast;
        const double anchor = tIn + 0.5 * delta;
        SampleSpan span{0, static_cast<long>(std::floor((tOut - anchor) / delta))};
        if (!s.clip.clipsNothing()) span = keptSamples(s.clip, h, o, cam.w, anchor, delta, span);
        for (long n = span.first; n <= span.last; ++n) {
          const glm::dvec3 p = (o + (anchor + n * delta) * cam.w - origin) * inv;
          const Corner c = locate(n_, p);
          const double v = trilinear(v_.data(), sy, sz, 1, c);
          auto rgba = tf.eval(v);
          ++samples;
          const double alpha = correctOpacity(rgba[3], ratio);
          if (alpha <= 0) continue;
          double col[3] = {rgba[0], rgba[1], rgba[2]};
          if (s.shading) {
            glm::dvec3 g;
            for (int a = 0; a < 3; ++a) g[a] = trilinear(grad_.data() + a, sy, sz, 3, c);
            const double len = std::sqrt(g.x * g.x + g.y * g.y + g.z * g.z);
            if (len >= 1e-6) {
              const double ndl = std::abs(glm::dot(g, light)) / len;
              const double spec = 0.2 * std::pow(ndl, 20.0);
              for (double& cc : col) cc = cc * (0.3 + 0.7 * ndl) + spec;
            }
          }
          const double wgt = (1 - A) * alpha;
          for (int k = 0; k < 3; ++k) C[k] += wgt * col[k];
          A += wgt;
        }
      }
      float* q = out.pixel(x, y);
      for (int k = 0; k < 3; ++k) q[k] = static_cast<float>(C[k] + (1 - A) * s.background[k]);
      q[3] = static_cast<float>(A);
    }
  });
  guard.rethrow();
  st.samples = samples;
  st.castPixels = cast;
  st.viablePixels = cast;
  st.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return st;
}

}  // namespace tcvol
