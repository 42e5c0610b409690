#pragma once
// The levels of detail of one rank's part (docs/parallel-ranks.md, "Levels of detail on
// ranks"): which voxels of each whole level a rank holds, and which voxels of level 0 it
// must read to build them. A part's level L is a part (renderer/grid.h) of the whole volume's
// level L: the same dims, lattice and voxel values, so a rank's level-L samples are the
// single process's level-L samples in its cells.
#include <array>

#include "lod/lod_hierarchy.h"

namespace tcvol {

// Voxels [lo, hi) on each axis of a whole level.
struct LodPartBox {
  LevelDims lo{0, 0, 0}, hi{0, 0, 0};
  bool empty() const { return lo[0] >= hi[0] || lo[1] >= hi[1] || lo[2] >= hi[2]; }
};

// The voxels of level `level` (whole dims) a rank holds for its level-0 cells: the level's
// cells that the part's crop box (the fractions cells.lo / cells, cells.hi / cells of the box,
// the same on every level) touches, widened by 2 voxels on each side as on level 0
// (parallel/kd_split.h, partVoxels), the low end rounded down to even (a grid part's offset).
// For level 0 itself it is partVoxels' box.
LodPartBox lodPartVoxels(const LevelDims& level0, const LevelDims& level, const LodPartCells& cells);

// The voxels of level 0 a rank reads to build every level of its part (levels from
// lodLevelDims(level0, opt.scale, opt.maxLevels)): level 0's own lodPartVoxels and, for
// every coarser level, every source voxel the low-pass taps of its lodPartVoxels reach
// (sigma * truncation level-0 voxels beyond the level's voxels, clamped at the border); the
// low end even.
LodPartBox lodPartSource(const LevelDims& level0, const LodOptions& opt, const LodPartCells& cells);

}  // namespace tcvol
