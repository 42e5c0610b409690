// Maximum and minimum intensity projection (docs/rendering-model.md section 5): the extreme
// value over a ray's samples with opacity > 0, shown as the TF's colour there. A tiny volume
// whose extremes are known exactly; the fast path against its reference; boundary cells and
// empty-space skipping change no bit; the clip region applies.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <utility>
#include <memory>

#include <gtest/gtest.h>

#include "io/builtin_datasets.h"
#include "lod/lod_renderer.h"
#include "renderer/fast_renderer.h"
#include "renderer/reference_renderer.h"
#include "tests/test_util.h"

using namespace tcvol;

namespace {

// 5 x 5 x 6 u8 voxels of 100, the centre column (2, 2, k) holding `column`.
const int kColumn[6] = {120, 200, 150, 90, 180, 130};
Volume columnVolume() {
  Volume vol(VoxelType::U8, {5, 5, 6});
  for (std::size_t i = 0; i < vol.voxelCount(); ++i) vol.setRaw(i, 100);
  for (int k = 0; k < 6; ++k) vol.setRaw(vol.index(2, 2, k), kColumn[k]);
  vol.updateStatistics();
  return vol;
}

// A grey ramp (colour = v) with opacity `a` from v = lo to v = hi and 0 outside.
TransferFunction window(double lo, double hi, double a = 0.1) {
  std::vector<TfPoint> p;
  if (lo > 0) p.push_back({0, 0, 0, 0, 0}), p.push_back({lo, lo, lo, lo, 0});
  p.push_back({lo, lo, lo, lo, a});
  p.push_back({hi, hi, hi, hi, a});
  if (hi < 1) p.push_back({hi, hi, hi, hi, 0}), p.push_back({1, 1, 1, 1, 0});
  return TransferFunction(p);
}

struct Centre {
  float fast, ref;  // red channel of the centre pixel
  float alpha;
};

// The centre pixel of a 9 x 9 view along -z: its ray runs down the column's voxel centres.
Centre centre(const Volume& vol, const TransferFunction& tf, Composite c, bool optimal) {
  auto grid = std::make_shared<Grid>(normalisedGrid(vol));
  FastRenderer fast(grid);
  fast.setTransferFunction(tf);
  Settings s;
  s.width = s.height = 9;
  s.composite = c;
  s.optimalInterpolation = optimal;
  const Camera cam = Camera::make(s.camera, vol.halfExtent(), 9, 9);
  Image a, b;
  fast.render(s, cam, a);
  s.mode = RenderMode::Reference;
  ReferenceRenderer(vol).render(s, cam, tf, b);
  return {a.pixel(4, 4)[0], b.pixel(4, 4)[0], a.pixel(4, 4)[3]};
}

// The column's value at height z (world; voxel k at z = k - 2.5), linear between voxels.
double columnAt(double z) {
  const double c = z + 2.5;
  const int k = std::min(static_cast<int>(std::floor(c)), 4);
  return (kColumn[k] + (c - k) * (kColumn[k + 1] - kColumn[k])) / 255.0;
}

// The extremes by hand: the ray enters at z = 2.5 and samples z = 2.5 - t for t = t0 + n step
// (docs/renderer.md: the optimal lattice on the layers, m = 3 per layer at the default
// step; the plain lattice half a step in), counting the values strictly inside (lo, hi).
struct Extremes {
  double max = -1, min = 2;
};
Extremes byHand(double t0, double step, double lo, double hi, bool table = true) {
  Extremes e;
  for (double t = t0; t <= 5 + 1e-12; t += step) {
    const double v = columnAt(2.5 - t);
    // Away from the window's ends by more than a table bin: the fast path's classification
    // table and the exact TF agree on it.
    if (table) EXPECT_GT(std::min(std::abs(v - lo), std::abs(v - hi)), 1.0 / 2048) << "t " << t;
    if (v > lo && v < hi) e.max = std::max(e.max, v), e.min = std::min(e.min, v);
  }
  return e;
}

TEST(Mip, TheExtremesOfAKnownColumn) {
  const Volume vol = columnVolume();
  for (auto [lo, hi] : {std::pair{0.01, 0.99}, std::pair{0.52, 0.69}}) {
    const TransferFunction tf = window(lo, hi);
    const Extremes optimal = byHand(0, 1.0 / 3, lo, hi), plain = byHand(0.2, 0.4, lo, hi), ref = byHand(1.0 / 32, 1.0 / 16, lo, hi, false);
    const Centre mx = centre(vol, tf, Composite::Mip, true), mn = centre(vol, tf, Composite::MinIp, true);
    EXPECT_NEAR(mx.fast, optimal.max, 1e-5) << lo;
    EXPECT_NEAR(mn.fast, optimal.min, 1e-5) << lo;
    EXPECT_NEAR(mx.ref, ref.max, 1e-6) << lo;
    EXPECT_NEAR(mn.ref, ref.min, 1e-6) << lo;
    EXPECT_EQ(mx.alpha, 1.f);
    const Centre px = centre(vol, tf, Composite::Mip, false), pn = centre(vol, tf, Composite::MinIp, false);
    EXPECT_NEAR(px.fast, plain.max, 1e-5) << lo;
    EXPECT_NEAR(pn.fast, plain.min, 1e-5) << lo;
    if (lo < 0.1) {
      // Every value counts: on the layers (the optimal lattice) the column's own extremes.
      EXPECT_NEAR(optimal.max, 200 / 255.0, 1e-12);
      EXPECT_NEAR(optimal.min, 90 / 255.0, 1e-12);
    } else {
      // The window hides the column's 200 and 90 (and the 100s around it).
      EXPECT_LT(optimal.max, 0.69);
      EXPECT_GT(optimal.min, 0.52);
    }
  }
  // A window the column never reaches: background, transparent.
  const Centre none = centre(vol, window(0.9, 1), Composite::Mip, true);
  EXPECT_EQ(none.fast, 0.f);
  EXPECT_EQ(none.alpha, 0.f);
}

using Scene = test::BuiltinScene;
Scene makeScene(const std::string& name) { return test::builtinScene(name); }

// A MIP pixel is opaque where a sample counts and background where none does, so pixels whose
// ray runs only a sliver (shorter than the step) through what counts (the box's or the clip
// region's silhouette) are decided by whether a sample lands in the sliver: full-colour
// errors at the outline, lattice against lattice. `outlineOnly`: every pixel covered in one
// image and not in the other has a neighbour whose coverage differs in the reference (it is
// on the reference's outline); `psnr`: over the pixels both cover alike.
struct MipError {
  double psnr = 0;
  int mismatched = 0, offOutline = 0;
};
MipError mipError(const Image& img, const Image& ref) {
  auto covered = [](const Image& im, int x, int y) { return im.pixel(x, y)[3] > 0.5f; };
  MipError e;
  double sum = 0;
  std::size_t n = 0;
  for (int y = 0; y < ref.height; ++y)
    for (int x = 0; x < ref.width; ++x) {
      const bool a = covered(img, x, y), b = covered(ref, x, y);
      if (a == b) {
        for (int c = 0; c < 3; ++c) {
          const double d = img.pixel(x, y)[c] - ref.pixel(x, y)[c];
          sum += d * d;
        }
        n += 3;
        continue;
      }
      ++e.mismatched;
      bool outline = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int u = x + dx, v = y + dy;
          if (u >= 0 && v >= 0 && u < ref.width && v < ref.height && covered(ref, u, v) != b) outline = true;
        }
      e.offOutline += !outline;
    }
  const double rmse = std::sqrt(sum / std::max<std::size_t>(n, 1));
  e.psnr = rmse > 0 ? 20 * std::log10(1 / rmse) : 200;
  return e;
}

