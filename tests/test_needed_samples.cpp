// "Samples needed": checked analytically on a constant volume and against the brute-force
// traversal's own sample count.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "bench/needed_samples.h"
#include "io/builtin_datasets.h"
#include "renderer/fast_renderer.h"

using namespace tcvol;
using namespace tcvol::bench;

namespace {

Grid constantGrid(int n, double raw) {
  Volume vol(VoxelType::U8, {n, n, n});
  for (std::size_t i = 0; i < vol.voxelCount(); ++i) vol.setRaw(i, raw);
  vol.updateStatistics();
  return normalisedGrid(vol);
}

std::uint64_t raysInBox(const Grid& g, const Camera& cam) {
  std::uint64_t n = 0;
  for (int y = 0; y < cam.height; ++y)
    for (int x = 0; x < cam.width; ++x) {
      double t0, t1;
      n += intersectBox(cam.rayOrigin(x + 0.5, y + 0.5), cam.w, g.halfExtent(), t0, t1) ? 1 : 0;
    }
  return n;
}

}  // namespace

TEST(NeededSamples, ConstantSlabStopsAtTheTerminationOpacity) {
  // 9^3 voxels: every ray of the axis view crosses 8 units, 16 samples at step 0.5. With a = 0.5
  // per unit, alpha = 1 - 0.5^0.5 per sample, and 1 - (1 - alpha)^k >= 0.98 first at k = 12.
  Grid g = constantGrid(9, 128);
  TransferFunction tf({{0, 1, 1, 1, 0.5}, {1, 1, 1, 1, 0.5}});
  Camera cam = Camera::make({0, 0, 0, 1, 0, 0}, g.halfExtent(), 24, 24);
  const std::uint64_t rays = raysInBox(g, cam);
  ASSERT_GT(rays, 0u);
  SampleCount c = countNeededSamples(g, tf, cam, 0.5, 0.98, 2);
  EXPECT_EQ(c.lattice, 16 * rays);
  EXPECT_EQ(c.needed, 12 * rays);
  // No early termination: every lattice sample is needed.
  EXPECT_EQ(countNeededSamples(g, tf, cam, 0.5, 1.0, 1).needed, 16 * rays);
}

TEST(NeededSamples, EmptyTransferFunctionNeedsNothing) {
  Grid g = constantGrid(9, 128);
  TransferFunction clear({{0, 1, 1, 1, 0}, {1, 1, 1, 1, 0}});
  Camera cam = Camera::make({30, 20, 0, 1, 0, 0}, g.halfExtent(), 16, 16);
  SampleCount c = countNeededSamples(g, clear, cam, 0.4, 0.98, 1);
  EXPECT_EQ(c.needed, 0u);
  EXPECT_GT(c.lattice, 0u);
}

TEST(NeededSamples, LatticeIsWhatBruteForceTakes) {
  Volume vol = makeBuiltin("efield");
  auto grid = std::make_shared<Grid>(normalisedGrid(vol));
  TransferFunction tf = TransferFunction::fromSpec("efield");
  FastRenderer fast(grid);
  fast.setTransferFunction(tf);
  for (double az : {0.0, 37.0, 90.0}) {
    Settings s = Settings{}.withoutAccelerations();
    s.width = s.height = 48;
    s.mode = RenderMode::Brute;
    s.ert = 1.0;
    s.step = 0.5;
    s.camera.azimuth = az;
    s.camera.elevation = 20;
    Camera cam = Camera::make(s.camera, vol.halfExtent(), s.width, s.height);
    Image img;
    FrameStats st = fast.render(s, cam, img);
    SampleCount c = countNeededSamples(*grid, tf, cam, 0.5, 0.98, 2);
    EXPECT_EQ(c.lattice, st.samples) << "azimuth " << az;
    EXPECT_GT(c.needed, 0u);
    EXPECT_LT(c.needed, c.lattice);  // efield's TF is transparent around 0.5: most samples are empty
  }
}
