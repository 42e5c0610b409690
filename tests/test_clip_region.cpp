// The clip region (renderer/clip_region.h): which lattice samples it keeps; two crop boxes
// that meet at X split every ray's samples exactly (the parts composited "over" give the
// uncropped image to float rounding); clipped fast images and LOD levels match the clipped
// reference; a region that keeps everything changes no bit.
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "io/builtin_datasets.h"
#include "lod/lod_renderer.h"
#include "renderer/error.h"
#include "renderer/fast_renderer.h"
#include "renderer/reference_renderer.h"
#include "tests/test_util.h"

using namespace tcvol;

namespace {

ClipRegion cropAxis(int axis, double lo, double hi) {
  ClipRegion r;
  r.lo[axis] = lo;
  r.hi[axis] = hi;
  return r;
}

ClipRegion withPlane(ClipRegion r, glm::dvec3 n, double d) {
  r.planes[r.planeCount++] = {glm::normalize(n), d};
  return r;
}

// Far from every face and plane by more than rounding: contains() and keptSamples() agree.
bool nearAFace(const ClipRegion& r, const glm::dvec3& h, const glm::dvec3& p) {
  for (int a = 0; a < 3; ++a)
    for (double f : {r.lo[a], r.hi[a]})
      if (std::abs(p[a] - (-h[a] + f * 2 * h[a])) < 1e-9) return true;
  for (int k = 0; k < r.planeCount; ++k)
    if (std::abs(glm::dot(r.planes[k].normal, p) + r.planes[k].d) < 1e-9) return true;
  return false;
}

TEST(ClipRegion, KeptSamplesAreThoseInsideTheRegion) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1), f(0, 1);
  const glm::dvec3 h(20, 15, 10);
  int kept = 0, dropped = 0;
  for (int trial = 0; trial < 300; ++trial) {
    ClipRegion r;
    for (int a = 0; a < 3; ++a) {
      const double x = f(rng), y = f(rng);
      r.lo[a] = trial % 3 == 0 ? 0 : std::min(x, y);
      r.hi[a] = trial % 3 == 0 ? 1 : std::max(x, y) + 1e-3;
      r.hi[a] = std::min(r.hi[a], 1.0);
    }
    for (int k = 0; k < trial % 4; ++k) r = withPlane(r, {u(rng), u(rng), u(rng)}, 5 * u(rng));
    glm::dvec3 w(u(rng), u(rng), u(rng));
    if (trial % 5 == 0) w[trial % 3] = 0;  // a ray parallel to a face
    w = glm::normalize(w);
    const glm::dvec3 o(10 * u(rng), 10 * u(rng), 10 * u(rng));
    const double t0 = u(rng) * 40, delta = 0.1 + f(rng);
    const SampleSpan all{-80, 80};
    const SampleSpan s = keptSamples(r, h, o, w, t0, delta, all);
    for (long n = all.first; n <= all.last; ++n) {
      const glm::dvec3 p = o + (t0 + n * delta) * w;
      if (nearAFace(r, h, p)) continue;
      const bool in = n >= s.first && n <= s.last;
      EXPECT_EQ(in, r.contains(p, h)) << "trial " << trial << " n " << n;
      (in ? kept : dropped)++;
    }
  }
  EXPECT_GT(kept, 1000);
  EXPECT_GT(dropped, 1000);
}

