// Rendering the levels: opacity refers to the original L0 at every level, coarse levels stay
// close to the reference, coarse image sampling maps pixel centres right, row pieces compose
// into exactly the full frame.
#include <cmath>
#include <memory>
#include <tuple>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "io/builtin_datasets.h"
#include "lod/lod_renderer.h"
#include "renderer/error.h"
#include "renderer/reference_renderer.h"
#include "tests/test_util.h"

using namespace tcvol;

namespace {

std::shared_ptr<LodHierarchy> hierarchyOf(const Volume& vol) {
  return std::make_shared<LodHierarchy>(LodHierarchy::fromVolume(vol));
}

// A slab of constant value: every level holds the same constant, so a ray through it must
// accumulate the same opacity 1 - (1 - a)^(length / L0) whatever the level's voxel size.
TEST(LodRenderer, OpacityRefersToTheOriginalL0AtEveryLevel) {
  auto g = std::make_shared<Grid>(Grid::zeros(40, 40, 40, {1, 1, 1}));
  for (std::size_t i = 0; i < g->voxelCount(); ++i) g->set(i, 0.5f);
  g->summarise();
  auto lod = std::make_shared<LodHierarchy>(g);
  ASSERT_GT(lod->levelCount(), 4);
  LodRenderer r(lod);
  r.setTransferFunction(TransferFunction({{0, 1, 1, 1, 0.05}, {1, 1, 1, 1, 0.05}}));
  Settings s;
  s.width = s.height = 9;
  s.ert = 1;
  s.camera.zoom = 4;  // the centre rays cross the whole slab along z
  const double length = 39;  // world length of the centre ray inside the box
  const double expected = 1 - std::pow(1 - 0.05, length);
  for (int l : {0, 2, 4}) {
    LodFrame f;
    f.settings = s;
    f.settings.level = l;
    Image img;
    r.render(f, img);
    EXPECT_NEAR(img.pixel(4, 4)[3], expected, 5e-3) << "level " << l;
  }
}

TEST(LodRenderer, CoarseLevelsStayCloseToTheReference) {
  Volume vol = makeBuiltin("efield");
  TransferFunction tf = TransferFunction::fromSpec("efield");
  auto lod = hierarchyOf(vol);
  LodRenderer r(lod);
  r.setTransferFunction(tf);
  Settings s;
  s.width = s.height = 64;
  s.camera = {30, 20, 0, 1, 0, 0};
  Image ref;
  Settings rs = s;
  rs.mode = RenderMode::Reference;
  ReferenceRenderer(vol).render(rs, Camera::make(rs.camera, vol.halfExtent(), 64, 64), tf, ref);
  double last = 1e9;
  for (int l : {0, 1, 3, 6}) {
    LodFrame f;
    f.settings = s;
    f.settings.level = l;
    Image img;
    FrameStats st = r.render(f, img);
    EXPECT_EQ(st.level, l);
    const double psnr = compareImages(img, ref).psnr;
    // Measured at 256^2: 61, 57, 43, 30 dB; the error grows with the level.
    const double floorDb[] = {50, 45, 0, 36, 0, 0, 24};
    EXPECT_TRUE(test::psnrAtLeast(img, ref, floorDb[l], "lod-efield-level" + std::to_string(l)));
    EXPECT_LT(psnr, last + 0.5) << "level " << l;
    last = psnr;
  }
}

TEST(LodRenderer, DownsampledCameraMapsPixelCentres) {
  Camera full = Camera::make({20, 10, 5, 1.3, 7, -3}, {10, 8, 6}, 101, 64);
  for (double d : {1.5, 2.0, 3.0}) {
    Camera c = downsampledCamera(full, d);
    EXPECT_EQ(c.width, static_cast<int>(std::ceil(101 / d)));
    EXPECT_GE(c.width * d, 101);
    for (double xs : {0.5, 3.5, 10.5})
      for (double ys : {0.5, 7.5}) {
        glm::dvec3 a = c.rayOrigin(xs, ys), b = full.rayOrigin(xs * d, ys * d);
        EXPECT_NEAR(glm::length(a - b), 0, 1e-9);
      }
  }
  Camera rows = rowRangeCamera(full, 10, 30);
  EXPECT_EQ(rows.height, 20);
  EXPECT_NEAR(glm::length(rows.rayOrigin(5.5, 0.5) - full.rayOrigin(5.5, 10.5)), 0, 1e-12);
}

TEST(LodRenderer, PiecesComposeIntoTheFullFrame) {
  Volume vol = makeBuiltin("spheres");
  auto lod = hierarchyOf(vol);
  LodRenderer r(lod);
  r.setTransferFunction(TransferFunction::fromSpec("spheres"));
  LodFrame f;
  f.settings.width = 57;
  f.settings.height = 43;
  f.settings.camera = {33, 21, 7, 1.2, 2, -1};
  f.settings.shading = true;
  struct Piece {
    double p0, p1;
    int y0, y1;
  };
  for (int level : {0, 2}) {
    f.settings.level = level;
    Image whole, pieces(57, 43);
    FrameStats ws = r.render(f, whole);
    std::uint64_t cells = 0, samples = 0;
    for (Piece q : {Piece{0, 0.3, 0, 0}, Piece{0.3, 0.31, 0, 0}, Piece{0.31, 1, 0, 17}, Piece{0, 0, 17, 18}, Piece{0, 0, 18, 43}}) {
      LodFrame p = f;
      p.piece = true;
      p.projectBegin = q.p0;
      p.projectEnd = q.p1;
      p.rowBegin = q.y0;
      p.rowEnd = q.y1;
      FrameStats st = r.render(p, pieces);
      cells += st.boundaryCells;
      samples += st.samples;
    }
    EXPECT_TRUE(test::identical(whole, pieces)) << "level " << level;
    EXPECT_EQ(cells, ws.boundaryCells);  // every cell projected once
    EXPECT_EQ(samples, ws.samples);
  }
}

// Stereo refines both eyes piece by piece, interleaved: each slot keeps its own frame.
TEST(LodRenderer, TwoSlotsRenderTwoFramesInInterleavedPieces) {
  LodRenderer r(hierarchyOf(makeBuiltin("spheres")));
  r.setTransferFunction(TransferFunction::fromSpec("spheres"));
  LodFrame eye[2];
  for (int e = 0; e < 2; ++e) {
    eye[e].settings.width = 40;
    eye[e].settings.height = 30;
    eye[e].settings.level = 1;
    eye[e].settings.camera = {e == 0 ? -3.0 : 3.0, 15, 0, 1.1, 0, 0};
  }
  Image whole[2], pieces[2];
  for (int e = 0; e < 2; ++e) {
    r.render(eye[e], whole[e]);
    pieces[e] = Image(40, 30);
  }
  for (auto [p0, p1, y0, y1] : {std::tuple{0.0, 0.5, 0, 0}, std::tuple{0.5, 1.0, 0, 12}, std::tuple{0.0, 0.0, 12, 30}})
    for (int e = 0; e < 2; ++e) {
      LodFrame p = eye[e];
      p.piece = true;
      p.projectBegin = p0;
      p.projectEnd = p1;
      p.rowBegin = y0;
      p.rowEnd = y1;
      r.render(p, pieces[e], e);
    }
  for (int e = 0; e < 2; ++e) EXPECT_TRUE(test::identical(whole[e], pieces[e])) << "eye " << e;
  EXPECT_THROW(r.render(eye[0], pieces[0], LodRenderer::kPieceSlots), Error);
}

TEST(LodRenderer, PiecesOutOfOrderAreErrors) {
  LodRenderer r(hierarchyOf(makeBuiltin("efield")));
  LodFrame f;
  f.settings.width = f.settings.height = 16;
  f.piece = true;
  Image img;
  f.rowEnd = 8;
  EXPECT_THROW(r.render(f, img), Error);  // rows before any projection
  f.projectEnd = 0.5;
  EXPECT_THROW(r.render(f, img), Error);  // rows before the projection is complete
  LodFrame next = f;
  next.projectBegin = 0.7;
  next.projectEnd = 1;
  next.rowEnd = 0;
  EXPECT_THROW(r.render(next, img), Error);  // a gap in the projection
  next.projectBegin = 0.5;
  next.settings.camera.azimuth = 10;
  EXPECT_THROW(r.render(next, img), Error);  // another frame
  next.settings.camera.azimuth = 0;
  EXPECT_NO_THROW(r.render(next, img));
  f.projectBegin = f.projectEnd = 0;
  EXPECT_NO_THROW(r.render(f, img));
  f.downsample = 2;
  EXPECT_THROW(r.render(f, img), Error);
}

TEST(LodRenderer, CoarseImageSamplingIsCloseOnSmoothData) {
  Volume vol = makeBuiltin("efield");
  auto lod = hierarchyOf(vol);
  LodRenderer r(lod);
  r.setTransferFunction(TransferFunction::fromSpec("efield"));
  LodFrame f;
  f.settings.width = f.settings.height = 128;
  Image full, coarse;
  r.render(f, full);
  f.downsample = 2;
  FrameStats st = r.render(f, coarse);
  ASSERT_EQ(coarse.width, 128);
  EXPECT_TRUE(test::psnrAtLeast(coarse, full, 40, "lod-downsample2"));
  f.downsample = 1.5;
  FrameStats st15 = r.render(f, coarse);
  EXPECT_LT(st.castPixels, st15.castPixels);
}

TEST(LodRenderer, TransferFunctionReachesEveryLevel) {
  Volume vol = makeBuiltin("marschner-lobb");
  LodRenderer r(hierarchyOf(vol));
  r.setTransferFunction(TransferFunction({{0, 0, 0, 0, 0}, {0.5, 0, 0, 0, 0}, {0.51, 1, 1, 1, 0.5}, {1, 1, 1, 1, 0.5}}));
  auto a = r.levelInfo();
  r.setTransferFunction(TransferFunction({{0, 0, 0, 0, 0}, {0.2, 0, 0, 0, 0}, {0.21, 1, 1, 1, 0.5}, {1, 1, 1, 1, 0.5}}));
  auto b = r.levelInfo();
  ASSERT_EQ(a.size(), b.size());
  int differ = 0;
  for (std::size_t l = 0; l < a.size(); ++l) differ += a[l].boundaryCells != b[l].boundaryCells;
  EXPECT_GE(differ, static_cast<int>(a.size()) - 2);
  EXPECT_GT(r.memoryBytes(), r.hierarchy().gridBytes());
  EXPECT_DOUBLE_EQ(b.back().diagonal, b.front().diagonal);
}

TEST(LodRenderer, BadRequestsAreErrors) {
  LodRenderer r(hierarchyOf(makeBuiltin("efield")));
  LodFrame f;
  f.settings.width = f.settings.height = 16;
  Image img;
  f.settings.level = r.levelCount();
  EXPECT_THROW(r.render(f, img), Error);
  f.settings.level = 0;
  f.downsample = 0.5;
  EXPECT_THROW(r.render(f, img), Error);
  f.downsample = 1;
  f.settings.mode = RenderMode::Reference;
  EXPECT_THROW(r.render(f, img), Error);
}

}  // namespace
