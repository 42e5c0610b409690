// Conservativeness of the projection template: every ray that crosses a non-empty cell gets
// a [Zn, Zf] interval covering the crossing, at every view and sub-pixel phase.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <random>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "renderer/fast_renderer.h"
#include "renderer/reference_renderer.h"
#include "tests/test_util.h"

using namespace tcvol;

namespace {

struct ViewCase {
  double az, el, roll;
};

std::vector<ViewCase> views() {
  std::vector<ViewCase> v = {{0, 0, 0},   {90, 0, 0},  {180, 0, 0}, {0, 90, 0},  {0, -90, 0},   {45, 0, 0},
                             {0, 45, 0},  {45, 45, 0}, {45, 35.26438968, 0},     {30, 0, 45},   {-135, -20, 90}};
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> ang(-180, 180);
  for (int i = 0; i < 12; ++i) v.push_back({ang(rng), ang(rng) / 2, ang(rng)});
  return v;
}

// Brute force: does the ray through pixel (x, y) cross the cell box, and where?
bool crossesCell(const Camera& cam, const Grid& g, int i, int j, int k, int x, int y, double& t0, double& t1) {
  glm::dvec3 o = cam.rayOrigin(x + 0.5, y + 0.5);
  glm::dvec3 lo = g.origin() + glm::dvec3(i, j, k) * g.spacing;
  glm::dvec3 h = 0.5 * g.spacing;
  return intersectBox(o - (lo + h), cam.w, h, t0, t1);
}

TEST(Projection, DepthBuffersCoverEveryCrossingRay) {
  Grid g = test::zeroGrid(7, 6, 5, {1.0, 0.7, 1.6});
  // One bright voxel: its 8 cells are non-empty (and boundary cells).
  g.set(3, 2, 2, 1.f);
  g.summarise();
  auto grid = std::make_shared<Grid>(g);
  FastRenderer fr(grid);
  fr.setTransferFunction(TransferFunction({{0, 1, 1, 1, 0}, {1, 1, 1, 1, 1}}));
  ASSERT_EQ(fr.boundaryCells().nonEmptyCount, 8u);
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> phase(-0.5, 0.5);
  int checked = 0;
  for (const ViewCase& vc : views()) {
    for (int rep = 0; rep < 4; ++rep) {
      CameraParams p{vc.az, vc.el, vc.roll, 2.5 + rep * 0.37, rep ? phase(rng) : 0, rep ? phase(rng) : 0};
      Settings s;
      s.width = 41;
      s.height = 37;
      s.camera = p;
      Camera cam = Camera::make(p, g.halfExtent(), s.width, s.height);
      Image img;
      fr.render(s, cam, img);
      const DepthBuffers& d = fr.depth();
      for (int y = 0; y < s.height; ++y)
        for (int x = 0; x < s.width; ++x)
          for (int c = 0; c < 8; ++c) {
            double t0, t1;
            int ci = 2 + (c & 1), cj = 1 + ((c >> 1) & 1), ck = 1 + (c >> 2);
            if (!crossesCell(cam, g, ci, cj, ck, x, y, t0, t1)) continue;
            ++checked;
            std::size_t idx = static_cast<std::size_t>(y) * s.width + x;
            ASSERT_LE(d.zn[idx], t0 + 1e-9) << "az " << vc.az << " el " << vc.el << " pixel " << x << "," << y;
            ASSERT_GE(d.zf[idx], t1 - 1e-9) << "az " << vc.az << " el " << vc.el << " pixel " << x << "," << y;
          }
    }
  }
  EXPECT_GT(checked, 1000);
}

// Thin features at many views and sub-pixel offsets: the fast image equals the brute-force
// image (so no sample that matters was skipped), and what the reference shows is there.
enum class Feature { Voxel, Sheet, DiagonalLine };

Volume thinVolume(Feature f) {
  const int n = 12;
  Volume v(VoxelType::U8, {n, n, n});
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        bool on = false;
        if (f == Feature::Voxel) on = i == 5 && j == 6 && k == 5;
        if (f == Feature::Sheet) on = j == 6;
        if (f == Feature::DiagonalLine) on = i == j && j == k;
        if (on) v.setRaw(v.index(i, j, k), 255);
      }
  v.updateStatistics();
  return v;
}

class ThinFeatures : public ::testing::TestWithParam<Feature> {};

