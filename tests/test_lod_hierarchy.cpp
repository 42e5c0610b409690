// The LOD hierarchy: level sizes, the low-pass filter (normalisation, damping above each
// level's Nyquist rate), the world extent, tiny and thin volumes, progress and memory.
#include <omp.h>

#include <cmath>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "lod/lod_hierarchy.h"
#include "renderer/error.h"

using namespace tcvol;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::shared_ptr<Grid> makeGrid(int nx, int ny, int nz, glm::dvec3 spacing = {1, 1, 1}) {
  return std::make_shared<Grid>(Grid::zeros(nx, ny, nz, spacing));
}

std::vector<float> values(const Grid& g) {
  std::vector<float> v(g.voxelCount());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = g.value(i);
  return v;
}

TEST(LodLevelDims, ShrinkByTheScaleUntilTwoVoxels) {
  auto d = lodLevelDims({181, 217, 181}, 0.8, 100);
  ASSERT_GE(d.size(), 10u);
  EXPECT_EQ(d[0], (LevelDims{181, 217, 181}));
  EXPECT_EQ(d[1], (LevelDims{145, 174, 145}));  // round(0.8 n), not a power of two
  for (std::size_t l = 1; l < d.size(); ++l) {
    for (int a = 0; a < 3; ++a) {
      EXPECT_LE(d[l][a], d[l - 1][a]);
      EXPECT_GE(d[l][a], 2);
    }
    EXPECT_NE(d[l], d[l - 1]);
  }
  // It stops at the last level before an axis would drop below 2 voxels, not at the cap.
  EXPECT_EQ(std::min({d.back()[0], d.back()[1], d.back()[2]}), 2);
  EXPECT_EQ(lodLevelDims({181, 217, 181}, 0.8, 1000).size(), d.size());
  EXPECT_EQ(lodLevelDims({181, 217, 181}, 0.8, 4).size(), 4u);
  EXPECT_EQ(lodLevelDims({181, 217, 181}, 0.5, 100)[1], (LevelDims{91, 109, 91}));
}

TEST(LodLevelDims, TinyAndThinVolumes) {
  EXPECT_EQ(lodLevelDims({2, 2, 2}, 0.8, 16).size(), 1u);
  EXPECT_EQ(lodLevelDims({1, 1, 1}, 0.8, 16).size(), 1u);
  auto three = lodLevelDims({3, 3, 3}, 0.8, 16);
  ASSERT_EQ(three.size(), 2u);
  EXPECT_EQ(three[1], (LevelDims{2, 2, 2}));
  auto thin = lodLevelDims({64, 48, 1}, 0.8, 100);
  ASSERT_GT(thin.size(), 5u);
  for (auto& d : thin) EXPECT_EQ(d[2], 1);  // an axis of one voxel stays one
  EXPECT_EQ(thin.back()[2], 1);
}

TEST(LodLevelDims, BadOptionsAreErrors) {
  EXPECT_THROW(lodLevelDims({10, 10, 10}, 1.0, 16), Error);
  EXPECT_THROW(lodLevelDims({10, 10, 10}, 0.0, 16), Error);
  EXPECT_THROW(lodLevelDims({10, 10, 10}, 0.8, 0), Error);
  EXPECT_THROW(lodLevelDims({0, 10, 10}, 0.8, 4), Error);
  EXPECT_THROW(LodHierarchy(std::make_shared<Grid>()), Error);
}

TEST(LodFilter, ConstantStaysConstant) {
  auto g = makeGrid(37, 22, 9, {1, 2, 0.5});
  for (std::size_t i = 0; i < g->voxelCount(); ++i) g->set(i, 0.37f);
  g->summarise();
  const float c = g->value(0);  // 0.37 as a 16-bit code
  LodHierarchy h(g);
  ASSERT_GT(h.levelCount(), 3);
  for (int l = 1; l < h.levelCount(); ++l) {
    const Grid& q = h.grid(l);
    float worst = 0;
    for (float v : values(q)) worst = std::max(worst, std::abs(v - c));
    EXPECT_LT(worst, 2e-6f) << "level " << l;
  }
}

TEST(LodFilter, ExtentIsPreservedAndOpacityLengthKept) {
  auto g = makeGrid(37, 22, 9, {1, 2, 0.5});
  LodHierarchy h(g);
  const glm::dvec3 e0 = g->halfExtent();
  for (int l = 0; l < h.levelCount(); ++l) {
    const Grid& q = h.grid(l);
    const glm::dvec3 e = q.halfExtent();
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(e[a], e0[a], 1e-12 * e0[a]) << "level " << l << " axis " << a;
    if (l > 0) {
      EXPECT_EQ(q.opacityLength, 0.5) << "level " << l;  // level 0's min spacing
    }
  }
  EXPECT_DOUBLE_EQ(h.spacingRatio(0), 1.0);
  EXPECT_GT(h.spacingRatio(h.levelCount() - 1), 3.0);
}

TEST(LodFilter, ValuesStayInTheInputRange) {
  auto g = makeGrid(23, 17, 11);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.2f, 0.7f);
  for (std::size_t i = 0; i < g->voxelCount(); ++i) g->set(i, u(rng));
  g->summarise();
  LodHierarchy h(g);
  for (int l = 1; l < h.levelCount(); ++l)
    for (float v : values(h.grid(l))) {
      EXPECT_GE(v, 0.2f - 1e-6f);
      EXPECT_LE(v, 0.7f + 1e-6f);
    }
}