// lo..X and X..hi: every sample of every ray in exactly one, also where samples lie exactly
// on the face (an axis-aligned ray stepping by a whole fraction of the extent).
TEST(ClipRegion, BoxesMeetingAtAFacePartitionTheSamples) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1), f(0, 1);
  const glm::dvec3 h(31.5, 12, 7.25);
  for (int trial = 0; trial < 2000; ++trial) {
    const int a = trial % 3;
    const double X = trial % 4 == 0 ? std::round(f(rng) * 8) / 8 : f(rng);
    if (X <= 0 || X >= 1) continue;
    glm::dvec3 w(u(rng), u(rng), u(rng));
    if (trial % 7 == 0) w = glm::dvec3(0), w[a] = trial % 2 ? 1 : -1;  // along the axis
    if (trial % 11 == 0) w[a] = 0;                                      // along the face
    if (glm::length(w) == 0) continue;
    w = glm::normalize(w);
    const glm::dvec3 o(20 * u(rng), 20 * u(rng), 20 * u(rng));
    const double t0 = trial % 7 == 0 ? (-h[a] - o[a]) * w[a] : 30 * u(rng);  // axis rays: sample 0 on the low face
    const double delta = trial % 7 == 0 ? 2 * h[a] / 64 : 0.05 + f(rng);
    const SampleSpan all{-2000, 2000};
    ClipRegion front = cropAxis(a, 0, X), back = cropAxis(a, X, 1);
    if (trial % 3 == 1) {  // the other axes cropped alike in both
      const int b = (a + 1) % 3;
      front.lo[b] = back.lo[b] = 0.2;
      front.hi[b] = back.hi[b] = 0.9;
    }
    ClipRegion whole = front;
    whole.lo[a] = 0;
    whole.hi[a] = 1;
    const SampleSpan sf = keptSamples(front, h, o, w, t0, delta, all), sb = keptSamples(back, h, o, w, t0, delta, all);
    const SampleSpan sw = keptSamples(whole, h, o, w, t0, delta, all);
    for (long n = all.first; n <= all.last; ++n) {
      const int inF = n >= sf.first && n <= sf.last, inB = n >= sb.first && n <= sb.last;
      const int inW = n >= sw.first && n <= sw.last;
      ASSERT_EQ(inF + inB, inW) << "trial " << trial << " n " << n;
    }
  }
}

using Scene = test::BuiltinScene;
Scene makeScene(const std::string& name) { return test::builtinScene(name); }

// Front over back, premultiplied, background black.
Image over(const Image& f, const Image& b) {
  Image out(f.width, f.height);
  for (std::size_t i = 0; i < f.rgba.size(); i += 4)
    for (int c = 0; c < 4; ++c) out.rgba[i + c] = f.rgba[i + c] + (1 - f.rgba[i + 3]) * b.rgba[i + c];
  return out;
}

double maxDiff(const Image& a, const Image& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.rgba.size(); ++i) m = std::max(m, static_cast<double>(std::abs(a.rgba[i] - b.rgba[i])));
  return m;
}

double meanAlpha(const Image& a) {
  double s = 0;
  for (std::size_t i = 3; i < a.rgba.size(); i += 4) s += a.rgba[i];
  return s / (a.rgba.size() / 4);
}

// The mpi split: the volume cut in two crop boxes at X, each part rendered on the whole
// volume's lattice, composited in depth order, is the uncut image to float rounding (without
// early termination, which needs the parts in front; and without adaptive image sampling,
// which interpolates between pixels). Adaptive depth sampling and skipping stay on.
TEST(ClipRegion, CropPartsCompositeToTheWholeImage) {
  Scene sc = makeScene("efield");
  FastRenderer fast(sc.grid);
  fast.setTransferFunction(sc.tf);
  ReferenceRenderer ref(sc.vol);
  struct View {
    double az, el, roll;
  };
  for (const View v : {View{0, 0, 0}, View{90, 0, 0}, View{30, 20, 10}, View{200, -35, 0}}) {
    for (bool optimal : {false, true})
      for (bool shade : {false, true})
        for (int axis = 0; axis < 3; ++axis) {
          Settings s;
          s.width = s.height = 48;
          s.camera = {v.az, v.el, v.roll, 1, 0, 0};
          s.ert = 1;
          s.shading = shade;
          s.optimalInterpolation = optimal;
          // On a voxel layer (samples of the optimal lattice lie on it) and between layers.
          const int n = axis == 0 ? sc.grid->nx : axis == 1 ? sc.grid->ny : sc.grid->nz;
          for (double X : {std::floor((n - 1) * 0.45) / (n - 1), 0.5371}) {
            const Camera cam = Camera::make(s.camera, sc.vol.halfExtent(), s.width, s.height);
            const bool lowFirst = cam.w[axis] > 0;  // the low part is in front on every ray
            Image whole, lo, hi;
            fast.render(s, cam, whole);
            Settings cut = s;
            cut.clip = cropAxis(axis, 0, X);
            fast.render(cut, cam, lo);
            cut.clip = cropAxis(axis, X, 1);
            fast.render(cut, cam, hi);
            const Image sum = lowFirst ? over(lo, hi) : over(hi, lo);
            const std::string tag = "az" + std::to_string(static_cast<int>(v.az)) + (optimal ? " optimal" : " plain") +
                                    (shade ? " shaded" : "") + " axis " + std::to_string(axis) + " X " + std::to_string(X);
            EXPECT_LT(maxDiff(sum, whole), 2e-5) << tag;
            // Both parts hold a good share of the image (a cut through empty space proves nothing).
            EXPECT_GT(meanAlpha(lo), 0.05 * meanAlpha(whole)) << tag;
            EXPECT_GT(meanAlpha(hi), 0.05 * meanAlpha(whole)) << tag;
            if (optimal || shade || axis != 2 || v.az != 30) continue;
            // The reference splits alike (its own lattice, the same rule).
            Settings rs = s;
            rs.mode = RenderMode::Reference;
            rs.step = 0.25;
            Image rw, rl, rh;
            ref.render(rs, cam, sc.tf, rw);
            rs.clip = cropAxis(axis, 0, X);
            ref.render(rs, cam, sc.tf, rl);
            rs.clip = cropAxis(axis, X, 1);
            ref.render(rs, cam, sc.tf, rh);
            EXPECT_LT(maxDiff(lowFirst ? over(rl, rh) : over(rh, rl), rw), 1e-5) << tag << " reference";
          }
        }
  }
}

