#include "io/volume_info.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <vector>

namespace tcvol {
namespace {

// Nearest-rank percentile position (0-based) among n sorted values.
std::size_t rankIndex(double percent, std::size_t n) {
  auto r = static_cast<std::size_t>(std::ceil(percent / 100.0 * static_cast<double>(n)));
  return std::min(n - 1, r == 0 ? 0 : r - 1);
}

// Percentiles of integer-valued voxels by counting (exact, O(n), little memory).
void integerPercentiles(const Volume& vol, VolumeSummary& s) {
  const std::int64_t lo = vol.type() == VoxelType::I16 ? -32768 : 0;
  const std::int64_t span = vol.type() == VoxelType::U8 ? 256 : 65536;
  std::vector<std::size_t> counts(static_cast<std::size_t>(span), 0);
  for (std::size_t i = 0; i < vol.voxelCount(); ++i)
    ++counts[static_cast<std::size_t>(static_cast<std::int64_t>(vol.raw(i)) - lo)];
  const std::size_t n = vol.voxelCount();
  const std::size_t want[3] = {rankIndex(1, n), rankIndex(50, n), rankIndex(99, n)};
  double* out[3] = {&s.p1, &s.p50, &s.p99};
  std::size_t seen = 0;
  int next = 0;
  for (std::int64_t v = 0; v < span && next < 3; ++v) {
    seen += counts[static_cast<std::size_t>(v)];
    while (next < 3 && seen > want[next]) *out[next++] = static_cast<double>(v + lo);
  }
}

void floatPercentiles(const Volume& vol, VolumeSummary& s) {
  std::vector<float> finite;
  finite.reserve(s.finiteCount);
  for (std::size_t i = 0; i < vol.voxelCount(); ++i) {
    double r = vol.raw(i);
    if (std::isfinite(r)) finite.push_back(static_cast<float>(r));
  }
  const std::size_t n = finite.size();
  auto at = [&](double p) {
    auto it = finite.begin() + static_cast<std::ptrdiff_t>(rankIndex(p, n));
    std::nth_element(finite.begin(), it, finite.end());
    return static_cast<double>(*it);
  };
  s.p1 = at(1);
  s.p50 = at(50);
  s.p99 = at(99);
}

std::string num(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

}  // namespace

VolumeSummary summarizeVolume(const Volume& vol) {
  VolumeSummary s;
  s.dims = vol.dims();
  s.type = vol.type();
  s.spacing = vol.spacing();
  s.extent = vol.halfExtent() * 2.0;
  s.dataMin = vol.dataMin();
  s.dataMax = vol.dataMax();
  s.windowLo = vol.windowLo();
  s.windowHi = vol.windowHi();
  for (std::size_t i = 0; i < vol.voxelCount(); ++i) {
    double r = vol.raw(i);
    if (!std::isfinite(r)) { ++s.nonFiniteCount; continue; }
    ++s.finiteCount;
    int bin = static_cast<int>(std::floor(vol.value(i) * VolumeSummary::kBins));
    ++s.histogram[static_cast<std::size_t>(std::clamp(bin, 0, VolumeSummary::kBins - 1))];
  }
  if (s.finiteCount == 0) {
    s.p1 = s.p50 = s.p99 = std::numeric_limits<double>::quiet_NaN();
  } else if (vol.type() == VoxelType::F32) {
    floatPercentiles(vol, s);
  } else {
    integerPercentiles(vol, s);
  }
  return s;
}

std::string describeVolume(const Volume& vol, const std::string& source) {
  const VolumeSummary s = summarizeVolume(vol);
  std::ostringstream o;
  const double mib = static_cast<double>(vol.byteCount()) / (1 << 20);
  o << "source:      " << source << "\n";
  o << "dims:        " << s.dims[0] << " x " << s.dims[1] << " x " << s.dims[2] << "  ("
    << vol.voxelCount() << " voxels, " << num(mib) << " MiB)\n";
  o << "type:        " << voxelTypeName(s.type) << "\n";
  o << "spacing:     " << num(s.spacing.x) << ", " << num(s.spacing.y) << ", " << num(s.spacing.z)
    << "\n";
  o << "extent:      " << num(s.extent.x) << " x " << num(s.extent.y) << " x " << num(s.extent.z)
    << "  (box of the voxel centres, world units, centred on the origin)\n";
  const Placement& pl = vol.placement();
  if (pl.space == PatientSpace::None) {
    o << "placement:   none in the file (axis-aligned grid, origin 0)\n";
  } else {
    o << "placement:   " << patientSpaceName(pl.space)
      << (pl.space == PatientSpace::Unlabeled ? " (the file names no anatomical convention)" : "")
      << "  (voxel (i,j,k) at origin + directions * spacing * (i,j,k); not used by the renderer)\n";
    o << "  origin:    " << num(pl.origin.x) << ", " << num(pl.origin.y) << ", " << num(pl.origin.z) << "\n";
    const char* axis[3] = {"  i axis:    ", "  j axis:    ", "  k axis:    "};
    for (int c = 0; c < 3; ++c)
      o << axis[c] << num(pl.direction[c].x) << ", " << num(pl.direction[c].y) << ", " << num(pl.direction[c].z) << "\n";
  }
  o << "value range: " << num(s.dataMin) << " .. " << num(s.dataMax) << "  (finite data)\n";
  o << "window:      " << num(s.windowLo) << " .. " << num(s.windowHi) << "\n";
  o << "non-finite:  " << s.nonFiniteCount;
  if (s.nonFiniteCount) o << "  (NaN/Inf voxels, rendered as value 0)";
  o << "\n";
  o << "percentiles: p1 " << num(s.p1) << ", p50 " << num(s.p50) << ", p99 " << num(s.p99)
    << "  (raw values)\n";
  o << "histogram of the normalised value (" << VolumeSummary::kBins << " bins):\n";
  const std::size_t peak = *std::max_element(s.histogram.begin(), s.histogram.end());
  constexpr int kBar = 40;
  for (int b = 0; b < VolumeSummary::kBins; ++b) {
    const std::size_t c = s.histogram[static_cast<std::size_t>(b)];
    int len = peak ? static_cast<int>(std::lround(static_cast<double>(c) * kBar / static_cast<double>(peak))) : 0;
    if (c > 0 && len == 0) len = 1;
    char line[96];
    std::snprintf(line, sizeof line, "  [%.4f, %.4f%c %12zu  ", b / 16.0, (b + 1) / 16.0,
                  b == VolumeSummary::kBins - 1 ? ']' : ')', c);
    o << line << std::string(static_cast<std::size_t>(len), '#') << "\n";
  }
  return o.str();
}

}  // namespace tcvol
