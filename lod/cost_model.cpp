#include "lod/cost_model.h"

#include <algorithm>
#include <cmath>

namespace tcvol {

CostModel::CostModel(const CostModelOptions& opt) : opt_(opt) { reset(defaultCoefficients()); }

CostModel::Coefficients CostModel::defaultCoefficients() {
  // ms: per frame, per Mpixel, per 1e5 boundary cells, per 1e7 samples, per upscaled Mpixel.
  return {0.3, 8.0, 15.0, 120.0, 4.0};
}

std::array<double, CostModel::kTerms> CostModel::scaledFeatures(const CostFeatures& f) {
  return {1.0, f.pixels * 1e-6, f.cells * 1e-5, f.samples * 1e-7, f.upscaledPixels * 1e-6};
}

double CostModel::predictFitted(const CostFeatures& f) const {
  auto x = scaledFeatures(f);
  double y = 0;
  for (int k = 0; k < kTerms; ++k) y += theta_[k] * x[k];
  return y;
}

double CostModel::predict(const CostFeatures& f) const { return drift_ * predictFitted(f); }

void CostModel::reset(const Coefficients& prior) {
  prior_ = prior;
  theta_ = prior;
  for (auto& row : xtx_) row.fill(0);
  xty_.fill(0);
  weight_ = 0;
  drift_ = 1;
  count_ = 0;
}

void CostModel::commitPrior() {
  // The prior's weight per term: the mean square of that term over the history being
  // committed (the calibration's spread), so that recent frames which hardly excite a term
  // (coarse frames with few samples) cannot move its coefficient far from the prior.
  std::array<double, kTerms> scale;
  for (int k = 0; k < kTerms; ++k) scale[k] = std::max(weight_ > 0 ? xtx_[k][k] / weight_ : priorScale_[k], 1e-6);
  const double e = relErr_;
  reset(theta_);
  priorScale_ = scale;
  relErr_ = e;
}

void CostModel::observe(const CostFeatures& f, double ms) {
  if (!(ms >= 0) || !std::isfinite(ms)) return;
  const double before = predict(f);
  if (before > 0) relErr_ += 0.1 * (std::min(std::abs(ms / before - 1), 2.0) - relErr_);
  const auto x = scaledFeatures(f);
  for (int a = 0; a < kTerms; ++a) {
    for (int b = 0; b < kTerms; ++b) xtx_[a][b] = opt_.forgetting * xtx_[a][b] + x[a] * x[b];
    xty_[a] = opt_.forgetting * xty_[a] + x[a] * ms;
  }
  weight_ = opt_.forgetting * weight_ + 1;
  ++count_;
  solve();
  const double fitted = predictFitted(f);
  if (fitted > 1e-9) {
    const double r = std::clamp(ms / fitted, 0.5, 2.0);  // one outlier frame moves it little
    drift_ = std::clamp(drift_ + opt_.driftRate * (r - drift_), 0.2, 5.0);
  }
}

// Ridge least squares towards the prior, with the coefficients that come out negative held
// at zero (a small active-set loop: at most kTerms rounds).
void CostModel::solve() {
  bool free[kTerms];
  std::fill(free, free + kTerms, true);
  Coefficients sol = prior_;
  // The prior's weight per term scales with that term's mean square over the history, so
  // that `ridge` is in observations' worth whatever the feature's units.
  double ridge[kTerms];
  for (int k = 0; k < kTerms; ++k) ridge[k] = opt_.ridge * priorScale_[k];
  for (int round = 0; round < kTerms; ++round) {
    double m[kTerms][kTerms + 1];
    int idx[kTerms], n = 0;
    for (int a = 0; a < kTerms; ++a)
      if (free[a]) idx[n++] = a;
    for (int r = 0; r < n; ++r) {
      const int a = idx[r];
      const double rhs = xty_[a] + ridge[a] * prior_[a];  // held coefficients are zero: no term
      for (int c = 0; c < n; ++c) m[r][c] = xtx_[a][idx[c]] + (r == c ? ridge[a] : 0.0);
      m[r][n] = rhs;
    }
    // Gaussian elimination with partial pivoting (the matrix is SPD thanks to the ridge).
    for (int c = 0; c < n; ++c) {
      int p = c;
      for (int r = c + 1; r < n; ++r)
        if (std::abs(m[r][c]) > std::abs(m[p][c])) p = r;
      for (int k = 0; k <= n; ++k) std::swap(m[c][k], m[p][k]);
      const double d = m[c][c];
      if (std::abs(d) < 1e-15) continue;
      for (int r = 0; r < n; ++r) {
        if (r == c) continue;
        const double q = m[r][c] / d;
        for (int k = c; k <= n; ++k) m[r][k] -= q * m[c][k];
      }
    }
    bool anyNegative = false;
    for (int r = 0; r < n; ++r) {
      const double v = std::abs(m[r][r]) < 1e-15 ? prior_[idx[r]] : m[r][n] / m[r][r];
      sol[idx[r]] = v;
      if (v < 0) {
        free[idx[r]] = false;
        anyNegative = true;
      }
    }
    for (int a = 0; a < kTerms; ++a)
      if (!free[a]) sol[a] = 0;
    if (!anyNegative) break;
  }
  theta_ = sol;
}

}  // namespace tcvol
