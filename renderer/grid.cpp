#include "renderer/grid.h"

namespace tcvol {

Grid normalisedGrid(const Volume& vol) {
  Grid g;
  g.nx = static_cast<int>(vol.nx());
  g.ny = static_cast<int>(vol.ny());
  g.nz = static_cast<int>(vol.nz());
  g.spacing = vol.spacing();
  const std::int64_t n = static_cast<std::int64_t>(vol.voxelCount());
  g.v.resize(static_cast<std::size_t>(n));
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) g.v[i] = static_cast<float>(vol.value(static_cast<std::size_t>(i)));
  return g;
}

std::vector<float> gradientField(const Grid& g) {
  std::vector<float> out(g.voxelCount() * 3);
  const int n[3] = {g.nx, g.ny, g.nz};
#pragma omp parallel for schedule(static)
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const int c[3] = {i, j, k};
        float* o = &out[g.index(i, j, k) * 3];
        for (int a = 0; a < 3; ++a) {
          if (n[a] < 2) { o[a] = 0; continue; }
          int lo[3] = {i, j, k}, hi[3] = {i, j, k};
          double denom = 2 * g.spacing[a];
          if (c[a] == 0) { hi[a] = 1; denom = g.spacing[a]; }
          else if (c[a] == n[a] - 1) { lo[a] = n[a] - 2; denom = g.spacing[a]; }
          else { lo[a] = c[a] - 1; hi[a] = c[a] + 1; }
          o[a] = static_cast<float>((static_cast<double>(g.at(hi[0], hi[1], hi[2])) - g.at(lo[0], lo[1], lo[2])) / denom);
        }
      }
  return out;
}

std::vector<float> valueGradientField(const Grid& g) {
  std::vector<float> grad = gradientField(g);
  std::vector<float> out(g.voxelCount() * 4);
  const std::int64_t n = static_cast<std::int64_t>(g.voxelCount());
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    out[i * 4] = g.v[i];
    for (int a = 0; a < 3; ++a) out[i * 4 + 1 + a] = grad[i * 3 + a];
  }
  return out;
}

}  // namespace tcvol
