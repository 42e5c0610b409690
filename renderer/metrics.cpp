#include "renderer/metrics.h"

#include <cmath>
#include <limits>

#include "renderer/error.h"

namespace tcvol {

ImageError compareImages(const Image& a, const Image& b) {
  if (a.width != b.width || a.height != b.height) throw Error("cannot compare images of different sizes");
  double sum = 0, mx = 0;
  std::size_t nonFinite = 0;
  const std::size_t n = static_cast<std::size_t>(a.width) * a.height;
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      const float x = a.rgba[i * 4 + c], y = b.rgba[i * 4 + c];
      if (!std::isfinite(x) || !std::isfinite(y)) {
        ++nonFinite;
        continue;
      }
      double d = static_cast<double>(x) - y;
      sum += d * d;
      mx = std::max(mx, std::abs(d));
    }
  ImageError e;
  e.nonFinite = nonFinite;
  if (nonFinite > 0) {  // the worst figures, never a match (std::max and NaN would hide it)
    e.rmse = e.maxAbs = std::numeric_limits<double>::infinity();
    e.psnr = -std::numeric_limits<double>::infinity();
    return e;
  }
  e.rmse = n ? std::sqrt(sum / (3.0 * n)) : 0;
  e.psnr = e.rmse > 0 ? 20 * std::log10(1 / e.rmse) : std::numeric_limits<double>::infinity();
  e.maxAbs = mx;
  return e;
}

}  // namespace tcvol
