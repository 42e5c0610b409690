#pragma once
// Boundary cells: a cell is non-empty when the TF opacity is > 0 somewhere in the value range
// of its 8 corners; it is a boundary cell when it is non-empty and one of its 26 neighbours is
// empty or outside the grid. A ray's first and last non-empty cell are always boundary cells,
// so projecting them alone yields covering [Zn, Zf] intervals (docs/renderer.md).
//
// Built from the grid's brick ranges (docs/renderer.md, "Storage"): a brick whose code range
// has no opacity is empty, one whose whole range is opaque is full; only bricks that are mixed,
// or full next to a brick that is not, look at their cells' corners.
#include <cstdint>
#include <vector>

#include "renderer/grid.h"
#include "renderer/transfer_function.h"

namespace tcvol {

// A run of `count` boundary cells (i0 .. i0 + count - 1, j, k) along x: 8 bytes (grids have
// at most kMaxCells cells per axis; the fast renderer refuses larger ones).
struct CellRun {
  std::uint16_t i0, j, k, count;
};
constexpr int kMaxCells = 65535;

struct BoundaryCells {
  // Empty-space skipping works on blocks of kBlockCells^3 cells: a block is non-empty when
  // any of its cells is.
  static constexpr int kBlockCells = 2;
  std::vector<CellRun> runs;
  std::uint64_t cellCount = 0;      // boundary cells
  std::uint64_t nonEmptyCount = 0;  // non-empty cells
  int bx = 0, by = 0, bz = 0;       // blocks per axis
  std::vector<std::uint8_t> blockNonEmpty;
  std::size_t blockIndex(int i, int j, int k) const {
    return static_cast<std::size_t>(i) + static_cast<std::size_t>(bx) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(by) * k);
  }
  std::size_t bytes() const { return runs.capacity() * sizeof(CellRun) + blockNonEmpty.capacity(); }
  static BoundaryCells build(const Grid& g, const OpacityBins& bins);
};

}  // namespace tcvol
