#include "renderer/grid.h"

#include "renderer/gradient.h"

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
  const int n[3] = {g.nx, g.ny, g.nz};
  return centralDifferences(g.v, n, g.spacing);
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