// A region that keeps every sample (a plane far behind the volume, a crop box of the whole
// extent) gives bitwise the unclipped image.
TEST(ClipRegion, ARegionKeepingEverythingChangesNoBit) {
  Scene sc = makeScene("spheres");
  FastRenderer fast(sc.grid);
  fast.setTransferFunction(sc.tf);
  Settings s;
  s.width = s.height = 64;
  s.camera = {33, 21, 7, 1.2, 0, 0};
  s.shading = true;
  const Camera cam = Camera::make(s.camera, sc.vol.halfExtent(), s.width, s.height);
  Image a, b;
  fast.render(s, cam, a);
  s.clip = withPlane(ClipRegion{}, {1, 2, 3}, 1e6);
  fast.render(s, cam, b);
  EXPECT_TRUE(test::identical(a, b));
}

// A crop box where there is no data, and a plane that keeps nothing: background.
TEST(ClipRegion, ARegionKeepingNothingIsBackground) {
  Scene sc = makeScene("spheres");
  FastRenderer fast(sc.grid);
  fast.setTransferFunction(sc.tf);
  Settings s;
  s.width = s.height = 32;
  s.background[0] = 0.25f;
  s.clip = withPlane(ClipRegion{}, {0, 0, 1}, -1e6);
  const Camera cam = Camera::make(s.camera, sc.vol.halfExtent(), s.width, s.height);
  Image img;
  FrameStats st = fast.render(s, cam, img);
  EXPECT_EQ(st.samples, 0u);
  for (std::size_t i = 0; i < img.rgba.size(); i += 4) {
    ASSERT_EQ(img.rgba[i], 0.25f);
    ASSERT_EQ(img.rgba[i + 3], 0.f);
  }
}

