#pragma once
// The normalised scalar field the fast renderers sample (docs/renderer.md, "Storage"): one
// compact code per voxel, 8-bit where the volume is 8-bit with its type's window (the codes
// are then the volume's own bytes, shared, not copied), 16-bit of the normalised value
// otherwise, v = code * scale. Gradients are not stored: the traversal computes the contract's
// central differences from the codes where a shaded sample is visible. Per brick of
// kBrickCells^3 cells the grid keeps the range of its codes, so the emptiness of a new TF is
// decided brick by brick and the fine pass runs only inside mixed bricks.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/vec3.hpp>

#include "renderer/volume.h"

namespace tcvol {

enum class VoxelCode : std::uint8_t { U8, U16 };

// Per-brick range of voxel codes: brick (bi, bj, bk) covers cells [8 bi, 8 bi + 8) on each
// axis (clipped to the grid), so the voxels [8 bi, 8 bi + 8] (inclusive).
struct BrickRanges {
  static constexpr int kBrickCells = 8;
  int bx = 0, by = 0, bz = 0;
  std::vector<std::uint16_t> lo, hi;  // codes
  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) + static_cast<std::size_t>(bx) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(by) * k);
  }
  std::size_t bytes() const { return (lo.capacity() + hi.capacity()) * sizeof(std::uint16_t); }
};

struct Grid {
  int nx = 0, ny = 0, nz = 0;
  glm::dvec3 spacing{1, 1, 1};
  // The L0 that TF opacities refer to (docs/rendering-model.md section 2): an LOD level keeps
  // the original volume's min spacing here, since its own voxels are larger. 0: this grid's.
  double opacityLength = 0;
  VoxelCode code = VoxelCode::U16;
  float scale = 1.f / 65535.f;  // v = code * scale
  BrickRanges bricks;           // valid after summarise()

  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) + static_cast<std::size_t>(nx) * (static_cast<std::size_t>(j) + static_cast<std::size_t>(ny) * k);
  }
  const std::uint8_t* u8() const { return static_cast<const std::uint8_t*>(data_); }
  const std::uint16_t* u16() const { return static_cast<const std::uint16_t*>(data_); }
  std::uint32_t codeAt(std::size_t idx) const { return code == VoxelCode::U8 ? u8()[idx] : u16()[idx]; }
  float value(std::size_t idx) const { return static_cast<float>(codeAt(idx)) * scale; }
  float at(int i, int j, int k) const { return value(index(i, j, k)); }
  std::uint32_t maxCode() const { return code == VoxelCode::U8 ? 255u : 65535u; }
  std::size_t voxelCount() const { return static_cast<std::size_t>(nx) * ny * nz; }
  std::size_t codeBytes() const { return code == VoxelCode::U8 ? 1 : 2; }
  // Bytes of the voxel codes (also when shared with the volume they came from).
  std::size_t voxelBytes() const { return voxelCount() * codeBytes(); }
  bool sharesVolumeBytes() const { return shared_; }
  bool empty() const { return data_ == nullptr || voxelCount() == 0; }

  // Cells are the (nx-1)(ny-1)(nz-1) boxes between voxel centres.
  int cx() const { return nx > 1 ? nx - 1 : 0; }
  int cy() const { return ny > 1 ? ny - 1 : 0; }
  int cz() const { return nz > 1 ? nz - 1 : 0; }
  std::size_t cellCount() const { return static_cast<std::size_t>(cx()) * cy() * cz(); }
  // A part of a larger grid (docs/parallel-ranks.md, "What each rank holds"): voxel (0,0,0) of
  // this grid is voxel `offset` of a whole grid of `whole` voxels, whose box, world frame and
  // sample lattice it keeps. whole {0,0,0}: this grid is the whole (offset 0).
  std::array<int, 3> offset{0, 0, 0}, whole{0, 0, 0};
  bool isPart() const { return whole[0] > 0; }
  std::array<int, 3> wholeDims() const { return isPart() ? whole : std::array<int, 3>{nx, ny, nz}; }
  // World position of the whole grid's voxel (0,0,0): the whole grid is centred on the origin.
  glm::dvec3 wholeOrigin() const {
    const auto w = wholeDims();
    return {-(w[0] - 1) * 0.5 * spacing.x, -(w[1] - 1) * 0.5 * spacing.y, -(w[2] - 1) * 0.5 * spacing.z};
  }
  // World position of this grid's voxel (0,0,0).
  glm::dvec3 origin() const {
    return isPart() ? wholeOrigin() + glm::dvec3(offset[0], offset[1], offset[2]) * spacing : wholeOrigin();
  }
  // Half the whole grid's box of voxel centres.
  glm::dvec3 halfExtent() const { return -wholeOrigin(); }

  // A writable grid of zeros (tests, the LOD filter). Dims are checked against memory.
  static Grid zeros(int nx, int ny, int nz, const glm::dvec3& spacing, VoxelCode code = VoxelCode::U16);
  // Writes the quantised code of v (clamped to [0, 1], rounded to nearest) into a grid made by
  // zeros(); call summarise() after the last write. Copies of a grid share its storage.
  void set(int i, int j, int k, float v) { set(index(i, j, k), v); }
  void set(std::size_t idx, float v) {
    setCode(idx, quantise(v));
    summarised_ = false;
  }
  void setCode(std::size_t idx, std::uint32_t c);  // thread-safe for distinct voxels; call summarise() after
  std::uint32_t quantise(float v) const;
  // (Re)computes the brick ranges from the codes (parallel). A renderer refuses a grid whose
  // codes were set() after its last summary.
  void summarise();
  bool summarised() const { return summarised_; }

  // Internal: the storage this grid owns or shares.
  const void* data_ = nullptr;
  std::shared_ptr<const void> owner_;
  void* writable_ = nullptr;  // non-null for grids made by zeros()
  bool shared_ = false;
  bool summarised_ = false;
};

// The normalised field of a volume (NaN and Inf become 0), summarised. u8 and u16 volumes with
// their type's window share the volume's bytes; every other volume is quantised to 16 bits
// of the normalised value (an error below 1 / 131070 per voxel).
Grid normalisedGrid(const Volume& vol);

// The contract's gradient at voxel (i, j, k): central differences of v, divided by 2 * spacing,
// one-sided (divided by the spacing) on the border voxels (docs/rendering-model.md section 3).
// The traversal inlines the same arithmetic; this is the reference for tests and tools.
glm::vec3 voxelGradient(const Grid& g, int i, int j, int k);

}  // namespace tcvol
