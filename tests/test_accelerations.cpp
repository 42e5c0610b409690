// Correctness (not speed) of each acceleration: optimal interpolation, empty-cell skipping,
// adaptive depth and image sampling, and the parallel schedules.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "io/builtin_datasets.h"
#include "renderer/fast_renderer.h"
#include "renderer/reference_renderer.h"
#include "renderer/traversal.h"
#include "tests/test_util.h"

using namespace tcvol;

namespace {

struct Fixture {
  Volume vol;
  TransferFunction tf;
  std::unique_ptr<FastRenderer> fast;
  explicit Fixture(const std::string& name) : vol(makeBuiltin(name)), tf(TransferFunction::fromSpec(name)) {
    fast = std::make_unique<FastRenderer>(std::make_shared<Grid>(normalisedGrid(vol)));
    fast->setTransferFunction(tf);
  }
  Camera camera(const Settings& s) const { return Camera::make(s.camera, vol.halfExtent(), s.width, s.height); }
  Image render(const Settings& s, FrameStats* st = nullptr) {
    Image img;
    FrameStats f = fast->render(s, camera(s), img);
    if (st) *st = f;
    return img;
  }
  Image reference(const Settings& s) const { return test::referenceImage(vol, tf, s); }
};

const CameraParams kViews[] = {{0, 0, 0, 1, 0, 0},   {90, 0, 0, 1, 0, 0},   {180, 0, 0, 1, 0, 0}, {0, 90, 0, 1, 0, 0},
                               {0, -90, 0, 1, 0, 0}, {45, 0, 0, 1, 0, 0},   {45, 35.26, 0, 1, 0, 0},
                               {-120, -30, 20, 1.3, 2, 1}, {200, 60, -45, 1, 0, 0}};

TEST(OptimalInterpolation, LatticeFollowsTheFastestAxis) {
  Grid g;
  g.nx = g.ny = g.nz = 10;
  g.spacing = {1, 1, 1};
  Settings s = Settings().withoutAccelerations();
  s.optimalInterpolation = true;
  s.step = 1;
  SampleLattice axisZ = chooseLattice(Camera::make({0, 0, 0, 1, 0, 0}, {4.5, 4.5, 4.5}, 8, 8), g, s);
  EXPECT_EQ(axisZ.axis, 2);
  EXPECT_EQ(axisZ.perLayer, 2);
  EXPECT_NEAR(axisZ.delta, 0.5, 1e-12);  // every other sample on a layer
  SampleLattice axisX = chooseLattice(Camera::make({90, 0, 0, 1, 0, 0}, {4.5, 4.5, 4.5}, 8, 8), g, s);
  EXPECT_EQ(axisX.axis, 0);
  // 45 degrees between x and z: a tie, resolved to the lower axis, deterministically.
  SampleLattice tie = chooseLattice(Camera::make({45, 0, 0, 1, 0, 0}, {4.5, 4.5, 4.5}, 8, 8), g, s);
  EXPECT_EQ(tie.axis, 0);
  EXPECT_NEAR(tie.delta, std::sqrt(2.0) / 2, 1e-9);
  // A smaller requested step puts more samples between layers, never fewer than 2.
  s.step = 0.25;
  SampleLattice fine = chooseLattice(Camera::make({0, 0, 0, 1, 0, 0}, {4.5, 4.5, 4.5}, 8, 8), g, s);
  EXPECT_EQ(fine.perLayer, 4);
  // Anisotropic spacing: layers of a coarse axis are crossed more slowly.
  g.spacing = {1, 1, 4};
  s.step = 1;
  SampleLattice aniso = chooseLattice(Camera::make({60, 0, 0, 1, 0, 0}, {4.5, 4.5, 18}, 8, 8), g, s);
  EXPECT_EQ(aniso.axis, 0);
}

class PerDataset : public ::testing::TestWithParam<std::string> {};

// Bilinear on layers plus trilinear between them is trilinear interpolation at the same
// points: at a fine lattice the image converges to the reference like the plain path does.
TEST_P(PerDataset, OptimalInterpolationConvergesToTheReference) {
  Fixture fx(GetParam());
  int i = 0;
  for (const CameraParams& v : kViews) {
    Settings s = Settings().withoutAccelerations();
    s.width = s.height = 48;
    s.camera = v;
    s.shading = (i++ % 2) == 0;
    s.optimalInterpolation = true;
    s.step = 1.0 / 16;
    s.ert = 1;
    Image ref = fx.reference(s);
    EXPECT_TRUE(test::psnrAtLeast(fx.render(s), ref, 50, GetParam() + "-optimal-fine-" + std::to_string(i)));
    s.step = 0;
    s.ert = 0.98;
    EXPECT_TRUE(test::psnrAtLeast(fx.render(s), ref, 35, GetParam() + "-optimal-default-" + std::to_string(i)));
  }
}

// Empty cells have zero opacity exactly, so skipping them changes no bit; adaptive depth at
// threshold 0 never replaces a sample, so it changes no bit either; nor does SIMD.
TEST_P(PerDataset, ExactAccelerationsChangeNoBit) {
  Fixture fx(GetParam());
  for (const CameraParams& v : kViews) {
    for (bool optimal : {false, true}) {
      Settings s = Settings().withoutAccelerations();
      s.width = s.height = 40;
      s.camera = v;
      s.shading = true;
      s.optimalInterpolation = optimal;
      FrameStats plainStats, skipStats;
      Image plain = fx.render(s, &plainStats);
      s.emptySkip = true;
      Image skip = fx.render(s, &skipStats);
      EXPECT_TRUE(test::identical(plain, skip));
      EXPECT_LE(skipStats.samples, plainStats.samples);
      s.simd = true;  // the vector path does the scalar path's operations
      EXPECT_TRUE(test::identical(plain, fx.render(s)));
      if (optimal) {
        s.adaptiveDepth = true;
        s.densityThreshold = 0;
        EXPECT_TRUE(test::identical(plain, fx.render(s)));
      }
    }
  }
}

TEST_P(PerDataset, AdaptiveSamplingStaysCloseAndHandlesEveryPixelOnce) {
  Fixture fx(GetParam());
  for (const CameraParams& v : kViews) {
    Settings s = Settings().withoutAccelerations();
    s.width = 61;  // not a multiple of the region step: the right and bottom strips are cast
    s.height = 47;
    s.camera = v;
    s.optimalInterpolation = true;
    s.emptySkip = true;
    FrameStats full, adaptive;
    Image ref = fx.render(s, &full);
    s.adaptiveDepth = true;
    s.densityThreshold = 0.01;
    s.imageRegion = 3;
    s.colorThreshold = 0.02;
    Image img = fx.render(s, &adaptive);
    EXPECT_TRUE(test::psnrAtLeast(img, ref, 33, GetParam() + "-adaptive"));
    // Every viable pixel is either cast or interpolated, exactly once.
    EXPECT_EQ(adaptive.viablePixels, full.viablePixels);
    EXPECT_LE(adaptive.castPixels, full.castPixels);
  }
}

INSTANTIATE_TEST_SUITE_P(Builtins, PerDataset, ::testing::Values("efield", "marschner-lobb", "spheres"));

TEST(Parallel, BitwiseIdenticalForAnyThreadCountAndSchedule) {
  Fixture fx("efield");
  Settings s = Settings().withoutAccelerations();
  s.width = 77;
  s.height = 53;
  s.camera = {37, 23, 11, 1.1, 0.3, -0.2};
  s.shading = true;
  s.optimalInterpolation = true;
  s.emptySkip = true;
  s.adaptiveDepth = true;
  s.densityThreshold = 0.02;
  s.imageRegion = 3;
  s.colorThreshold = 0.03;
  s.threads = 1;
  Image base = fx.render(s);
  for (Schedule sched : {Schedule::Balanced, Schedule::Dynamic, Schedule::Stealing})
    for (int t : {1, 2, 7}) {
      s.threads = t;
      s.schedule = sched;
      EXPECT_TRUE(test::identical(base, fx.render(s))) << t << " threads, " << scheduleName(sched);
    }
}

// The traversal's busy time (inside rows, summed over its threads) is what the schedule kept
// the threads working: never more than threads x the traversal's wall time, and the frame's
// rows take some of it.
TEST(Parallel, BusyTimeIsWithinTheThreadsWallTime) {
  Fixture fx("efield");
  Settings s;
  s.width = 96;
  s.height = 80;
  s.shading = true;
  for (Schedule sched : {Schedule::Balanced, Schedule::Dynamic, Schedule::Stealing})
    for (int t : {1, 2, 3}) {
      s.threads = t;
      s.schedule = sched;
      FrameStats st;
      fx.render(s, &st);
      ASSERT_GT(st.castPixels, 0u);
      EXPECT_GT(st.traversalBusyMs, 0.0) << t << " threads";
      EXPECT_LE(st.traversalBusyMs, t * st.traversalMs * (1 + 1e-9)) << t << " threads, " << scheduleName(sched);
    }
}

}  // namespace

