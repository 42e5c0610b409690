#pragma once
// The frame-time model of the time-critical controller (docs/lod.md):
//   ms = drift * (c0 + c1 * pixels + c2 * boundaryCells + c3 * samples + c4 * upscaledPixels)
// The coefficients are fitted online to every frame reported, by least squares with
// exponential forgetting and a ridge prior towards the last calibration (so that directions
// the recent frames do not excite stay put), clamped non-negative. `drift` is a fast moving
// average of actual / fitted, catching sudden changes (another process taking a core)
// before the fit has absorbed them.
#include <array>

namespace tcvol {

struct CostFeatures {
  double pixels = 0;          // rays considered: the width x height actually rendered
  double cells = 0;           // boundary cells projected
  double samples = 0;         // samples taken (predicted before the frame, counted after)
  double upscaledPixels = 0;  // output pixels of a bilinear upscale (0 without one)
};

struct CostModelOptions {
  double forgetting = 0.97;  // weight of the past per observation (half-life ~23 frames)
  double ridge = 0.3;        // weight of the prior, in observations' worth (per term, scaled)
  double driftRate = 0.35;   // moving-average weight of the newest actual / fitted ratio
};

class CostModel {
 public:
  static constexpr int kTerms = 5;
  using Coefficients = std::array<double, kTerms>;  // ms per unit of scaledFeatures()

  explicit CostModel(const CostModelOptions& opt = {});
  // A generic start (about 2 cores of a desktop CPU) until calibration.
  static Coefficients defaultCoefficients();

  // Predicted ms of a frame with these features.
  double predict(const CostFeatures& f) const;
  // The fitted part alone, without the drift factor.
  double predictFitted(const CostFeatures& f) const;
  // Adds a measured frame and refits.
  void observe(const CostFeatures& f, double ms);
  // Makes the current coefficients the prior and forgets the history (after calibration, or
  // when the thread count or shading changes the per-sample cost).
  void commitPrior();
  void reset(const Coefficients& prior);

  const Coefficients& coefficients() const { return theta_; }
  double drift() const { return drift_; }
  // Moving average of |actual / predicted - 1| over recent frames: the controller's margin.
  double relativeError() const { return relErr_; }
  int observations() const { return count_; }

  // The feature vector in the model's units: 1, Mpixels, 1e5 cells, 1e7 samples, Mpixels.
  static std::array<double, kTerms> scaledFeatures(const CostFeatures& f);

 private:
  void solve();
  CostModelOptions opt_;
  Coefficients prior_, theta_;
  std::array<double, kTerms> priorScale_{1, 0.01, 1, 0.1, 0.01};  // ~ typical scaled feature^2
  std::array<std::array<double, kTerms>, kTerms> xtx_{};
  std::array<double, kTerms> xty_{};
  double weight_ = 0;  // total weight of the history
  double drift_ = 1, relErr_ = 0.15;
  int count_ = 0;
};

}  // namespace tcvol
