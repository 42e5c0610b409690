#pragma once
// The normalised scalar field the fast renderers sample: v in [0, 1] as float at every
// voxel, plus its world placement. Made from a Volume (level 0) or by the LOD filter.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "renderer/volume.h"

namespace tcvol {

struct Grid {
  int nx = 0, ny = 0, nz = 0;
  glm::dvec3 spacing{1, 1, 1};
  std::vector<float> v;  // x fastest
  // The L0 that TF opacities refer to (docs/rendering-model.md section 2): an LOD level keeps the original
  // volume's min spacing here, since its own voxels are larger. 0: this grid's min spacing.
  double opacityLength = 0;

  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) + static_cast<std::size_t>(nx) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(ny) * k);
  }
  float at(int i, int j, int k) const { return v[index(i, j, k)]; }
  std::size_t voxelCount() const { return v.size(); }
  // Cells are the (nx-1)(ny-1)(nz-1) boxes between voxel centres.
  int cx() const { return nx > 1 ? nx - 1 : 0; }
  int cy() const { return ny > 1 ? ny - 1 : 0; }
  int cz() const { return nz > 1 ? nz - 1 : 0; }
  std::size_t cellCount() const { return static_cast<std::size_t>(cx()) * cy() * cz(); }
  // World position of voxel (0,0,0); the grid is centred on the origin.
  glm::dvec3 origin() const { return {-(nx - 1) * 0.5 * spacing.x, -(ny - 1) * 0.5 * spacing.y, -(nz - 1) * 0.5 * spacing.z}; }
  glm::dvec3 halfExtent() const { return -origin(); }
};

// The normalised field of a volume (NaN and Inf become 0), computed in parallel.
Grid normalisedGrid(const Volume& vol);

// Gradient of v by central differences at voxel centres (one-sided on the border),
// divided by the spacing: docs/rendering-model.md section 3. Stored xyz interleaved.
std::vector<float> gradientField(const Grid& g);
// The value and its gradient interleaved, (v, gx, gy, gz) per voxel: what a shaded sample
// interpolates, in one 16-byte load per corner.
std::vector<float> valueGradientField(const Grid& g);

}  // namespace tcvol
