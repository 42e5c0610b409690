#pragma once
// The clip region (docs/rendering-model.md section 8, "Clipping"): a crop box and up to six
// planes; a sample is kept when it is inside all of them. Clipping never moves a sample: the
// lattice stays that of the whole volume, and the region only removes samples from it.
//
// The crop box is axis-aligned in world coordinates (the grid-centred frame of the camera and
// the traversal) and given as fractions of the box of voxel centres [-h, h] per axis: fraction
// f is the plane x_a = -h_a + f * 2 h_a. A box keeps lo <= x < hi on each axis (lo inclusive,
// hi exclusive), except that hi = 1 keeps the far face too. So two boxes that meet at X
// (lo..X and X..hi, the same X on both) keep every sample of the lattice exactly once: the
// membership test of a face is one formula of the ray, the lattice and X (keptSamples).
// A plane keeps the points p with dot(normal, p) + d >= 0 (normal: unit length, world
// coordinates; d in world units, mm, from the volume's centre).
#include <array>

#include <glm/vec3.hpp>

namespace tcvol {

struct ClipPlane {
  glm::dvec3 normal{0, 0, 1};
  double d = 0;
  bool operator==(const ClipPlane&) const = default;
};

struct ClipRegion {
  static constexpr int kMaxPlanes = 6;
  glm::dvec3 lo{0, 0, 0}, hi{1, 1, 1};  // crop box, fractions of the box of voxel centres
  int planeCount = 0;                   // planes[0 .. planeCount) are active
  std::array<ClipPlane, kMaxPlanes> planes{};

  bool cropsNothing() const { return lo == glm::dvec3(0) && hi == glm::dvec3(1); }
  bool clipsNothing() const { return cropsNothing() && planeCount == 0; }
  // Every point is a sample position of world coordinates; h: the box of voxel centres.
  bool contains(const glm::dvec3& p, const glm::dvec3& h) const;
  // Equal crop boxes and equal active planes (inactive slots do not count).
  bool operator==(const ClipRegion& o) const;
};

// A range of sample indices n, first..last inclusive; empty when last < first.
struct SampleSpan {
  long first = 0, last = -1;
  bool empty() const { return last < first; }
};

// The samples of `span` that the region keeps, for the ray o + t w and the lattice
// t = t0 + n delta (delta > 0): an interval, the region being convex. h: the box of voxel
// centres (Grid::halfExtent). Each face and plane decides from A + n B >= 0 with A, B the
// face's affine function at t0 and per step, so that a sample is on the same side of a face
// for every region sharing that face.
SampleSpan keptSamples(const ClipRegion& r, const glm::dvec3& h, const glm::dvec3& o, const glm::dvec3& w, double t0,
                       double delta, SampleSpan span);

// Checks a region (fractions in [0, 1], lo < hi, 0..6 planes of finite unit normals and
// finite d); throws Error naming `what` otherwise.
void validateClipRegion(const ClipRegion& r, const char* what);
// The unit normal of (nx, ny, nz); a vector of length 1 to 1e-12 is kept as it is, so that
// a normal read back from a file stays the same bits. Throws Error for a zero or non-finite one.
glm::dvec3 unitNormal(const glm::dvec3& n);

}  // namespace tcvol