// Clipped fast images against the clipped reference, with the bars of the unclipped
// accuracy tests (tests/test_render_accuracy.cpp): 50 dB at a fine step without early
// termination, 35 dB with every default.
TEST(ClipRegion, ClippedFastMatchesClippedReference) {
  for (const char* name : {"efield", "spheres"}) {
    Scene sc = makeScene(name);
    FastRenderer fast(sc.grid);
    fast.setTransferFunction(sc.tf);
    ReferenceRenderer ref(sc.vol);
    ClipRegion box;
    box.lo = {0.1, 0.25, 0.3};
    box.hi = {0.8, 1, 0.62};
    const ClipRegion oblique = withPlane(ClipRegion{}, {1, -0.6, 0.8}, 0.13 * glm::length(sc.vol.halfExtent()));
    const ClipRegion both = withPlane(box, {-0.3, 1, 0.2}, 0.2 * glm::length(sc.vol.halfExtent()));
    int k = 0;
    for (const ClipRegion& clip : {box, oblique, both}) {
      for (bool shade : {false, true}) {
        Settings s;
        s.width = s.height = 64;
        s.camera = {30, 20, 15, 1, 0, 0};
        s.shading = shade;
        s.clip = clip;
        const Camera cam = Camera::make(s.camera, sc.vol.halfExtent(), s.width, s.height);
        Settings rs = s;
        rs.mode = RenderMode::Reference;
        Image r;
        ref.render(rs, cam, sc.tf, r);
        const std::string tag = std::string("clip-") + name + "-" + std::to_string(k) + (shade ? "-shaded" : "");
        const Settings fine = test::convergingSettings(s, shade);
        Image img;
        fast.render(fine, cam, img);
        EXPECT_TRUE(test::psnrAtLeast(img, r, 50, tag + "-fine"));
        Image def;
        fast.render(s, cam, def);
        EXPECT_TRUE(test::psnrAtLeast(def, r, 35, tag + "-default"));
        // The clip is visible: the clipped reference differs from the unclipped one.
        Settings un = rs;
        un.clip = ClipRegion{};
        un.step = 0.25;
        rs.step = 0.25;
        Image ru, rc;
        ref.render(un, cam, sc.tf, ru);
        ref.render(rs, cam, sc.tf, rc);
        EXPECT_LT(compareImages(rc, ru).psnr, 30) << tag;
      }
      ++k;
    }
  }
}

// The LOD levels clip the same world-space region: against the clipped reference with the
// floors of the unclipped levels (tests/test_lod_renderer.cpp).
TEST(ClipRegion, LodLevelsMatchTheClippedReference) {
  Volume vol = makeBuiltin("efield");
  TransferFunction tf = TransferFunction::fromSpec("efield");
  auto lod = std::make_shared<LodHierarchy>(LodHierarchy::fromVolume(vol));
  LodRenderer r(lod);
  r.setTransferFunction(tf);
  for (bool shade : {false, true}) {
    Settings s;
    s.width = s.height = 64;
    s.camera = {30, 20, 0, 1, 0, 0};
    s.shading = shade;
    s.clip.lo = {0, 0.3, 0};
    s.clip.hi = {0.7, 1, 1};
    s.clip = withPlane(s.clip, {0.5, 0.2, -1}, 2);
    Image ref;
    Settings rs = s;
    rs.mode = RenderMode::Reference;
    ReferenceRenderer(vol).render(rs, Camera::make(rs.camera, vol.halfExtent(), 64, 64), tf, ref);
    const double floorDb[] = {50, 45, 0, 36};
    for (int l : {1, 3}) {
      LodFrame f;
      f.settings = s;
      f.settings.level = l;
      Image img;
      r.render(f, img);
      EXPECT_TRUE(test::psnrAtLeast(img, ref, floorDb[l], "clip-lod-level" + std::to_string(l) + (shade ? "-shaded" : "")));
    }
  }
}

TEST(ClipRegion, BadRegionsAreRefused) {
  ClipRegion r;
  EXPECT_NO_THROW(validateClipRegion(r, "test"));
  r.lo.x = 0.5;
  r.hi.x = 0.5;
  EXPECT_THROW(validateClipRegion(r, "test"), Error);
  r = ClipRegion{};
  r.hi.z = 1.5;
  EXPECT_THROW(validateClipRegion(r, "test"), Error);
  r = ClipRegion{};
  r.planeCount = 1;
  r.planes[0].normal = {0, 0, 2};
  EXPECT_THROW(validateClipRegion(r, "test"), Error);
  EXPECT_THROW(unitNormal({0, 0, 0}), Error);
  EXPECT_THROW(unitNormal({NAN, 0, 1}), Error);
  const glm::dvec3 n = unitNormal({3, 0, 4});
  EXPECT_DOUBLE_EQ(n.x, 0.6);
  EXPECT_EQ(unitNormal(n), n);  // a unit normal keeps its bits
}

}  // namespace
