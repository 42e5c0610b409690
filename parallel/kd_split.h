#pragma once
// The k-d split of a volume over ranks (docs/parallel-ranks.md): recursive bisection of the
// grid's cells along the brick grid (renderer/grid.h, BrickRanges::kBrickCells), each half
// getting a share of the cells proportional to its count of ranks, and the visibility order
// of the parts for a view direction. Pure geometry: no MPI here, so it is tested on its own.
#include <array>
#include <vector>

#include <glm/vec3.hpp>

namespace tcvol {

// Cells [lo, hi) of the whole grid on each axis (cell c lies between voxels c and c + 1).
// A part may be empty (lo == hi on an axis) when there are more ranks than bricks to split.
struct KdPart {
  std::array<int, 3> lo{0, 0, 0}, hi{0, 0, 0};
  bool empty() const { return lo[0] >= hi[0] || lo[1] >= hi[1] || lo[2] >= hi[2]; }
  long long cellCount() const {
    return empty() ? 0 : static_cast<long long>(hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
  }
  bool operator==(const KdPart&) const = default;
};

struct KdSplit {
  // node 0 is the root; a leaf has rank >= 0, an inner node splits `axis` at cell `plane`:
  // child[0] holds cells below the plane, child[1] those at or above it.
  struct Node {
    int axis = -1, plane = 0;
    int child[2] = {-1, -1};
    int rank = -1;
  };
  std::vector<Node> nodes;
  std::vector<KdPart> parts;  // by rank
  std::array<int, 3> cells{0, 0, 0};
};

// Splits cells[0] x cells[1] x cells[2] over `ranks` (>= 1): each node's longest axis (ties to
// the slowest-varying, z, so parts are contiguous slabs of a file where they can be), at the
// brick boundary nearest the proportional position; an axis without a brick boundary inside
// the node is not split, and a node with none on any axis gives its second half no cells.
KdSplit splitCells(const std::array<int, 3>& cells, int ranks, int brickCells);

// The voxels a rank holds for its part (docs/parallel-ranks.md, "What each rank holds"):
// [lo, hi) on each axis, the part's voxels lo .. hi widened by 2 on each side within the
// grid of `voxels` (trilinear samples in cells [lo, hi) read voxels lo .. hi, their central-
// difference gradients one more on each side, and the optimal lattice's layer samples around
// a sample up to one cell further across). With parts split at brick boundaries (multiples of
// the brick size, even) lo is even, as a grid part's offset must be (renderer/grid.h). An
// empty part holds no voxel (lo == hi == 0).
struct PartVoxels {
  std::array<int, 3> lo{0, 0, 0}, hi{0, 0, 0};
};
PartVoxels partVoxels(const KdPart& part, const std::array<int, 3>& voxels);

// The ranks front to back for rays along w (a parallel projection: one order for the whole
// image, docs/parallel-ranks.md "Visibility order"): at each split the half the rays enter
// first comes first (low cells first when w points to +axis). w[axis] == 0: rays run parallel
// to the plane and never cross it, so either order is exact; low first.
std::vector<int> visibilityOrder(const KdSplit& split, const glm::dvec3& w);

}  // namespace tcvol
