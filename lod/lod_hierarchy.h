#pragma once
// The level-of-detail hierarchy (docs/lod.md). Level 0 is the normalised field of
// the volume; level L has about scale^L as many voxels per axis (not limited to powers of
// two) and is made from the ORIGINAL field, never from level L-1, so errors do not add up:
// a separable Gaussian low-pass whose width follows the level's voxel spacing, evaluated at
// the level's voxel centres. Every level spans the same world box (the voxel centres of the
// corners coincide), so one camera serves all levels; the spacing grows as s (n-1) / (n'-1).
#include <array>
#include <atomic>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "renderer/grid.h"
#include "renderer/volume.h"

namespace tcvol {

using LevelDims = std::array<int, 3>;

struct LodOptions {
  double scale = 0.8;        // per-axis resolution ratio between neighbouring levels, (0, 1)
  int maxLevels = 16;        // including level 0
  double sigmaFactor = 0.5;  // Gaussian sigma = sigmaFactor * sqrt(r^2 - 1), see lodSigma
  double truncation = 3;     // the kernel is cut at +- truncation * sigma (weights renormalised)
};

// Dims of every level, level 0 first. Level L has round(n * scale^L) voxels on each axis of
// n >= 2 voxels (axes of one voxel stay one); a level whose dims equal the previous level's
// is skipped; the list stops before any axis of >= 2 voxels would drop below 2, or at
// maxLevels. Throws Error for a scale outside (0, 1) or maxLevels < 1.
std::vector<LevelDims> lodLevelDims(const LevelDims& dims, double scale, int maxLevels);

// The Gaussian sigma, in voxels of `from`, used to make an axis of `to` voxels from one of
// `from` voxels: sigmaFactor * sqrt(r^2 - 1) with r = (from - 1) / (to - 1) the spacing
// ratio, so that the level's total blur is sigmaFactor * r (level 0 counting as sigmaFactor);
// 0 (no filtering) when the axis keeps its size. docs/lod.md has the measurements behind it.
double lodSigma(int from, int to, double sigmaFactor);

// One level: `src` low-passed and resampled at `dims` (same world box, clamp-to-edge at the
// border, weights normalised so that a constant stays exactly constant). Parallel (OpenMP).
// `peakBytes`, if given, receives the most bytes of temporary buffers alive at once.
Grid filterResample(const Grid& src, const LevelDims& dims, double sigmaFactor, double truncation = 3,
                    std::size_t* peakBytes = nullptr);

// The voxels [outLo, outHi) of that level (a part of it, renderer/grid.h, with offset outLo
// and whole `dims`), from `src`, which may itself be a part of level 0 (its offset and whole
// dims give where its voxels lie): each voxel is exactly the one filterResample gives the
// whole level (the same taps and weights); throws Error when a tap lies outside src's voxels.
Grid filterResampleBox(const Grid& src, const LevelDims& dims, const LevelDims& outLo, const LevelDims& outHi,
                       double sigmaFactor, double truncation = 3, std::size_t* peakBytes = nullptr);

// The cells [lo, hi) of level 0 that one rank renders (lod/lod_part.h): its levels are parts.
struct LodPartCells {
  LevelDims lo{0, 0, 0}, hi{0, 0, 0};
};

class LodHierarchy {
 public:
  // fraction of the build done (by voxels written), levels built so far, level count.
  using Progress = std::function<void(double fraction, int levelsDone, int levelCount)>;

  // Builds every level from `level0` (which it keeps and shares). Throws Error on bad options.
  LodHierarchy(std::shared_ptr<const Grid> level0, const LodOptions& opt = {}, const Progress& progress = {});
  static LodHierarchy fromVolume(const Volume& vol, const LodOptions& opt = {}, const Progress& progress = {});
  // The levels of one rank's part (docs/parallel-ranks.md, "Levels of detail on ranks"):
  // level0 is a part of the whole level 0 (renderer/grid.h) holding at least the voxels
  // lodPartSource() names for `cells`; level L is the part lodPartVoxels() names of the whole
  // level L (the whole volume's level dims, lattice and values), every level built here.
  static LodHierarchy forPart(std::shared_ptr<const Grid> level0, const LodPartCells& cells, const LodOptions& opt = {});
  // Level 0 only: the other levels' dims and spacings are known, their grids are made later by
  // buildLevel (the background preparation, lod/preparation.h).
  static std::shared_ptr<LodHierarchy> deferred(std::shared_ptr<const Grid> level0, const LodOptions& opt = {});
  LodHierarchy(LodHierarchy&&) = default;

  int levelCount() const { return static_cast<int>(dims_.size()); }
  // Whether the level's grid exists. Safe to call from any thread while another builds levels.
  bool built(int level) const { return built_[static_cast<std::size_t>(level)].load(std::memory_order_acquire); }
  // Makes the level's grid (no-op when built). One thread at a time may build; other threads
  // may meanwhile read the levels that built() says exist.
  void buildLevel(int level);
  // Throw Error for a level not built yet.
  const Grid& grid(int level) const { return *gridPtr(level); }
  std::shared_ptr<const Grid> gridPtr(int level) const;
  const LodOptions& options() const { return opt_; }
  const LevelDims& dims(int level) const { return dims_.at(static_cast<std::size_t>(level)); }
  const glm::dvec3& spacing(int level) const { return spacing_.at(static_cast<std::size_t>(level)); }
  // Largest per-axis spacing ratio of a level to level 0 (1 for level 0).
  double spacingRatio(int level) const;
  // The box spanned by the voxel centres: the same for every level.
  glm::dvec3 halfExtent() const { return levels_[0]->halfExtent(); }

  // Bytes of the levels' voxel codes and brick ranges: all levels built, and levels >= 1 only
  // (what the hierarchy adds; level 0 may share the volume's own bytes).
  std::size_t gridBytes() const;
  std::size_t addedGridBytes() const { return gridBytes() - levels_[0]->voxelBytes() - levels_[0]->bricks.bytes(); }
  // The most bytes held at once during the build: level 0, the levels built so far and the
  // filter's temporary buffers (accounted from buffer sizes, not measured from the OS).
  std::size_t buildPeakBytes() const { return buildPeakBytes_; }
  double buildMs() const { return buildMs_; }

 private:
  LodHierarchy(std::shared_ptr<const Grid> level0, const LodOptions& opt, bool deferred);
  LodOptions opt_;
  std::optional<LodPartCells> part_;  // a rank's part: its levels are parts of the whole levels
  std::vector<LevelDims> dims_;
  std::vector<glm::dvec3> spacing_;
  std::vector<std::shared_ptr<const Grid>> levels_;  // null until built
  std::unique_ptr<std::atomic<bool>[]> built_;
  std::size_t buildPeakBytes_ = 0;
  double buildMs_ = 0;
};

}  // namespace tcvol
