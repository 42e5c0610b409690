#pragma once
// Empty-space distances for skipping inside [Zn, Zf] (docs/renderer.md, "Empty space"): for
// every block of BoundaryCells::kBlockCells^3 cells, the Chebyshev distance in blocks to the
// nearest non-empty block, capped at kMax. A block with distance D has only empty blocks
// within distance D - 1, so a ray standing in it may step over every sample that cannot leave
// that cube of blocks (see castOptimal in traversal.cpp). One byte per block, 1/8 byte a cell.
#include <cstdint>
#include <vector>

#include "renderer/boundary_cells.h"

namespace tcvol {

struct EmptyDistance {
  static constexpr int kMax = 12;
  int bx = 0, by = 0, bz = 0;   // block dims
  std::vector<std::uint8_t> d;  // 0: non-empty block, D in 1..kMax: empty, nearest non-empty >= D away
  // From the blocks' non-empty flags.
  static EmptyDistance build(const BoundaryCells& cells);
  std::uint8_t at(int i, int j, int k) const {  // block coordinates
    return d[static_cast<std::size_t>(i) + static_cast<std::size_t>(bx) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(by) * k)];
  }
  std::size_t bytes() const { return d.capacity(); }
};

}  // namespace tcvol
