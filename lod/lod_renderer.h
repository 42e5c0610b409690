#pragma once
// Renders one frame at any level of the hierarchy: one FastRenderer per level (boundary
// cells rebuilt for every level when the TF changes), plus the two image-space knobs the
// controller uses: a coarser image (rendered at W/d x H/d, upscaled bilinearly) and a range
// of rows (the pieces of a progressive refinement).
#include <cstdint>
#include <memory>
#include <vector>

#include "lod/lod_hierarchy.h"
#include "renderer/fast_renderer.h"

namespace tcvol {

// What one frame renders. settings.level picks the level; its step is in units of that
// level's L0 (the world step grows with the level; opacities stay those of the original L0).
//
// A frame too slow for the budget can be cut into pieces (piece = true, downsample 1): each
// piece projects the part [projectBegin, projectEnd) of the boundary cells (fractions of
// their count) into the frame's depth buffers, which the renderer keeps between pieces, and
// then casts the rows [rowBegin, rowEnd) of the full image (none if rowEnd <= rowBegin),
// writing only those rows. The first piece has projectBegin 0; parts follow in order, and
// rows need the whole projection done. Pieces compose into exactly the uncut frame.
// The renderer keeps kPieceSlots frames in pieces apart (render's `slot`): a stereo viewer
// refines both eyes piece by piece, interleaved.
struct LodFrame {
  Settings settings;
  double downsample = 1;  // image sample distance in pixels, >= 1: the VTK knob
  bool piece = false;
  double projectBegin = 0, projectEnd = 0;
  int rowBegin = 0, rowEnd = 0;
  bool fullImage() const { return !piece; }
};

// What the controller needs to know of a level.
struct LevelInfo {
  int nx = 0, ny = 0, nz = 0;
  double spacingRatio = 1;          // to level 0
  double l0 = 1;                    // the level's min spacing (world units)
  double diagonal = 1;              // of the box spanned by the voxel centres (every level's)
  double l0Original = 1;            // level 0's min spacing
  std::uint64_t boundaryCells = 0;  // for the current TF (0 while not ready)
  // The level's grid and its structures for the current TF exist: it may be rendered. The
  // controller offers only ready levels (lod/preparation.h builds them in the background).
  bool ready = true;
};

class LodRenderer {
 public:
  // With the default TF's structures on every built level; or (Empty) with none: no level is
  // ready until a TF is set or structures are installed.
  enum Start { DefaultTf, Empty };
  explicit LodRenderer(std::shared_ptr<const LodHierarchy> lod, Start start = DefaultTf);

  const LodHierarchy& hierarchy() const { return *lod_; }
  int levelCount() const { return lod_->levelCount(); }
  // Builds the TF structures of every level whose grid is built, here; returns the ms it took.
  double setTransferFunction(const TransferFunction& tf);
  // For structures built elsewhere: a new TF is current (returns its version) and no level is
  // ready until install() gives it that version's structures.
  std::uint64_t newTransferFunction() { return ++tfVersion_; }
  std::uint64_t tfVersion() const { return tfVersion_; }
  // Uses `s` (built from the level's grid) for the level; ignored (false) when `version` is
  // not the current TF's.
  bool install(int level, std::shared_ptr<const TfStructures> s, std::uint64_t version);
  bool ready(int level) const;
  // The structures the level renders with (null before any was installed).
  std::shared_ptr<const TfStructures> structures(int level) const;
  std::vector<LevelInfo> levelInfo() const;

  // Renders `f` into `out` (resized to settings.width x height when it is not that size).
  // A piece writes only its rows and leaves the others as they were. FrameStats.ms covers the
  // whole call (upscaling included); FrameStats.level is the level; a piece's boundaryCells
  // are those it projected. Throws Error for a level out of range, a bad downsample, or a
  // piece out of order or of another frame. `slot` in [0, kPieceSlots) picks the frame in
  // pieces a piece belongs to (full frames ignore it). A level that is not ready() is an Error:
  // frames never wait for preparation.
  static constexpr int kPieceSlots = 2;
  FrameStats render(const LodFrame& f, Image& out, int slot = 0);

  // Bytes held: every level's voxel codes and brick ranges, each level's per-TF structures
  // (boundary cells, empty distances, TF table) and depth buffers, and the scratch images.
  std::size_t memoryBytes() const;
  // The same by structure: every level's renderer's bytes summed field by field, and the
  // scratch images and depth buffers of downsampled frames and pieces.
  FastRenderer::Memory levelMemory() const;
  std::size_t scratchBytes() const;

 private:
  // A frame being rendered in pieces: its settings, how much of its projection is done, and
  // its depth buffers.
  struct PieceState {
    Settings settings;
    bool started = false;
    double projected = 0;
    DepthBuffers depth;
  };
  FrameStats renderPiece(const LodFrame& f, const Camera& full, PieceState& p, Image& out);

  std::shared_ptr<const LodHierarchy> lod_;
  std::vector<std::unique_ptr<FastRenderer>> renderers_;  // null until the level has structures
  std::vector<std::uint64_t> levelVersion_;               // the TF version of each level's structures
  std::uint64_t tfVersion_ = 0;
  Image small_;  // the coarse image or the rows of a piece before they are placed
  PieceState pieces_[kPieceSlots];
  DepthBuffers rowDepth_;  // scratch: the depth buffers of a piece's rows
  DepthBuffers depth_;     // the depth buffers of whole frames, shared by every level
};

// The camera of the coarse image for `d` >= 1: ceil(W/d) x ceil(H/d) pixels, d times larger,
// with the same centre, so that full-image pixel coordinate X maps to X / d.
Camera downsampledCamera(const Camera& full, double d);
// The camera of rows [y0, y1) of `full`: the same rays as those rows of the full image.
Camera rowRangeCamera(const Camera& full, int y0, int y1);
// Bilinear upscale of `small` (rendered with downsampledCamera(., d)) to W x H.
void upscaleBilinear(const Image& small, double d, int width, int height, Image& out);

}  // namespace tcvol
