#pragma once
// The contract's gradient (docs/rendering-model.md section 3): central differences of v at voxel
// centres divided by 2 * spacing, one-sided (divided by the spacing) on the border voxels;
// xyz interleaved, for the reference renderer (double). The fast path computes the same
// differences from the voxel codes where a shaded sample is visible (renderer/traversal.cpp).
#include <cstddef>
#include <vector>

#include <glm/vec3.hpp>

namespace tcvol {

template <class T>
std::vector<T> centralDifferences(const std::vector<T>& v, const int n[3], const glm::dvec3& spacing) {
  std::vector<T> out(v.size() * 3);
  const std::size_t sy = static_cast<std::size_t>(n[0]), sz = sy * static_cast<std::size_t>(n[1]);
  const std::size_t stride[3] = {1, sy, sz};
#pragma omp parallel for schedule(static)
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const int c[3] = {i, j, k};
        const std::size_t idx = i + sy * j + sz * k;
        for (int a = 0; a < 3; ++a) {
          T g = 0;
          if (n[a] >= 2) {
            std::size_t lo = idx, hi = idx;
            double denom = spacing[a];
            if (c[a] == 0) hi = idx + stride[a];
            else if (c[a] == n[a] - 1) lo = idx - stride[a];
            else {
              lo = idx - stride[a];
              hi = idx + stride[a];
              denom = 2 * spacing[a];
            }
            g = static_cast<T>((static_cast<double>(v[hi]) - static_cast<double>(v[lo])) / denom);
          }
          out[idx * 3 + a] = g;
        }
      }
  return out;
}

}  // namespace tcvol
