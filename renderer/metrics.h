#pragma once
// Error figures of docs/rendering-model.md section 7: linear RGB, all pixels and channels.
#include <cstddef>

#include "renderer/image.h"

namespace tcvol {

struct ImageError {
  double rmse = 0;
  double psnr = 0;    // dB; +inf for identical images (reported as 999 in tables)
  double maxAbs = 0;  // largest channel difference
  std::size_t nonFinite = 0;  // NaN / Inf channels in either image
};

// Throws Error if the sizes differ. A NaN or Inf channel in either image gives the worst
// figures (rmse and maxAbs +inf, psnr -inf) and counts in nonFinite: never a match.
ImageError compareImages(const Image& test, const Image& reference);

}  // namespace tcvol
