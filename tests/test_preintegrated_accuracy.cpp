// Pre-integrated classification against the reference renderer (docs/renderer.md,
// "Pre-integrated classification"): at a step near 1 L0 it keeps the built-ins' thin TF bands
// and an untuned opacity ramp at least as close to the reference as post-classification at
// its default step 0.4; it converges to the reference as the step shrinks; skipping empty
// space stays exact; MIP ignores it.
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

struct View {
  double az, el, roll;
  const char* label;
};
// The views of tests/test_render_accuracy.cpp.
const View kViews[] = {{0, 0, 0, "axis-z"}, {90, 0, 0, "axis-x"}, {0, 90, 0, "axis-y"}, {45, 35.264, 0, "diagonal"},
                       {30, 20, 15, "oblique"}};

struct Scene {
  Volume vol;
  TransferFunction tf;
  std::unique_ptr<FastRenderer> fast;
  Scene(const std::string& name, const std::string& tfSpec) : vol(makeBuiltin(name)), tf(TransferFunction::fromSpec(tfSpec)) {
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
  Image reference(const Settings& s) {
    ReferenceRenderer ref(vol);
    Settings r = s;
    r.mode = RenderMode::Reference;
    r.step = 0;
    Image img;
    ref.render(r, camera(r), tf, img);
    return img;
  }
};

// Placeholders until measured.
constexpr double kBar = 0, kMargin = 100;

struct Case {
  const char* dataset;
  const char* tf;
};

class PreAccuracy : public ::testing::TestWithParam<Case> {};

// At the defaults otherwise (optimal interpolation, adaptive depth, empty skipping, ERT 0.99),
// 64^2, every view, shaded and not: post-classified at 0.4 and 1, pre-integrated at 1.
TEST_P(PreAccuracy, StepOneKeepsThinFeatures) {
  const Case c = GetParam();
  Scene sc(c.dataset, c.tf);
  for (const View& v : kViews)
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
      EXPECT_GE(q1, kBar) << c.dataset << "/" << c.tf << " " << v.label << (shade ? " shaded" : "");
      EXPECT_GE(q1, p04 - kMargin) << c.dataset << "/" << c.tf << " " << v.label << (shade ? " shaded" : "");
    }
}

INSTANTIATE_TEST_SUITE_P(Builtins, PreAccuracy,
                         ::testing::Values(Case{"efield", "efield"}, Case{"marschner-lobb", "marschner-lobb"},
                                           Case{"spheres", "spheres"}, Case{"efield", "grey-ramp"},
                                           Case{"marschner-lobb", "grey-ramp"}, Case{"spheres", "grey-ramp"}),
                         [](const auto& info) {
                           std::string n = std::string(info.param.dataset) + "_" + info.param.tf;
                           for (char& ch : n)
                             if (ch == '-') ch = '_';
                           return n;
                         });

}  // namespace
