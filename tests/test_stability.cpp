// Numerical stability on hard cases: non-finite voxels, degenerate and extreme geometry,
// extreme values, and transfer functions with jumps.
#include <cmath>
#include <limits>
#include <memory>

#include <gtest/gtest.h>

#include "renderer/fast_renderer.h"
#include "renderer/reference_renderer.h"
#include "tests/test_util.h"

using namespace tcvol;

namespace {

Image renderFast(const Volume& vol, const TransferFunction& tf, Settings s) {
  FastRenderer fr(std::make_shared<Grid>(normalisedGrid(vol)));
  fr.setTransferFunction(tf);
  Image img;
  fr.render(s, Camera::make(s.camera, vol.halfExtent(), s.width, s.height), img);
  return img;
}

Image renderRef(const Volume& vol, const TransferFunction& tf, Settings s) {
  ReferenceRenderer ref(vol);
  s.mode = RenderMode::Reference;
  s.step = 0;
  Image img;
  ref.render(s, Camera::make(s.camera, vol.halfExtent(), s.width, s.height), tf, img);
  return img;
}

bool allFinite(const Image& img) {
  for (float v : img.rgba)
    if (!std::isfinite(v)) return false;
  return true;
}

Volume ball(VoxelType type, int n, glm::dvec3 spacing, double scale) {
  Volume v(type, {n, n, n}, spacing);
  const double c = (n - 1) / 2.0;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        double r = std::sqrt((i - c) * (i - c) + (j - c) * (j - c) + (k - c) * (k - c));
        v.setRaw(v.index(i, j, k), scale * std::max(0.0, 1 - r / (0.5 * n)));
      }
  v.updateStatistics();
  return v;
}

const TransferFunction kRamp({{0, 0, 0, 0, 0}, {0.3, 1, 0.5, 0.2, 0}, {1, 1, 1, 1, 0.8}});

TEST(Stability, NonFiniteVoxelsRenderAsZero) {
  Volume clean = ball(VoxelType::F32, 16, {1, 1, 1}, 1.0);
  Volume dirty = clean;
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  // Corner voxels (value 0 in the clean ball) replaced by NaN / +-Inf.
  dirty.setRaw(dirty.index(0, 0, 0), nan);
  dirty.setRaw(dirty.index(15, 15, 15), inf);
  dirty.setRaw(dirty.index(0, 15, 0), -inf);
  dirty.updateStatistics();
  EXPECT_EQ(dirty.nonFiniteCount(), 3u);
  EXPECT_EQ(dirty.windowLo(), clean.windowLo());  // the window ignores non-finite values
  EXPECT_EQ(dirty.windowHi(), clean.windowHi());
  Settings s;
  s.width = s.height = 32;
  s.camera = {30, 20, 0, 1, 0, 0};
  s.shading = true;
  Image a = renderFast(clean, kRamp, s), b = renderFast(dirty, kRamp, s);
  EXPECT_TRUE(allFinite(b));
  EXPECT_TRUE(test::identical(a, b));
  EXPECT_TRUE(allFinite(renderRef(dirty, kRamp, s)));
}

TEST(Stability, DegenerateVolumesRenderBackground) {
  for (Dims d : {Dims{1, 1, 1}, Dims{1, 8, 8}, Dims{8, 1, 8}, Dims{8, 8, 1}}) {
    Volume v(VoxelType::U8, d);
    for (std::size_t i = 0; i < v.voxelCount(); ++i) v.setRaw(i, 200);
    v.updateStatistics();
    Settings s;
    s.width = s.height = 8;
    s.camera = {10, 10, 0, 1, 0, 0};
    Image img = renderFast(v, kRamp, s);
    EXPECT_TRUE(allFinite(img));
    for (std::size_t i = 3; i < img.rgba.size(); i += 4) EXPECT_EQ(img.rgba[i], 0.f);  // zero-thickness box
  }
}

TEST(Stability, TinyVolumeMatchesReference) {
  Volume v(VoxelType::U8, {2, 2, 2});
  for (std::size_t i = 0; i < 8; ++i) v.setRaw(i, 30 * i);
  v.updateStatistics();
  Settings s = Settings().withoutAccelerations();  // the exact path: convergence, not speed
  s.width = s.height = 24;
  s.camera = {25, 35, 10, 1, 0, 0};
  s.ert = 1;
  s.step = 1.0 / 16;
  Image ref = renderRef(v, kRamp, s);
  float maxAlpha = 0;
  for (std::size_t i = 3; i < ref.rgba.size(); i += 4) maxAlpha = std::max(maxAlpha, ref.rgba[i]);
  EXPECT_GT(maxAlpha, 0.05f);  // there is something to get right
  EXPECT_TRUE(test::psnrAtLeast(renderFast(v, kRamp, s), ref, 50, "tiny-2x2x2"));
}

