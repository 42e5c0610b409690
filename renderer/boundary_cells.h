#pragma once
// Boundary cells (docs/renderer.md, "Boundary cells"): a cell is non-empty when the TF opacity is > 0 somewhere in the
// value range of its 8 corners; it is a boundary cell when it is non-empty and one of its
// 26 neighbours is empty or outside the grid. A ray's first and last non-empty cell are
// always boundary cells, so projecting them alone yields covering [Zn, Zf] intervals.
#include <cstdint>
#include <vector>

#include "renderer/grid.h"
#include "renderer/transfer_function.h"

namespace tcvol {

// Per-cell value range as TF-table entry indices, rounded outward; built once per grid.
struct CellRanges {
  int cx = 0, cy = 0, cz = 0;
  std::vector<std::uint16_t> lo, hi;
  static CellRanges build(const Grid& g);
  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) + static_cast<std::size_t>(cx) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(cy) * k);
  }
};

// A run of `count` boundary cells (i0 .. i0 + count - 1, j, k) along x.
struct CellRun {
  std::int32_t i0, j, k, count;
};

struct BoundaryCells {
  std::vector<CellRun> runs;
  std::uint64_t cellCount = 0;      // boundary cells
  std::uint64_t nonEmptyCount = 0;  // non-empty cells
  std::vector<std::uint8_t> nonEmpty;  // one flag a cell (kept for empty-space skipping)
  static BoundaryCells build(const CellRanges& ranges, const OpacityBins& bins);
};

}  // namespace tcvol
