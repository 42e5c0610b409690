#pragma once
// The reference renderer (docs/rendering-model.md section 6): double precision, trilinear,
// exact post-classification, step L0 / 16 unless set, no early termination, no skipping, no
// adaptive sampling, every pixel's ray on its own. Slow on purpose: the ground truth.
#include <vector>

#include "renderer/camera.h"
#include "renderer/frame_stats.h"
#include "renderer/image.h"
#include "renderer/settings.h"
#include "renderer/transfer_function.h"
#include "renderer/volume.h"

namespace tcvol {

class ReferenceRenderer {
 public:
  explicit ReferenceRenderer(const Volume& vol);  // keeps the normalised field in double
  // Uses s.effectiveStep() (mode Reference: 1/16 by default), s.shading, s.background,
  // s.clip, s.threads; ignores s.ert and every acceleration.
  FrameStats render(const Settings& s, const Camera& cam, const TransferFunction& tf, Image& out);

 private:
  int n_[3];
  glm::dvec3 spacing_;
  std::vector<double> v_;
  std::vector<double> grad_;  // built on the first shaded frame
};

}  // namespace tcvol
