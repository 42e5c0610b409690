#pragma once
// Empty-space distances for skipping inside [Zn, Zf] (docs/renderer.md, "Empty space
// inside [Zn, Zf]"): for every cell, the
// Chebyshev distance in cells to the nearest non-empty cell, capped at kMax. A cell with
// distance D has only empty cells within distance D - 1, so a ray standing in it may step
// over every sample that cannot leave that cube (see castOptimal in traversal.cpp).
//
// Stored with the grid's voxel strides: the entry of voxel (i, j, k) is that of the cell whose
// lowest corner it is (entries on the last voxel of an axis are unused and 0), so the
// traversal finds a sample's cell with the index it already has for the voxel.
#include <cstdint>
#include <vector>

#include "renderer/boundary_cells.h"

namespace tcvol {

struct EmptyDistance {
  static constexpr int kMax = 12;
  int nx = 0, ny = 0, nz = 0;   // voxel dims
  std::vector<std::uint8_t> d;  // 0: non-empty cell, D in 1..kMax: empty, nearest non-empty >= D away
  // From the non-empty flags of the cells (cx x cy x cz = (nx - 1) x (ny - 1) x (nz - 1)).
  static EmptyDistance build(const BoundaryCells& cells, int nx, int ny, int nz);
  std::uint8_t at(int i, int j, int k) const {
    return d[static_cast<std::size_t>(i) + static_cast<std::size_t>(nx) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(ny) * k)];
  }
};

}  // namespace tcvol
