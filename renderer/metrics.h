#pragma once
// Error figures of docs/rendering-model.md section 7: linear RGB, all pixels and channels.
#include "renderer/image.h"

namespace tcvol {

struct ImageError {
  double rmse = 0;
  double psnr = 0;    // dB; +inf for identical images (reported as 999 in tables)
  double maxAbs = 0;  // largest channel difference
};

// Throws Error if the sizes differ.
ImageError compareImages(const Image& test, const Image& reference);

}  // namespace tcvol
