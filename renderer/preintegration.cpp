#include "renderer/preintegration.h"

#include <cmath>
#include <algorithm>
#include <string>

#include "renderer/error.h"

namespace tcvol {

void PreintegrationTable::build(const TransferFunction& tf, double ratio, int n) {
  constexpr int M = TfTable::kBins;
  if (n < 1 || M % n != 0) throw Error("internal: a pre-integration table size must divide " + std::to_string(M));
  const int sub = M / n;  // TF table entries per pre-integration bin
  // The TF at the 4096 table entries (what the post-classified path interpolates), its
  // extinction per L0 and the running integrals (trapezoids over the entries).
  std::vector<double> col(static_cast<std::size_t>(M + 1) * 3), alpha(M + 1), T(M + 1, 0.0), K(static_cast<std::size_t>(M + 1) * 3, 0.0);
  std::vector<int> opaqueBefore(M + 2, 0), nextOpaque(M + 2, M + 1), prevOpaque(M + 1, -1);
  std::vector<double> tau(M + 1);
  for (int e = 0; e <= M; ++e) {
    const auto c = tf.eval(static_cast<double>(e) / M);
    for (int k = 0; k < 3; ++k) col[e * 3 + k] = c[k];
    alpha[e] = c[3];
    // Opaque entries (a = 1: infinite extinction) are handled apart; 0 in the sums.
    tau[e] = c[3] >= 1 ? 0.0 : -std::log1p(-c[3]);
    opaqueBefore[e + 1] = opaqueBefore[e] + (c[3] >= 1 ? 1 : 0);
    prevOpaque[e] = c[3] >= 1 ? e : (e > 0 ? prevOpaque[e - 1] : -1);
  }
  for (int e = M; e >= 0; --e) nextOpaque[e] = alpha[e] >= 1 ? e : nextOpaque[e + 1];
  for (int e = 0; e < M; ++e) {
    T[e + 1] = T[e] + 0.5 * (tau[e] + tau[e + 1]) / M;
    for (int k = 0; k < 3; ++k)
      K[(e + 1) * 3 + k] = K[e * 3 + k] + 0.5 * (tau[e] * col[e * 3 + k] + tau[e + 1] * col[(e + 1) * 3 + k]) / M;
  }
  size = n;
  stepRatio = ratio;
  tfPoints = tf.points();
  rgba.assign(static_cast<std::size_t>(n + 1) * (n + 1) * 4, 0.f);
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j <= n; ++j) {
      float* out = rgba.data() + (static_cast<std::size_t>(i) * (n + 1) + j) * 4;
      const int ef = i * sub, eb = j * sub;  // front and back entries
      const int lo = std::min(ef, eb), hi = std::max(ef, eb);
      double a, c[3];
      if (lo == hi) {
        // The diagonal: the post-classified sample, opacity-corrected like TfTable.
        a = correctOpacity(alpha[lo], ratio);
        for (int k = 0; k < 3; ++k) c[k] = col[lo * 3 + k];
      } else if (opaqueBefore[hi + 1] - opaqueBefore[lo] > 0) {
        // The segment meets an opaque value: opaque, coloured by the first one met.
        const int at = ef < eb ? nextOpaque[lo] : prevOpaque[hi];
        a = 1;
        for (int k = 0; k < 3; ++k) c[k] = col[at * 3 + k];
      } else {
        const double dT = T[hi] - T[lo];
        const double dv = static_cast<double>(hi - lo) / M;
        a = dT > 0 ? -std::expm1(-ratio * dT / dv) : 0.0;
        for (int k = 0; k < 3; ++k) c[k] = dT > 0 ? (K[hi * 3 + k] - K[lo * 3 + k]) / dT : 0.0;
      }
      for (int k = 0; k < 3; ++k) out[k] = static_cast<float>(a * c[k]);
      out[3] = static_cast<float>(a);
    }
  }
}

bool PreintegrationTable::ensure(const TransferFunction& tf, double ratio, int n) {
  if (size == n && stepRatio == ratio && tfPoints == tf.points() && !rgba.empty()) return false;
  build(tf, ratio, n);
  return true;
}

}  // namespace tcvol
