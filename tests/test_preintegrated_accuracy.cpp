// Pre-integrated classification against the reference renderer (docs/renderer.md,
// "Pre-integrated classification"): at a step near 1 L0 it keeps the built-ins' thin TF bands
// and an untuned opacity ramp at least as close to the reference as post-classification at
// its default step 0.4; it converges to the reference as the step shrinks; skipping empty
// space stays exact; MIP ignores it.
#include <algorithm>
#include <cstdio>
#include <memory>

#include <gtest/gtest.h>

#include "io/builtin_datasets.h"
#include "renderer/fast_renderer.h"
#include "renderer/metrics.h"
#include "renderer/reference_renderer.h"
#include "tests/test_util.h"

using namespace tcvol;

namespace {

struct PreView {
  double az, el, roll;
  const char* label;
};
// The views of tests/test_render_accuracy.cpp.
const PreView kPreViews[] = {{0, 0, 0, "axis-z"}, {90, 0, 0, "axis-x"}, {0, 90, 0, "axis-y"}, {45, 35.264, 0, "diagonal"},
                       {30, 20, 15, "oblique"}};

struct PreScene {
  Volume vol;
  TransferFunction tf;
  std::unique_ptr<FastRenderer> fast;
  PreScene(const std::string& name, const std::string& tfSpec) : vol(makeBuiltin(name)), tf(TransferFunction::fromSpec(tfSpec)) {
    fast = std::make_unique<FastRenderer>(std::make_shared<Grid>(normalisedGrid(vol)));
    fast->setTransferFunction(tf);
  }
  Camera camera(const Settings& s) const { return Camera::make(s.camera, vol.halfExtent(), s.width, s.height); }
  Image render(const Settings& s, FrameStats* st = nullptr) {
    Image img;
    const FrameStats f = fast->render(s, camera(s), img);
    if (st) *st = f;
    return img;
  }
  Image reference(const Settings& s) const { return test::referenceImage(vol, tf, s); }
};

struct PreCase {
  const char* dataset;
  const char* tf;
  bool thin;  // a preset of thin bands
};

class PreAccuracy : public ::testing::TestWithParam<PreCase> {};

// At the defaults otherwise (optimal interpolation, adaptive depth, empty skipping, ERT 0.99),
// 64^2, every view, shaded and not: post-classified at 0.4 and 1, pre-integrated at 1.
// Measured (2026-12-15): on the thin bands of spheres' preset pre-integration at step 1 gains
// 5.8-35.7 dB over post-classification at step 1 (35.4-69.8 dB; post at 0.4: 38.4-42.2); on the
// smooth TFs (efield's and marschner-lobb's presets, the grey ramp on every built-in) the error
// is the data's sampling, not the TF's, and pre-integration at step 1 is within -6.5 .. +16.5
// dB of post-classification at step 1 (shading with the back sample's gradient costs the most:
// efield shaded 68 -> 55 dB). So: thin bands must gain >= 4 dB and reach the 35 dB that the
// defaults' accuracy test asks of post-classification at 0.4; smooth TFs must stay within
// 8 dB of post-classification at the same step, or above 50 dB (efield shaded: 51-55 dB
// against 64-69 post-classified; marschner-lobb axis-z shaded 65 against 80).
TEST_P(PreAccuracy, StepOneAgainstPostClassification) {
  const PreCase c = GetParam();
  PreScene sc(c.dataset, c.tf);
  for (const PreView& v : kPreViews)
    for (bool shade : {false, true}) {
      Settings s;
      s.width = s.height = 64;
      s.camera = {v.az, v.el, v.roll, 1, 0, 0};
      s.shading = shade;
      const Image ref = sc.reference(s);
      Settings post04 = s, post1 = s, pre1 = s;
      post04.step = 0.4;
      post1.step = 1;
      pre1.step = 1;
      pre1.preintegrate = true;
      const double p04 = compareImages(sc.render(post04), ref).psnr;
      const double p1 = compareImages(sc.render(post1), ref).psnr;
      const double q1 = compareImages(sc.render(pre1), ref).psnr;
      std::printf("%s/%s %s%s: post 0.4 %.1f dB, post 1 %.1f dB, pre 1 %.1f dB\n", c.dataset, c.tf, v.label,
                  shade ? " shaded" : "", p04, p1, q1);
      const std::string what = std::string(c.dataset) + "/" + c.tf + " " + v.label + (shade ? " shaded" : "");
      if (c.thin) {
        EXPECT_GE(q1, p1 + 4) << what;
        EXPECT_GE(q1, 35) << what;
      } else {
        EXPECT_GE(q1, std::min(p1 - 8, 50.0)) << what;
      }
    }
}

INSTANTIATE_TEST_SUITE_P(Builtins, PreAccuracy,
                         ::testing::Values(PreCase{"efield", "efield", false}, PreCase{"marschner-lobb", "marschner-lobb", false},
                                           PreCase{"spheres", "spheres", true}, PreCase{"efield", "grey-ramp", false},
                                           PreCase{"marschner-lobb", "grey-ramp", false}, PreCase{"spheres", "grey-ramp", false}),
                         [](const auto& info) {
                           std::string n = std::string(info.param.dataset) + "_" + info.param.tf;
                           for (char& ch : n)
                             if (ch == '-') ch = '_';
                           return n;
                         });

// As the step shrinks the segments shrink to points: pre-integration converges to the
// reference like post-classification (tests/test_accelerations.cpp asks >= 50 dB at 1/16).
TEST(Preintegrated, ConvergesToTheReference) {
  for (const char* name : {"efield", "marschner-lobb", "spheres"}) {
    PreScene sc(name, name);
    int i = 0;
    for (const PreView& v : kPreViews) {
      Settings s = Settings().withoutAccelerations();
      s.width = s.height = 48;
      s.camera = {v.az, v.el, v.roll, 1, 0, 0};
      s.shading = (i++ % 2) == 0;
      s.optimalInterpolation = true;
      s.emptySkip = true;
      s.step = 1.0 / 16;
      s.ert = 1;
      s.preintegrate = true;
      EXPECT_TRUE(test::psnrAtLeast(sc.render(s), sc.reference(s), 50, std::string(name) + "-pre-fine-" + v.label));
    }
  }
}

// Skipping stays exact with pre-integration: a segment between two samples in empty cells is
// zero exactly, and the segments into and out of empty space are composited as without
// skipping (the ray's [Zn, Zf] widened by one step, the sample before a skipped run kept).
// Fast (boundary cells, empty-space jumps) equals brute force bit for bit, both lattices,
// without adaptive depth; with it, the layer samples a skip leaves out change the lerp, as
// they do post-classified, so there the check is the PSNR.
TEST(Preintegrated, SkippingEmptySpaceChangesNoBit) {
  for (const char* name : {"efield", "marschner-lobb", "spheres"}) {
    PreScene sc(name, name);
    for (const PreView& v : kPreViews)
      for (int variant = 0; variant < 3; ++variant) {
        Settings s = Settings().withoutAccelerations();
        s.width = s.height = 48;
        s.camera = {v.az, v.el, v.roll, 1.3, 3, -2};
        s.shading = true;
        s.preintegrate = true;
        s.step = 1;
        s.optimalInterpolation = variant > 0;
        s.adaptiveDepth = variant == 2;
        s.emptySkip = true;
        FrameStats fa, fb;
        const Image a = sc.render(s, &fa);
        s.mode = RenderMode::Brute;
        s.emptySkip = false;
        const Image b = sc.render(s, &fb);
        const std::string what = std::string(name) + " " + v.label + " variant " + std::to_string(variant);
        if (variant < 2) EXPECT_TRUE(test::identical(a, b)) << what;
        else EXPECT_TRUE(test::psnrAtLeast(a, b, 60, what));
        EXPECT_LT(fa.samples, fb.samples) << what;
      }
  }
}

// Adaptive depth with pre-integration: segments run between the samples actually taken
// (lerped ones included), each one lattice step long; the image stays close to the one
// without adaptive depth (measured 39.7 dB and up at step 1; tests/test_accelerations.cpp asks
// 33 dB of post-classified adaptive depth and image sampling together).
TEST(Preintegrated, AdaptiveDepthStaysClose) {
  for (const char* name : {"efield", "marschner-lobb", "spheres"}) {
    PreScene sc(name, name);
    for (const PreView& v : kPreViews) {
      Settings s;
      s.width = s.height = 48;
      s.camera = {v.az, v.el, v.roll, 1, 0, 0};
      s.preintegrate = true;
      s.step = 1;
      s.adaptiveDepth = false;
      const Image exact = sc.render(s);
      s.adaptiveDepth = true;
      s.densityThreshold = 0.02;
      EXPECT_TRUE(test::psnrAtLeast(sc.render(s), exact, 35, std::string(name) + "-adaptive-" + v.label));
      s.densityThreshold = 0;  // never lerps: no bit changes
      EXPECT_TRUE(test::identical(sc.render(s), exact)) << name << " " << v.label;
    }
  }
}

// MIP and MinIP take the extreme sample, not segments: pre-integration changes no bit there.
TEST(Preintegrated, MipIgnoresIt) {
  PreScene sc("spheres", "spheres");
  for (Composite comp : {Composite::Mip, Composite::MinIp}) {
    Settings s;
    s.width = s.height = 40;
    s.camera = {30, 20, 0, 1, 0, 0};
    s.composite = comp;
    const Image post = sc.render(s);
    s.preintegrate = true;
    EXPECT_TRUE(test::identical(post, sc.render(s))) << compositeName(comp);
  }
}

}  // namespace
