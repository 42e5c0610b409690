#pragma once
// Order statistics of a sample (frame times): one definition for the whole project, the
// quantile with linear interpolation between order statistics (docs/architecture.md,
// "Shared helpers").
#include <vector>

namespace tcvol {

// The q-quantile, q in [0, 1] (clamped): sorted values x_0..x_{n-1}, position q (n - 1),
// linear between the two order statistics around it. q = 0.5 is the median (the mean of
// the middle two for an even count). Throws Error on an empty sample.
double quantile(std::vector<double> values, double q);
inline double median(const std::vector<double>& v) { return quantile(v, 0.5); }

}  // namespace tcvol
