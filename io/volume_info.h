#pragma once
// What `tcvol info` prints about a volume: geometry, value range, window, histogram.
#include <array>
#include <cstddef>
#include <string>

#include <glm/vec3.hpp>

#include "renderer/volume.h"

namespace tcvol {

struct VolumeSummary {
  static constexpr int kBins = 16;
  Dims dims{};
  VoxelType type = VoxelType::U8;
  glm::dvec3 spacing{1, 1, 1};
  glm::dvec3 extent{0, 0, 0};  // size of the box spanned by the voxel centres, (n - 1) * s
  double dataMin = 0, dataMax = 0;    // finite raw min/max
  double windowLo = 0, windowHi = 1;  // the volume's window
  std::size_t finiteCount = 0, nonFiniteCount = 0;
  // Finite voxels by normalised value v in [0, 1]: bin min(15, floor(16 v)).
  std::array<std::size_t, kBins> histogram{};
  // Raw-value percentiles of the finite voxels (nearest rank); NaN when there are none.
  double p1 = 0, p50 = 0, p99 = 0;
};

// Needs the volume's statistics to be up to date (updateStatistics()).
VolumeSummary summarizeVolume(const Volume& vol);
// A multi-line, human-readable description; `source` names where the volume came from.
std::string describeVolume(const Volume& vol, const std::string& source);

}  // namespace tcvol