// Skipping by empty distance jumps over many samples at once in large gaps: two small blobs
// at opposite corners of a mostly empty grid, seen along and across the diagonal between them,
// must give the image of the unskipped ray bit for bit, on every lattice and step.
TEST(EmptySpace, DistanceJumpsChangeNoBitAcrossLargeGaps) {
  Grid g = test::zeroGrid(64, 48, 56, {1.0, 1.3, 0.8});
  auto blob = [&](double cx, double cy, double cz, double r) {
    for (int k = 0; k < g.nz; ++k)
      for (int j = 0; j < g.ny; ++j)
        for (int i = 0; i < g.nx; ++i) {
          const double d2 = (i - cx) * (i - cx) + (j - cy) * (j - cy) + (k - cz) * (k - cz);
          g.set(i, j, k, std::max(g.at(i, j, k), static_cast<float>(std::exp(-d2 / (r * r)))));
        }
  };
  blob(8, 7, 9, 3);
  blob(54, 40, 45, 4);
  blob(30, 10, 40, 2);
  g.summarise();
  FastRenderer fr(std::make_shared<Grid>(g));
  fr.setTransferFunction(TransferFunction({{0, 1, 1, 1, 0}, {0.3, 1, 0.8, 0.6, 0}, {0.6, 1, 0.6, 0.3, 0.6}, {1, 1, 1, 1, 1}}));
  const glm::dvec3 half = 0.5 * glm::dvec3(g.nx - 1, g.ny - 1, g.nz - 1) * g.spacing;
  const CameraParams views[] = {{45, 35, 0, 1, 0, 0}, {-135, -35, 10, 1, 0, 0}, {30, 20, 0, 1.5, 3, -2},
                                {0, 0, 0, 1, 0, 0},   {90, 0, 0, 1, 0, 0},     {0, 90, 0, 1, 0, 0}, {123, -61, 77, 0.8, 0, 0}};
  int compared = 0;
  for (const CameraParams& v : views)
    for (double step : {0.25, 0.4, 1.0, 2.5})
      for (bool optimal : {false, true})
        for (bool adaptive : {false, true}) {
          if (adaptive && !optimal) continue;
          Settings s;
          s.width = 48;
          s.height = 40;
          s.camera = v;
          s.step = step;
          s.shading = true;
          s.optimalInterpolation = optimal;
          s.adaptiveDepth = adaptive;
          s.imageRegion = 1;
          const Camera cam = Camera::make(s.camera, half, s.width, s.height);
          Image with, without;
          s.emptySkip = true;
          const FrameStats a = fr.render(s, cam, with);
          s.emptySkip = false;
          const FrameStats b = fr.render(s, cam, without);
          ASSERT_TRUE(test::identical(with, without)) << "az " << v.azimuth << " step " << step << " optimal " << optimal;
          EXPECT_LT(a.samples, b.samples);
          ++compared;
        }
  EXPECT_EQ(compared, 7 * 4 * 3);
}
