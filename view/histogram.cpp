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

std::vector<double> valueHistogram(const Grid& g, int bins) {
  if (bins < 1) throw Error("a histogram needs at least one bin");
  // Count codes first (at most 65536 of them), then map each code's value to its bin.
  std::vector<double> codes(static_cast<std::size_t>(g.maxCode()) + 1, 0.0);
  const std::size_t n = g.voxelCount();
  for (std::size_t i = 0; i < n; ++i) codes[g.codeAt(i)] += 1;
  std::vector<double> h(bins, 0.0);
  for (std::size_t c = 0; c < codes.size(); ++c) {
    if (codes[c] == 0) continue;
    const float x = static_cast<float>(c) * g.scale;
    const int b = static_cast<int>(std::clamp(x, 0.f, 1.f) * bins);
    h[std::min(b, bins - 1)] += codes[c];
  }
  return h;
}

}  // namespace tcvol