// The fast MIP and MinIP against their reference, unclipped and clipped, with the dataset's
// TF and with a grey window over v >= 0.1 (MIP's usual TF):
// - window TF at the reference's own lattice (plain, step L0/16): the bar of the fine
//   compositing test (tests/test_render_accuracy.cpp: 50 dB); only float against double;
// - window TF at the defaults (optimal lattice, step 0.4 L0): 35 dB (the bar of the default
//   compositing images) over the pixels both cover, the others only on the outline;
// - the datasets' TFs show thin bands: whether a ray counts at all then turns on a step of
//   0.4 L0 stepping over a band that L0/16 catches, and on the classification table's bins
//   (1/4096 in v) at the band's edges; measured and printed, not held to those bars
//   (docs/rendering-model.md section 5);
// - bitwise the brute-force image (boundary cells and skipping drop only samples of opacity 0).
class MipAccuracy : public ::testing::TestWithParam<std::string> {};

TEST_P(MipAccuracy, FastMatchesReferenceAndBruteForce) {
  Scene sc = makeScene(GetParam());
  const TransferFunction greyWindow = window(0.1, 1, 0.05);
  ReferenceRenderer ref(sc.vol);
  struct View {
    double az, el, roll;
  };
  int k = 0;
  for (const bool preset : {true, false}) {
    const TransferFunction& tf = preset ? sc.tf : greyWindow;
    FastRenderer fast(sc.grid);
    fast.setTransferFunction(tf);
    for (const View v : {View{0, 0, 0}, View{45, 35.264, 0}, View{30, 20, 15}}) {
      for (Composite c : {Composite::Mip, Composite::MinIp}) {
        for (bool clipped : {false, true}) {
          Settings s;
          s.width = s.height = 64;
          s.camera = {v.az, v.el, v.roll, 1, 0, 0};
          s.composite = c;
          if (clipped) {
            s.clip.lo = {0.2, 0, 0.1};
            s.clip.hi = {1, 0.65, 1};
            s.clip.planes[s.clip.planeCount++] = {glm::dvec3(0.6, 0, 0.8), 1.5};
          }
          const Camera cam = Camera::make(s.camera, sc.vol.halfExtent(), s.width, s.height);
          const std::string tag = std::string(c == Composite::Mip ? "mip-" : "minip-") + GetParam() + (preset ? "-preset-" : "-window-") +
                                  std::to_string(k++) + (clipped ? "-clipped" : "");
          Image r;
          Settings rs = s;
          rs.mode = RenderMode::Reference;
          ref.render(rs, cam, tf, r);
          Settings fine = s.withoutAccelerations();
          fine.emptySkip = true;
          fine.step = 1.0 / 16;
          Image img, def, brute;
          fast.render(fine, cam, img);
          fast.render(s, cam, def);
          if (preset) {
            std::printf("MEASURE %s fine %.2f dB, default %.2f dB\n", tag.c_str(), compareImages(img, r).psnr,
                        compareImages(def, r).psnr);
          } else {
            EXPECT_TRUE(test::psnrAtLeast(img, r, 50, tag + "-fine"));
            const MipError e = mipError(def, r);
            EXPECT_GE(e.psnr, 35) << tag;
            EXPECT_EQ(e.offOutline, 0) << tag << ": " << e.mismatched << " pixels covered differently";
          }
          Settings bs = s;
          bs.mode = RenderMode::Brute;
          fast.render(bs, cam, brute);
          EXPECT_TRUE(test::identical(def, brute)) << tag;
          // Not the compositing image: the mode is honoured.
          Settings os = s;
          os.composite = Composite::Over;
          Image over;
          fast.render(os, cam, over);
          EXPECT_FALSE(test::identical(over, def)) << tag;
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Builtins, MipAccuracy, ::testing::Values("efield", "marschner-lobb", "spheres"));

// Coarse levels' MIP stays near the reference (the metric and the bar of the default images
// above; the levels' low-pass lowers the peaks a little).
TEST(Mip, LodLevelsStayCloseToTheReference) {
  Volume vol = makeBuiltin("efield");
  const TransferFunction tf = window(0.1, 1, 0.05);
  auto lod = std::make_shared<LodHierarchy>(LodHierarchy::fromVolume(vol));
  LodRenderer r(lod);
  r.setTransferFunction(tf);
  Settings s;
  s.width = s.height = 64;
  s.camera = {30, 20, 0, 1, 0, 0};
  s.composite = Composite::Mip;
  Image ref;
  Settings rs = s;
  rs.mode = RenderMode::Reference;
  ReferenceRenderer(vol).render(rs, Camera::make(rs.camera, vol.halfExtent(), 64, 64), tf, ref);
  for (int level : {1, 3}) {
    LodFrame f;
    f.settings = s;
    f.settings.level = level;
    Image img;
    r.render(f, img);
    const MipError e = mipError(img, ref);
    std::printf("MEASURE lod %d %.2f dB, %d outline\n", level, e.psnr, e.mismatched);
    EXPECT_GE(e.psnr, 35) << "level " << level;
    EXPECT_EQ(e.offOutline, 0) << "level " << level;
  }
}

// Brick skipping (renderer/traversal.cpp, castExtreme): samples in bricks whose codes cannot
// beat the extreme found so far are skipped, and jumped over to the brick's end. Under a TF
// with opacity everywhere (no empty blocks, so only the bricks skip), on noisy u8 and u16
// grids and a smooth built-in, MIP and MinIP, both lattices, clipped and not, 1 and 2 threads:
// bitwise brute force's image (which skips nothing) with fewer samples on the optimal lattice.
TEST(Mip, BrickSkippingChangesNoBitAndTakesFewerSamples) {
  auto noisy = [](VoxelType type, std::uint32_t seed) {
    Volume vol(type, {37, 29, 23});
    std::uint32_t x = seed;
    const double top = type == VoxelType::U8 ? 255 : 65535;
    for (int k = 0; k < 23; ++k)
      for (int j = 0; j < 29; ++j)
        for (int i = 0; i < 37; ++i) {
          x = x * 1103515245u + 12345u;
          // A smooth bump plus noise: bricks of very different ranges, with plateaus at the top.
          const double bump = std::exp(-((i - 18.0) * (i - 18.0) + (j - 14.0) * (j - 14.0) + (k - 11.0) * (k - 11.0)) / 60.0);
          const double val = std::min(top, std::floor(top * (0.7 * bump + 0.35 * ((x >> 8) % 1000) / 1000.0)));
          vol.setRaw(vol.index(i, j, k), val);
        }
    vol.updateStatistics();
    return vol;
  };
  struct Case {
    const char* name;
    Volume vol;
  };
  std::vector<Case> cases;
  cases.push_back({"noisy-u8", noisy(VoxelType::U8, 7u)});
  cases.push_back({"noisy-u16", noisy(VoxelType::U16, 8u)});
  cases.push_back({"efield", makeBuiltin("efield")});
  const TransferFunction everywhere = window(0, 1, 0.05);
  int k = 0;
  for (Case& c : cases) {
    std::uint64_t taken[2] = {0, 0}, all[2] = {0, 0};  // [MinIP, MIP], optimal lattice
    auto grid = std::make_shared<Grid>(normalisedGrid(c.vol));
    FastRenderer fast(grid);
    fast.setTransferFunction(everywhere);
    for (const CameraParams v : {CameraParams{0, 0, 0, 1, 0, 0}, CameraParams{37, 21, 0, 1, 0, 0},
                                 CameraParams{-120, -50, 30, 1.4, 3, -2}, CameraParams{90, 89, 0, 1, 0, 0}}) {
      for (Composite comp : {Composite::Mip, Composite::MinIp}) {
        for (bool optimal : {true, false}) {
          Settings s;
          s.width = 41;
          s.height = 33;
          s.camera = v;
          s.composite = comp;
          s.optimalInterpolation = optimal;
          s.threads = 1 + k % 2;
          if (k % 3 == 2) {
            s.clip.lo = {0.1, 0.2, 0};
            s.clip.hi = {0.9, 1, 0.7};
          }
          const std::string tag = std::string(c.name) + (comp == Composite::Mip ? " mip " : " minip ") +
                                  (optimal ? "optimal " : "plain ") + std::to_string(k++);
          const Camera cam = Camera::make(s.camera, c.vol.halfExtent(), s.width, s.height);
          Image def, brute;
          const FrameStats sd = fast.render(s, cam, def);
          Settings bs = s;
          bs.mode = RenderMode::Brute;
          const FrameStats sb = fast.render(bs, cam, brute);
          EXPECT_TRUE(test::identical(def, brute)) << tag;
          EXPECT_GT(sd.samples, 0u) << tag;
          EXPECT_LE(sd.samples, sb.samples) << tag;
          if (optimal) {
            taken[comp == Composite::Mip] += sd.samples;
            all[comp == Composite::Mip] += sb.samples;
          }
        }
      }
    }
    // Over the views (a MinIP brick of noise often holds a code as low as the ray's minimum).
    EXPECT_LT(taken[1], all[1]) << c.name << " mip";
    EXPECT_LT(taken[0], all[0]) << c.name << " minip";
  }
}

}  // namespace
