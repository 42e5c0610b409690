#include "bench/orbit.h"

#include <algorithm>
#include <cmath>

#include "renderer/error.h"

namespace tcvol::bench {

std::vector<CameraParams> orbitViews(int count, double elevation) {
  if (count < 1) throw Error("an orbit needs at least one view");
  std::vector<CameraParams> views(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    views[i].azimuth = 360.0 * i / count;
    views[i].elevation = elevation;
  }
  return views;
}

std::vector<int> referenceViewIndices(int count, int refCount) {
  if (count < 1) throw Error("an orbit needs at least one view");
  refCount = std::clamp(refCount, 1, count);
  std::vector<int> idx;
  for (int r = 0; r < refCount; ++r) idx.push_back(static_cast<int>(static_cast<long>(r) * count / refCount));
  return idx;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) throw Error("quantile of an empty sample");
  std::sort(v.begin(), v.end());
  q = std::clamp(q, 0.0, 1.0);
  const double pos = q * static_cast<double>(v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

}  // namespace tcvol::bench
