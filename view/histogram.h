#pragma once
// The histogram of a volume's normalised values, drawn under the transfer-function editor.
#include <vector>

namespace tcvol {

// Counts of v in `bins` equal bins over [0, 1] (v = 1 falls in the last bin; values
// outside [0, 1] are clamped). Throws Error for bins < 1.
std::vector<double> valueHistogram(const std::vector<float>& v, int bins);

}  // namespace tcvol