TEST_P(ThinFeatures, NothingTheReferenceShowsIsMissing) {
  Volume vol = thinVolume(GetParam());
  auto grid = std::make_shared<Grid>(normalisedGrid(vol));
  TransferFunction tf({{0, 1, 1, 1, 0}, {1, 1, 0.8, 0.6, 1}});
  FastRenderer fr(grid);
  fr.setTransferFunction(tf);
  ReferenceRenderer ref(vol);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> phase(-0.5, 0.5);
  int idx = 0;
  for (const ViewCase& vc : views()) {
    Settings s = Settings().withoutAccelerations();
    s.emptySkip = true;  // exact, like the projection: the image must equal brute force
    s.width = s.height = 40;
    s.camera = {vc.az, vc.el, vc.roll, 1.7, phase(rng), phase(rng)};
    s.step = 1.0 / 16;  // the reference's step: only coverage can differ
    s.ert = 1;
    s.shading = (idx++ % 2) == 1;
    Camera cam = Camera::make(s.camera, vol.halfExtent(), s.width, s.height);
    Image fast, brute, reference;
    fr.render(s, cam, fast);
    Settings b = s;
    b.mode = RenderMode::Brute;
    fr.render(b, cam, brute);
    ASSERT_TRUE(test::identical(fast, brute)) << "az " << vc.az << " el " << vc.el;
    Settings r = s;
    r.mode = RenderMode::Reference;
    r.step = 0;
    ref.render(r, cam, tf, reference);
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x)
        if (reference.pixel(x, y)[3] > 0.02f) {
          ASSERT_GT(fast.pixel(x, y)[3], 0.f) << "pixel " << x << "," << y << " az " << vc.az << " el " << vc.el;
        }
  }
}

INSTANTIATE_TEST_SUITE_P(Conservative, ThinFeatures,
                         ::testing::Values(Feature::Voxel, Feature::Sheet, Feature::DiagonalLine));

}  // namespace

// The parallel projection (chunks taken dynamically, one buffer per thread, the partial buffers
// kept from call to call and emptied by the merge) gives the serial projection's buffers bit
// for bit: at several thread counts, across size changes, and after a call that failed
// halfway (its partial buffers left dirty).
TEST(Projection, ParallelChunksEqualTheSerialProjection) {
  test::BuiltinScene sc = test::builtinScene("efield");
  FastRenderer fr(sc.grid);
  fr.setTransferFunction(sc.tf);
  const BoundaryCells& cells = fr.boundaryCells();
  ASSERT_GT(cells.runs.size(), 64u * 16u);  // enough runs for every thread count's chunks
  auto depthOf = [&](const CameraParams& p, int w, int h, int threads) {
    const Camera cam = Camera::make(p, sc.grid->halfExtent(), w, h);
    DepthBuffers d;
    d.reset(w, h);
    projectBoundaryCells(cells, ProjectionTemplate::build(cam, *sc.grid), d, threads);
    return d;
  };
  auto same = [](const DepthBuffers& a, const DepthBuffers& b) {
    return a.width == b.width && a.height == b.height && a.zn.size() == b.zn.size() &&
           std::memcmp(a.zn.data(), b.zn.data(), a.zn.size() * sizeof(float)) == 0 &&
           std::memcmp(a.zf.data(), b.zf.data(), a.zf.size() * sizeof(float)) == 0;
  };
  const CameraParams views[] = {{30, 20, 0, 1.1, 0, 0}, {200, -35, 10, 0.8, 0.3, -0.2}};
  const int sizes[][2] = {{96, 80}, {61, 45}, {96, 80}};
  for (const CameraParams& v : views)
    for (int threads : {2, 3, 7})
      for (const auto& sz : sizes) {
        const DepthBuffers serial = depthOf(v, sz[0], sz[1], 1);
        bool viable = false;
        for (std::size_t i = 0; i < serial.zn.size(); ++i) viable = viable || serial.zn[i] <= serial.zf[i];
        ASSERT_TRUE(viable);
        EXPECT_TRUE(same(serial, depthOf(v, sz[0], sz[1], threads))) << threads << " threads, " << sz[0] << "x" << sz[1];
      }
  // A failed call (an allocation failing in the region) leaves the kept buffers dirty; the
  // next call must not merge what they hold.
  for (const char* region : {"projection", "projection.merge"}) {
    ::setenv("TCVOL_INJECT_BAD_ALLOC", region, 1);
    EXPECT_THROW(depthOf(views[0], 96, 80, 3), std::bad_alloc) << region;
    ::unsetenv("TCVOL_INJECT_BAD_ALLOC");
    EXPECT_TRUE(same(depthOf(views[1], 96, 80, 1), depthOf(views[1], 96, 80, 3))) << "after a failure in " << region;
  }
}
