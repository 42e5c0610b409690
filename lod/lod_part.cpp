#include "lod/lod_part.h"

#include <algorithm>
#include <cmath>

namespace tcvol {

namespace {

int evenDown(int v) { return v - (v & 1); }

}  // namespace

LodPartBox lodPartVoxels(const LevelDims& level0, const LevelDims& level, const LodPartCells& cells) {
  LodPartBox b;
  for (int a = 0; a < 3; ++a) {
    const int n0 = level0[a], n = level[a];
    if (n <= 1 || n0 <= 1) {  // an axis of one voxel
      b.hi[a] = n;
      continue;
    }
    // The part's faces in the level's cells: cell c of level 0 lies at c / r of them.
    const double r = static_cast<double>(n0 - 1) / (n - 1);
    const int lo = n == n0 ? cells.lo[a] : static_cast<int>(std::floor(cells.lo[a] / r));
    const int hi = n == n0 ? cells.hi[a] : static_cast<int>(std::ceil(cells.hi[a] / r));
    b.lo[a] = evenDown(std::max(0, lo - 2));
    b.hi[a] = std::min(n, hi + 3);
  }
  return b;
}

LodPartBox lodPartSource(const LevelDims& level0, const LodOptions& opt, const LodPartCells& cells) {
  LodPartBox src = lodPartVoxels(level0, level0, cells);
  const std::vector<LevelDims> levels = lodLevelDims(level0, opt.scale, opt.maxLevels);
  for (std::size_t l = 1; l < levels.size(); ++l) {
    const LodPartBox out = lodPartVoxels(level0, levels[l], cells);
    for (int a = 0; a < 3; ++a) {
      const int from = level0[a], to = levels[l][a];
      if (from == to) {  // the axis keeps its voxels: no filter (lod_hierarchy.cpp, makeTaps)
        src.lo[a] = std::min(src.lo[a], out.lo[a]);
        src.hi[a] = std::max(src.hi[a], out.hi[a]);
        continue;
      }
      // The taps of output o: ceil(x - radius) .. floor(x + radius) at x = o * ratio, clamped.
      const double ratio = static_cast<double>(from - 1) / (to - 1);
      const double radius = lodSigma(from, to, opt.sigmaFactor) * opt.truncation;
      const int first = static_cast<int>(std::ceil(out.lo[a] * ratio - radius));
      const int last = static_cast<int>(std::floor((out.hi[a] - 1) * ratio + radius));
      src.lo[a] = std::min(src.lo[a], std::clamp(first, 0, from - 1));
      src.hi[a] = std::max(src.hi[a], std::clamp(last, 0, from - 1) + 1);
    }
  }
  for (int a = 0; a < 3; ++a) src.lo[a] = evenDown(src.lo[a]);
  return src;
}

}  // namespace tcvol
