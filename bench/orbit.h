#pragma once
// The benchmark's camera orbit and the order statistics of its frame times.
#include <vector>

#include "renderer/camera.h"

namespace tcvol::bench {

// `count` views at azimuth 0, 360/count, 2*360/count, ... degrees, all at `elevation`.
std::vector<CameraParams> orbitViews(int count, double elevation);
// `refCount` view indices spread evenly over an orbit of `count` views, starting at view 0
// (count 36, refCount 6: 0, 6, 12, 18, 24, 30). refCount is clamped to [1, count].
std::vector<int> referenceViewIndices(int count, int refCount);

// The q-quantile (q in [0, 1]) with linear interpolation between order statistics
// (q = 0.5 is the median). Throws Error on an empty sample.
double quantile(std::vector<double> values, double q);
inline double median(const std::vector<double>& v) { return quantile(v, 0.5); }

}  // namespace tcvol::bench
