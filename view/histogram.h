#pragma once
// The histogram of a volume's normalised values, drawn under the transfer-function editor.
#include <vector>

#include "renderer/grid.h"

namespace tcvol {

// Counts of v in `bins` equal bins over [0, 1] (v = 1 falls in the last bin; values
// outside [0, 1] are clamped). Throws Error for bins < 1.
std::vector<double> valueHistogram(const std::vector<float>& v, int bins);
// The same over a grid's voxels, read through its codes.
std::vector<double> valueHistogram(const Grid& g, int bins);

}  // namespace tcvol
