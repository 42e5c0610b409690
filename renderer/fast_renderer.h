#pragma once
// The boundary-cell ray caster for one grid (a volume or one LOD level): the grid's compact
// codes and brick ranges are all it keeps per voxel; boundary cells and empty-space distances
// are rebuilt from the brick ranges when the TF changes; then per frame: template, projection
// into Zn / Zf, traversal of the viable pixels (gradients computed where a shaded sample is
// visible, never stored).
// RenderMode::Brute runs the same sampling over every pixel and the whole box.
#include <memory>
#include <vector>

#include "renderer/boundary_cells.h"
#include "renderer/camera.h"
#include "renderer/empty_distance.h"
#include "renderer/frame_stats.h"
#include "renderer/grid.h"
#include "renderer/image.h"
#include "renderer/projection.h"
#include "renderer/settings.h"
#include "renderer/transfer_function.h"

namespace tcvol {

int resolveThreads(int requested);  // 0 -> every core

class FastRenderer {
 public:
  explicit FastRenderer(std::shared_ptr<const Grid> grid);

  const Grid& grid() const { return *grid_; }
  // Rebuilds the boundary cells (cheap: the per-cell ranges are kept). Returns its ms.
  double setTransferFunction(const TransferFunction& tf);
  const BoundaryCells& boundaryCells() const { return cells_; }
  const TransferFunction& transferFunction() const { return tf_; }

  // Renders with `cam` (made from the original volume's extent, which every level shares).
  // Uses s.mode (Fast or Brute), s.effectiveStep(), s.ert, s.shading, s.threads.
  FrameStats render(const Settings& s, const Camera& cam, Image& out);
  // The traversal half of render(), through caller-made depth buffers of cam's size (nullptr:
  // every pixel, brute force). For frames cut into pieces: project the boundary cells once
  // (in parts if need be: projectBoundaryCells accumulates by min / max), then traverse row
  // ranges with a camera of those rows and their rows of the depth buffers.
  FrameStats traverse(const Settings& s, const Camera& cam, const DepthBuffers* depth, Image& out);
  // The depth buffers of the last fast frame (tests and the bench read them).
  const DepthBuffers& depth() const { return depth_; }

  // Bytes held, by structure (docs/renderer.md, "Memory"): the voxel codes (shared with the
  // volume where the grid aliases it), brick ranges, boundary cells, empty distances, the TF
  // table and the depth buffers.
  struct Memory {
    std::size_t voxels = 0, bricks = 0, boundaryCells = 0, emptyDistance = 0, tfTable = 0, depthBuffers = 0;
    bool voxelsShared = false;
    std::size_t total() const { return voxels + bricks + boundaryCells + emptyDistance + tfTable + depthBuffers; }
  };
  Memory memory() const;

 private:
  std::shared_ptr<const Grid> grid_;
  TransferFunction tf_;
  OpacityBins bins_;
  BoundaryCells cells_;
  EmptyDistance empty_;  // for skipping inside [Zn, Zf]
  TfTable table_;
  DepthBuffers depth_;
};

}  // namespace tcvol
