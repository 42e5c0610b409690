#include "bench/needed_samples.h"

#include <algorithm>
#include <cmath>

#include "renderer/parallel_guard.h"

namespace tcvol::bench {

SampleCount countNeededSamples(const Grid& g, const TransferFunction& tf, const Camera& cam, double stepL0, double ert,
                               int threads) {
  SampleCount total;
  if (g.nx < 2 || g.ny < 2 || g.nz < 2 || !(stepL0 > 0)) return total;
  TfTable table;
  table.build(tf, stepL0);
  const double L0 = std::min({g.spacing.x, g.spacing.y, g.spacing.z});
  const double delta = stepL0 * L0;
  const glm::dvec3 h = g.halfExtent(), origin = g.origin(), inv = 1.0 / g.spacing;
  const std::size_t sy = static_cast<std::size_t>(g.nx), sz = sy * static_cast<std::size_t>(g.ny);
  const float* tfr = table.rgba.data();
  std::uint64_t needed = 0, lattice = 0;
  ParallelGuard guard("bench.needed");  // renderer/parallel_guard.h
#pragma omp parallel for num_threads(std::max(1, threads)) schedule(dynamic, 4) reduction(+ : needed, lattice)
  for (int y = 0; y < cam.height; ++y) guard.run([&] {
    for (int x = 0; x < cam.width; ++x) {
      const glm::dvec3 o = cam.rayOrigin(x + 0.5, y + 0.5);
      double tIn, tOut;
      if (!intersectBox(o, cam.w, h, tIn, tOut)) continue;
      const double span = (tOut - tIn) / delta - 0.5;
      if (span < 0) continue;
      const long last = static_cast<long>(std::floor(span));
      lattice += static_cast<std::uint64_t>(last + 1);
      double A = 0;
      for (long n = 0; n <= last; ++n) {
        const glm::dvec3 p = (o + (tIn + (n + 0.5) * delta) * cam.w - origin) * inv;
        int idx[3];
        double f[3];
        const int dims[3] = {g.nx, g.ny, g.nz};
        for (int a = 0; a < 3; ++a) {
          const double q = std::clamp(p[a], 0.0, static_cast<double>(dims[a] - 1));
          int i = std::min(static_cast<int>(q), dims[a] - 2);
          idx[a] = i;
          f[a] = q - i;
        }
        const std::size_t b = idx[0] + sy * idx[1] + sz * idx[2];
        auto c = [&](std::size_t o) { return static_cast<double>(g.value(b + o)); };
        const double c00 = c(0) + f[0] * (c(1) - c(0)), c10 = c(sy) + f[0] * (c(sy + 1) - c(sy));
        const double c01 = c(sz) + f[0] * (c(sz + 1) - c(sz)), c11 = c(sz + sy) + f[0] * (c(sz + sy + 1) - c(sz + sy));
        const double c0 = c00 + f[1] * (c10 - c00), c1 = c01 + f[1] * (c11 - c01);
        const double val = std::clamp(c0 + f[2] * (c1 - c0), 0.0, 1.0) * TfTable::kBins;
        const int e = std::min(static_cast<int>(val), TfTable::kBins - 1);
        const double alpha = tfr[e * 4 + 3] + (val - e) * (tfr[e * 4 + 7] - tfr[e * 4 + 3]);
        if (alpha <= 0) continue;
        ++needed;
        A += (1 - A) * alpha;
        if (A >= ert) break;
      }
    }
  });
  guard.rethrow();
  total.needed = needed;
  total.lattice = lattice;
  return total;
}

}  // namespace tcvol::bench
