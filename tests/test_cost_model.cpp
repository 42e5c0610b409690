// The frame-time model: fits a known linear cost, adapts when the cost changes, stays
// non-negative on data that would pull a coefficient below zero.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "lod/cost_model.h"

using namespace tcvol;

namespace {

CostFeatures randomFeatures(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0, 1);
  CostFeatures f;
  f.pixels = 2e4 + 2.4e5 * u(rng);
  f.cells = 1e3 + 5e5 * u(rng);
  f.samples = 1e5 + 4e6 * u(rng);
  f.upscaledPixels = u(rng) < 0.5 ? 262144 : 0;
  return f;
}

double trueCost(const CostFeatures& f, double scale = 1) {
  return scale * (0.4 + 12 * f.pixels * 1e-6 + 9 * f.cells * 1e-5 + 300 * f.samples * 1e-7 + 2 * f.upscaledPixels * 1e-6);
}

TEST(CostModel, FitsALinearCost) {
  std::mt19937 rng(1);
  CostModelOptions weakPrior;  // the default prior is generic: let the data speak
  weakPrior.ridge = 0.05;
  CostModel m(weakPrior);
  for (int i = 0; i < 80; ++i) {
    CostFeatures f = randomFeatures(rng);
    m.observe(f, trueCost(f));
  }
  for (int i = 0; i < 20; ++i) {
    CostFeatures f = randomFeatures(rng);
    EXPECT_NEAR(m.predict(f) / trueCost(f), 1.0, 0.03);
  }
  EXPECT_LT(m.relativeError(), 0.05);
  EXPECT_NEAR(m.coefficients()[3], 300, 15);
}

TEST(CostModel, AdaptsWithinAFewFramesWhenTheCostDoubles) {
  std::mt19937 rng(2);
  CostModel m;
  for (int i = 0; i < 60; ++i) {
    CostFeatures f = randomFeatures(rng);
    m.observe(f, trueCost(f));
  }
  CostFeatures probe = randomFeatures(rng);
  for (int i = 0; i < 6; ++i) {
    CostFeatures f = randomFeatures(rng);
    m.observe(f, trueCost(f, 2));
  }
  EXPECT_NEAR(m.predict(probe) / trueCost(probe, 2), 1.0, 0.15);
  for (int i = 0; i < 60; ++i) {
    CostFeatures f = randomFeatures(rng);
    m.observe(f, trueCost(f, 2));
  }
  EXPECT_NEAR(m.predict(probe) / trueCost(probe, 2), 1.0, 0.05);
  EXPECT_NEAR(m.drift(), 1.0, 0.1);  // the fit has absorbed the change
}

TEST(CostModel, CoefficientsStayNonNegative) {
  CostModel m;
  // Time falls as samples rise: an unconstrained fit would give samples a negative cost.
  for (int i = 0; i < 40; ++i) {
    CostFeatures f;
    f.pixels = 262144;
    f.cells = 1e5;
    f.samples = 1e5 * (i % 10 + 1);
    m.observe(f, 20 - f.samples * 1e-5);
  }
  for (double c : m.coefficients()) EXPECT_GE(c, 0);
  CostFeatures f;
  f.samples = 5e5;
  f.pixels = 262144;
  f.cells = 1e5;
  EXPECT_GT(m.predict(f), 0);
}

TEST(CostModel, PriorHoldsWhereTheDataSaysNothing) {
  CostModel m;
  const auto prior = m.coefficients();
  // Only ever the same frame: one equation, five unknowns.
  CostFeatures f;
  f.pixels = 262144;
  f.cells = 2e5;
  f.samples = 2e6;
  for (int i = 0; i < 50; ++i) m.observe(f, 50);
  EXPECT_NEAR(m.predict(f), 50, 1);
  // The per-pixel and upscale coefficients are not identifiable: they stay near the prior.
  EXPECT_NEAR(m.coefficients()[4], prior[4], 0.5 * prior[4]);
  m.commitPrior();
  EXPECT_NEAR(m.predict(f), 50, 1);
  EXPECT_EQ(m.observations(), 0);
}

}  // namespace
