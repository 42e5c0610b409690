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
#include "renderer/preintegration.h"
#include "renderer/projection.h"
#include "renderer/settings.h"
#include "renderer/transfer_function.h"

namespace tcvol {

int resolveThreads(int requested);  // 0 -> every core

// What a TF needs of one grid, beyond the grid itself: its opacity bins, boundary cells and
// empty-space distances. Immutable once built, so one thread may build it (in the background)
// while another renders with the previous one, and renderers of one grid may share it.
struct TfStructures {
  TransferFunction tf;
  OpacityBins bins;
  BoundaryCells cells;
  EmptyDistance empty;
  double buildMs = 0;
  // Builds them from the grid's brick ranges (parallel, OpenMP, on the calling thread's team).
  static std::shared_ptr<const TfStructures> build(const Grid& g, const TransferFunction& tf);
};

class FastRenderer {
 public:
  // With the structures of the default TF (built here), or of the given ones.
  explicit FastRenderer(std::shared_ptr<const Grid> grid);
  FastRenderer(std::shared_ptr<const Grid> grid, std::shared_ptr<const TfStructures> tf);

  const Grid& grid() const { return *grid_; }
  std::shared_ptr<const Grid> gridPtr() const { return grid_; }
  // Builds the TF's structures on this thread and uses them. Returns its ms.
  double setTransferFunction(const TransferFunction& tf);
  // Uses structures built elsewhere (TfStructures::build of this renderer's grid).
  void install(std::shared_ptr<const TfStructures> tf);
  const std::shared_ptr<const TfStructures>& structures() const { return tfs_; }
  const BoundaryCells& boundaryCells() const { return tfs_->cells; }
  const TransferFunction& transferFunction() const { return tfs_->tf; }

  // Renders with `cam` (made from the original volume's extent, which every level shares).
  // Uses s.mode (Fast or Brute), s.effectiveStep(), s.ert, s.shading, s.threads.
  FrameStats render(const Settings& s, const Camera& cam, Image& out);
  // The same with the caller's depth buffers (the LOD renderer's levels share one pair, so
  // that their memory follows the image once, not once per level).
  FrameStats render(const Settings& s, const Camera& cam, Image& out, DepthBuffers& depth);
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
  std::shared_ptr<const TfStructures> tfs_;  // boundary cells, and empty distances for skipping inside [Zn, Zf]
  TfTable table_;                            // of tfs_->tf at the last frame's step
  PreintegrationTable preTable_;             // of tfs_->tf at the last pre-integrated frame's step
  DepthBuffers depth_;
};

}  // namespace tcvol
