#include "bench/orbit.h"

#include <algorithm>
#include <cmath>

#include "renderer/error.h"

namespace tcvol::bench {

std::vector<CameraParams> orbitViews(int count, double elevation) {
  if (count < 1) throw Error("an orbit needs at least one view");
  std::vector<CameraParams> views(static_cast<std::size_t>(count));
  CameraParams start;
  start.elevation = elevation;
  for (int i = 0; i < count; ++i) views[i] = orbitView(start, 360.0, i, count);
  return views;
}

std::vector<int> referenceViewIndices(int count, int refCount) {
  if (count < 1) throw Error("an orbit needs at least one view");
  refCount = std::clamp(refCount, 1, count);
  std::vector<int> idx;
  for (int r = 0; r < refCount; ++r) idx.push_back(static_cast<int>(static_cast<long>(r) * count / refCount));
  return idx;
}

}  // namespace tcvol::bench
