#include "view/histogram.h"

#include <algorithm>

#include "renderer/error.h"

namespace tcvol {

std::vector<double> valueHistogram(const std::vector<float>& v, int bins) {
  if (bins < 1) throw Error("a histogram needs at least one bin");
  std::vector<double> h(bins, 0.0);
  for (float x : v) {
    const int b = static_cast<int>(std::clamp(x, 0.f, 1.f) * bins);
    h[std::min(b, bins - 1)] += 1;
  }
  return h;
}

}  // namespace tcvol
