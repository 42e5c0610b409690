#pragma once
// Pre-integrated classification (docs/renderer.md, "Pre-integrated classification"): for a
// segment of length d along which the value goes linearly from sf (front) to sb (back), the
// opacity and the premultiplied colour of the whole segment, integrated with the extinction
// model of docs/rendering-model.md section 2 (a per L0: extinction -ln(1 - a) per L0), tabulated
// on an (N + 1) x (N + 1) grid of (sf, sb) and interpolated bilinearly between.
//
// Construction: running integrals over the TF's 4096-entry table (renderer/transfer_function.h)
// of the extinction tau(v) and of tau(v) c(v). For sf != sb the segment's optical depth is
// r * (T(sb) - T(sf)) / (sb - sf) (r = d / L0), its opacity 1 - exp(-depth), its colour the
// extinction-weighted mean colour times that opacity (the order of emission inside the segment
// is neglected: exact on the diagonal and as d -> 0). For sf == sb this is the ordinary
// post-classified, opacity-corrected sample: alpha = 1 - (1 - a)^r, colour alpha c. A segment
// that meets a value of opacity 1 is opaque, with the colour of the first such value it meets.
#include <vector>

#include "renderer/transfer_function.h"

namespace tcvol {

struct PreintegrationTable {
  static constexpr int kDefaultSize = 256;  // N: nodes at v = i / N (N divides TfTable::kBins)

  int size = 0;            // N; 0: not built
  double stepRatio = 0;    // r = d / L0 it was built for
  std::vector<TfPoint> tfPoints;  // the control points of the TF it was built from
  // (N + 1)^2 entries of {alpha r, alpha g, alpha b, alpha}, row sf, column sb:
  // entry (i, j) at ((i * (N + 1)) + j) * 4.
  std::vector<float> rgba;

  void build(const TransferFunction& tf, double stepRatio, int size = kDefaultSize);
  // Builds only when the TF, the step or the size differ from what it holds; true if it built.
  bool ensure(const TransferFunction& tf, double stepRatio, int size = kDefaultSize);
  const float* entry(int i, int j) const { return rgba.data() + (static_cast<std::size_t>(i) * (size + 1) + j) * 4; }
  std::size_t bytes() const { return rgba.capacity() * sizeof(float); }
};

}  // namespace tcvol