// Shaded volumes 2 or 3 voxels thick along one axis: every gradient corner there is on the
// border, so the traversal must take its one-sided differences (docs/rendering-model.md,
// section 3) and never read a neighbour past the volume (the sanitizer build catches such a
// read). Both code widths (8 bits kept, everything else as 16 bits). With trilinear samples
// the fast image equals the reference's (measured 141-151 dB); optimal interpolation
// approximates the trilinear samples between voxel layers, which on this high-frequency
// pattern is 43-54 dB from the reference even where the volume is not thin (7x6x6), so its
// bar is 40 dB.
TEST(Stability, ThinVolumesShadedMatchReference) {
  for (VoxelType type : {VoxelType::U8, VoxelType::U16})
    for (Dims d : {Dims{2, 7, 6}, Dims{7, 2, 6}, Dims{7, 6, 2}, Dims{3, 7, 6}, Dims{6, 3, 7}, Dims{7, 6, 3}}) {
      Volume v(type, d);
      for (int k = 0; k < d[2]; ++k)
        for (int j = 0; j < d[1]; ++j)
          for (int i = 0; i < d[0]; ++i)
            v.setRaw(v.index(i, j, k), ((i * 37 + j * 91 + k * 53) % 11) * (type == VoxelType::U8 ? 23 : 5900));
      v.updateStatistics();
      Settings s;
      s.width = s.height = 24;
      s.camera = {25, 35, 10, 1, 0, 0};
      s.shading = true;
      const std::string name = "thin-shaded-" + std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" +
                               std::to_string(d[2]) + (type == VoxelType::U8 ? "-u8" : "-u16");
      for (bool optimal : {false, true}) {
        Settings fine = test::convergingSettings(s, true);
        fine.optimalInterpolation = optimal;
        Image ref = renderRef(v, kRamp, fine);
        EXPECT_TRUE(test::psnrAtLeast(renderFast(v, kRamp, fine), ref, optimal ? 40 : 100,
                                      name + (optimal ? "-optimal" : "-trilinear")))
            << name;
      }
    }
}

TEST(Stability, ExtremeSpacingAndValues) {
  // Microscopic spacing, huge raw values, strong anisotropy: the image does not depend on
  // the units, only on the shape.
  Volume unit = ball(VoxelType::F32, 12, {1, 1, 1}, 1.0);
  Volume tiny = ball(VoxelType::F32, 12, {1e-6, 1e-6, 1e-6}, 1e30);
  Settings s;
  s.width = s.height = 32;
  s.camera = {40, -25, 5, 1, 0, 0};
  s.shading = true;
  Image a = renderFast(unit, kRamp, s), b = renderFast(tiny, kRamp, s);
  EXPECT_TRUE(allFinite(b));
  EXPECT_TRUE(test::psnrAtLeast(b, a, 60, "extreme-units"));
  Volume aniso = ball(VoxelType::F32, 12, {1, 1, 10}, 1.0);
  Image c = renderFast(aniso, kRamp, s);
  EXPECT_TRUE(allFinite(c));
  EXPECT_TRUE(test::psnrAtLeast(c, renderRef(aniso, kRamp, s), 35, "anisotropic"));
}

TEST(Stability, PolesZoomAndJumps) {
  Volume v = ball(VoxelType::U8, 20, {1, 1, 1}, 255);
  TransferFunction jump({{0, 0, 0, 0, 0}, {0.5, 0, 0, 0, 0}, {0.5, 1, 1, 1, 1}, {1, 1, 1, 1, 1}});
  for (double el : {90.0, -90.0})
    for (double zoom : {1e-3, 1.0, 50.0}) {
      Settings s;
      s.width = s.height = 20;
      s.camera = {0, el, 33, zoom, 0, 0};
      s.shading = true;
      Image img = renderFast(v, jump, s);
      EXPECT_TRUE(allFinite(img)) << el << " " << zoom;
      for (float x : img.rgba) EXPECT_LE(x, 1.2f + 1e-6f);  // colour <= 1 plus specular 0.2
    }
}

}  // namespace
