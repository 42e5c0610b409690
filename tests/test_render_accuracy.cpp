// Image accuracy of the fast and brute-force paths against the reference renderer.
#include <memory>

#include <gtest/gtest.h>

#include "io/builtin_datasets.h"
#include "renderer/fast_renderer.h"
#include "renderer/reference_renderer.h"
#include "tests/test_util.h"

using namespace tcvol;

namespace {

using Scene = test::BuiltinScene;
Scene makeScene(const std::string& name) { return test::builtinScene(name); }

struct View {
  double az, el, roll;
  const char* label;
};
const View kViews[] = {{0, 0, 0, "axis-z"}, {90, 0, 0, "axis-x"}, {0, 90, 0, "axis-y"}, {45, 35.264, 0, "diagonal"},
                       {30, 20, 15, "oblique"}};

Image renderRef(const Scene& sc, const Settings& s) {
  ReferenceRenderer ref(sc.vol);
  Image img;
  Settings r = s;
  r.mode = RenderMode::Reference;
  r.step = 0;
  ref.render(r, Camera::make(r.camera, sc.vol.halfExtent(), r.width, r.height), sc.tf, img);
  return img;
}

class Accuracy : public ::testing::TestWithParam<std::string> {};

TEST_P(Accuracy, FastMatchesReference) {
  Scene sc = makeScene(GetParam());
  FastRenderer fast(sc.grid);
  fast.setTransferFunction(sc.tf);
  for (const View& v : kViews) {
    for (bool shade : {false, true}) {
      Settings s;
      s.width = s.height = 64;
      s.camera = {v.az, v.el, v.roll, 1, 0, 0};
      s.shading = shade;
      Image ref = renderRef(sc, s);
      Camera cam = Camera::make(s.camera, sc.vol.halfExtent(), s.width, s.height);
      std::string tag = GetParam() + "-" + v.label + (shade ? "-shaded" : "");

      const Settings fine = test::convergingSettings(s, shade);  // converges to the reference
      Image img;
      fast.render(fine, cam, img);
      EXPECT_TRUE(test::psnrAtLeast(img, ref, 50, tag + "-fine"));

      // Default settings: every acceleration at its default, step 0.4 L0, ERT 0.99.
      Image def;
      fast.render(s, cam, def);
      EXPECT_TRUE(test::psnrAtLeast(def, ref, 35, tag + "-default"));
    }
  }
}

// Projecting boundary cells only skips samples that are exactly empty: the fast image is
// bitwise the brute-force image at the same settings.
TEST_P(Accuracy, FastEqualsBruteForce) {
  Scene sc = makeScene(GetParam());
  FastRenderer fast(sc.grid);
  fast.setTransferFunction(sc.tf);
  for (const View& v : kViews) {
    Settings s = Settings().withoutAccelerations();
    s.emptySkip = true;
    s.width = s.height = 80;
    s.camera = {v.az, v.el, v.roll, 1.3, 3, -2};
    s.shading = true;
    Camera cam = Camera::make(s.camera, sc.vol.halfExtent(), s.width, s.height);
    Image a, b;
    FrameStats fa = fast.render(s, cam, a);
    s.mode = RenderMode::Brute;
    FrameStats fb = fast.render(s, cam, b);
    EXPECT_TRUE(test::identical(a, b)) << GetParam() << " " << v.label;
    EXPECT_LT(fa.samples, fb.samples) << GetParam() << " " << v.label;
  }
}

INSTANTIATE_TEST_SUITE_P(Builtins, Accuracy, ::testing::Values("efield", "marschner-lobb", "spheres"));

TEST(Determinism, ThreadCountDoesNotChangeTheImage) {
  Scene sc = makeScene("spheres");
  FastRenderer fast(sc.grid);
  fast.setTransferFunction(sc.tf);
  Settings s;
  s.width = 96;
  s.height = 72;
  s.camera = {33, 21, 7, 1.2, 0, 0};
  s.shading = true;
  Camera cam = Camera::make(s.camera, sc.vol.halfExtent(), s.width, s.height);
  Image base;
  s.threads = 1;
  fast.render(s, cam, base);
  for (int t : {2, 7}) {
    s.threads = t;
    Image img;
    fast.render(s, cam, img);
    EXPECT_TRUE(test::identical(base, img)) << t << " threads";
  }
}

}  // namespace
