#pragma once
// The benchmark's camera orbit (renderer/camera.h orbitView) and its reference views.
#include <vector>

#include "renderer/camera.h"
#include "renderer/quantile.h"  // quantile, median of the frame times

namespace tcvol::bench {

// `count` views at azimuth 0, 360/count, 2*360/count, ... degrees, all at `elevation`.
std::vector<CameraParams> orbitViews(int count, double elevation);
// `refCount` view indices spread evenly over an orbit of `count` views, starting at view 0
// (count 36, refCount 6: 0, 6, 12, 18, 24, 30). refCount is clamped to [1, count].
std::vector<int> referenceViewIndices(int count, int refCount);

}  // namespace tcvol::bench