// A sine along x above a level's Nyquist rate (1 / (2 r) cycles per original voxel) cannot be
// represented on that level: the filter must damp it rather than alias it to a lower
// frequency at full amplitude (point resampling keeps it at ~1). Bounds: <= 0.45 of the
// amplitude for spacing ratios r >= 1.5 and <= 0.3 for r >= 2. Level 1 (r = 1.25, sigma 0.375 voxel) filters lightly on purpose: the
// measured PSNR of whole images favours it (docs/lod.md). Below the rate the pattern passes.
TEST(LodFilter, HighFrequenciesAreDampedLowOnesPass) {
  const int n = 161;
  auto make = [&](double f) {  // one row along x: only x is resampled
    auto g = makeGrid(n, 1, 1);
    for (int i = 0; i < n; ++i) g->set(static_cast<std::size_t>(i), static_cast<float>(0.5 + 0.4 * std::sin(2 * kPi * f * i)));
    g->summarise();
    return g;
  };
  // Away from the ends, where clamp-to-edge repeats the end voxel (not an aliasing effect).
  auto amplitude = [&](const Grid& q) {
    const double r = (n - 1.0) / (q.nx - 1), margin = 3 * lodSigma(n, q.nx, 0.5) + 1;
    double a = 0;
    for (int i = 0; i < q.nx; ++i)
      if (i * r >= margin && i * r <= n - 1 - margin) a = std::max(a, std::abs(q.value(static_cast<std::size_t>(i)) - 0.5));
    return a / 0.4;
  };
  int checked = 0;
  for (double f : {0.3, 0.38, 0.45}) {
    LodHierarchy h(make(f), LodOptions{});
    for (int l = 1; l < h.levelCount(); ++l) {
      const double r = h.spacingRatio(l);
      EXPECT_DOUBLE_EQ(r, (n - 1.0) / (h.grid(l).nx - 1));
      if (f <= 1 / (2 * r) || r < 1.5) continue;  // representable on this level, or level 1
      const double a = amplitude(h.grid(l));
      EXPECT_LE(a, 0.45) << "f " << f << " level " << l << " r " << r;
      if (r >= 2) {
        EXPECT_LE(a, 0.3) << "f " << f << " level " << l << " r " << r;
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 15);
  // Well below every coarse level's Nyquist rate the pattern survives.
  LodHierarchy h(make(0.02), LodOptions{});
  for (int l = 1; l < h.levelCount() && h.spacingRatio(l) <= 4; ++l)
    EXPECT_GE(amplitude(h.grid(l)), 0.85) << "level " << l;
}

TEST(LodHierarchy, TinyAndThinVolumesBuild) {
  LodHierarchy two(makeGrid(2, 2, 2));
  EXPECT_EQ(two.levelCount(), 1);
  auto thin = makeGrid(40, 30, 1);
  for (std::size_t i = 0; i < thin->voxelCount(); ++i) thin->set(i, static_cast<float>(i % 7) / 7);
  thin->summarise();
  LodHierarchy t(thin);
  ASSERT_GT(t.levelCount(), 5);
  for (int l = 0; l < t.levelCount(); ++l) {
    EXPECT_EQ(t.grid(l).nz, 1);
    EXPECT_EQ(t.grid(l).voxelCount(), static_cast<std::size_t>(t.grid(l).nx) * t.grid(l).ny);
    for (float v : values(t.grid(l))) EXPECT_TRUE(std::isfinite(v));
  }
  LodHierarchy odd(makeGrid(5, 3, 2));
  EXPECT_GE(odd.levelCount(), 1);
  LodHierarchy single(makeGrid(1, 1, 1));
  EXPECT_EQ(single.levelCount(), 1);
}

TEST(LodHierarchy, ProgressIsMonotoneAndEndsAtOne) {
  std::vector<double> fractions;
  int lastDone = 0, total = 0;
  LodHierarchy h(makeGrid(30, 30, 30), LodOptions{}, [&](double f, int done, int count) {
    fractions.push_back(f);
    EXPECT_EQ(done, lastDone + 1);
    lastDone = done;
    total = count;
  });
  ASSERT_EQ(static_cast<int>(fractions.size()), h.levelCount());
  EXPECT_EQ(total, h.levelCount());
  for (std::size_t i = 1; i < fractions.size(); ++i) EXPECT_GE(fractions[i], fractions[i - 1]);
  EXPECT_DOUBLE_EQ(fractions.back(), 1.0);
}

TEST(LodHierarchy, MemoryWithinThreeTimesLevelZero) {
  auto g = makeGrid(60, 50, 40);
  LodHierarchy h(g);
  const std::size_t level0 = g->voxelBytes() + g->bricks.bytes();
  // Levels shrink by 0.8^3 = 0.512 in voxels: all of them add about 1.05 level 0s.
  EXPECT_LT(h.addedGridBytes(), level0 * 11 / 10);
  EXPECT_EQ(h.gridBytes(), level0 + h.addedGridBytes());
  EXPECT_LE(h.buildPeakBytes(), 3 * level0);
  EXPECT_GE(h.buildPeakBytes(), h.gridBytes());
}

TEST(LodHierarchy, ThreadCountDoesNotChangeTheLevels) {
  auto g = makeGrid(33, 29, 21);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0, 1);
  for (std::size_t i = 0; i < g->voxelCount(); ++i) g->set(i, u(rng));
  g->summarise();
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  LodHierarchy a(g);
  omp_set_num_threads(3);
  LodHierarchy b(g);
  omp_set_num_threads(saved);
  ASSERT_EQ(a.levelCount(), b.levelCount());
  for (int l = 0; l < a.levelCount(); ++l) EXPECT_EQ(values(a.grid(l)), values(b.grid(l))) << "level " << l;
}

}  // namespace
