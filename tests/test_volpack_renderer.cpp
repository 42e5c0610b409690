// The VolPack peer in our camera convention: its images must match the reference at the same
// view, and clearly better than when flipped or mirrored (orientation, handedness, framing).
#include <gtest/gtest.h>

#ifdef TCVOL_HAVE_VOLPACK
#include <cmath>

#include "bench/volpack_renderer.h"
#include "io/builtin_datasets.h"
#include "renderer/metrics.h"
#include "renderer/reference_renderer.h"
#include "tests/test_util.h"

using namespace tcvol;

namespace {

Image flipRows(const Image& a) {
  Image b(a.width, a.height);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < 4; ++c) b.pixel(x, y)[c] = a.pixel(x, a.height - 1 - y)[c];
  return b;
}
Image flipColumns(const Image& a) {
  Image b(a.width, a.height);
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < 4; ++c) b.pixel(x, y)[c] = a.pixel(a.width - 1 - x, y)[c];
  return b;
}

}  // namespace

TEST(VolpackRenderer, MatchesTheReferenceInOurCameraConvention) {
  Volume vol = makeBuiltin("efield");
  TransferFunction tf = TransferFunction::fromSpec("efield");
  ReferenceRenderer ref(vol);
  for (bool shading : {false, true}) {
    VolpackRenderer vp(vol, tf, shading, 1.0);
    EXPECT_GE(vp.preprocessMs(), 0);
    for (double az : {30.0, 120.0, 250.0}) {
      Settings s;
      s.mode = RenderMode::Reference;
      s.width = s.height = 96;
      s.camera.azimuth = az;
      s.camera.elevation = 20;
      s.shading = shading;
      s.threads = 2;
      Camera cam = Camera::make(s.camera, vol.halfExtent(), s.width, s.height);
      Image want, got;
      ref.render(s, cam, tf, want);
      EXPECT_GE(vp.render(cam, got), 0);
      const std::string tag = std::string("volpack-az") + std::to_string(static_cast<int>(az)) + (shading ? "-shaded" : "");
      // Pre-classified shear-warp at 8 bits: ~45 dB here (see bench/README.md).
      EXPECT_TRUE(test::psnrAtLeast(got, want, 38, tag));
      const double p = compareImages(got, want).psnr;
      EXPECT_GT(p, compareImages(flipRows(got), want).psnr + 6) << tag;
      EXPECT_GT(p, compareImages(flipColumns(got), want).psnr + 6) << tag;
    }
  }
}

// Two opaque blobs on the z axis, red in front (+z) and blue behind: whichever the viewer
// faces must hide the other. (efield alone hid a reversed compositing order at most views.)
TEST(VolpackRenderer, CompositesFrontToBackFromOurViewer) {
  const int n = 40;
  Volume vol(VoxelType::U8, {n, n, n});
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        auto in = [&](double cz) { return (i - 20) * (i - 20) + (j - 20) * (j - 20) + (k - cz) * (k - cz) < 36; };
        vol.setRaw(vol.index(i, j, k), in(30) ? 250 : in(10) ? 100 : 0);
      }
  vol.updateStatistics();
  TransferFunction tf({{0, 0, 0, 0, 0}, {0.3, 0, 0, 1, 0.9}, {0.5, 0, 0, 1, 0.9}, {0.6, 1, 0, 0, 0.9}, {1, 1, 0, 0, 0.9}});
  VolpackRenderer vp(vol, tf, false, 1.0);
  for (double az : {0.0, 8.0, 352.0, 180.0, 188.0}) {
    Image img;
    vp.render(Camera::make({az, 5, 0, 1, 0, 0}, vol.halfExtent(), 64, 64), img);
    double red = 0, blue = 0;
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) {
        red += img.pixel(x, y)[0];
        blue += img.pixel(x, y)[2];
      }
    const bool frontIsRed = std::cos(az * 3.14159265358979 / 180) > 0;
    EXPECT_GT(frontIsRed ? red : blue, 2 * (frontIsRed ? blue : red)) << "azimuth " << az;
  }
}

TEST(VolpackRenderer, DequantisesToBinCentres) {
  EXPECT_EQ(VolpackRenderer::dequantise(0), 0.f);
  EXPECT_FLOAT_EQ(VolpackRenderer::dequantise(1), 1.5f / 255);
  EXPECT_FLOAT_EQ(VolpackRenderer::dequantise(254), 254.5f / 255);
}

TEST(VolpackRenderer, RejectsVolumesItCannotHold) {
  Volume flat(VoxelType::U8, {8, 8, 1});
  flat.updateStatistics();
  EXPECT_THROW(VolpackRenderer(flat, TransferFunction(), false, 0.98), Error);
}

#else
TEST(VolpackRenderer, NotBuilt) { GTEST_SKIP() << "libvolpack1-dev not found: the VolPack peer is not built"; }
#endif
