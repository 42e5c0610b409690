// The renderer interface: FastFrames, ReferenceFrames and LodFrames give exactly the images
// of the renderers they wrap, with the camera made from Settings alone.
#include <gtest/gtest.h>

#include <memory>

#include "io/volume_io.h"
#include "lod/lod_frames.h"
#include "renderer/error.h"
#include "renderer/frame_renderer.h"
#include "renderer/grid.h"
#include "tests/test_util.h"

using namespace tcvol;

namespace {

struct Fixture {
  Volume vol = loadVolume("builtin:spheres", {});
  TransferFunction tf = TransferFunction::fromSpec("spheres");
  Settings s;
  Fixture() {
    s.width = 48;
    s.height = 40;
    s.camera.azimuth = 35;
    s.camera.elevation = 20;
    s.shading = true;
    s.threads = 2;
  }
  Camera camera() const { return Camera::make(s.camera, vol.halfExtent(), s.width, s.height); }
};

TEST(FrameRenderer, FastFramesIsTheFastRenderer) {
  Fixture sc;
  FastRenderer direct(std::make_shared<Grid>(normalisedGrid(sc.vol)));
  direct.setTransferFunction(sc.tf);
  Image want, got;
  direct.render(sc.s, sc.camera(), want);
  FastFrames frames(sc.vol, sc.tf);
  const FrameStats st = frames.render(sc.s, got);
  EXPECT_TRUE(test::identical(got, want));
  EXPECT_EQ(st.boundaryCells, direct.boundaryCells().cellCount);
  EXPECT_GT(st.boundaryCells, 0u);
}

TEST(FrameRenderer, ReferenceFramesIsTheReferenceRenderer) {
  Fixture sc;
  sc.s.mode = RenderMode::Reference;
  sc.s.width = sc.s.height = 16;
  ReferenceRenderer direct(sc.vol);
  Image want, got;
  direct.render(sc.s, sc.camera(), sc.tf, want);
  ReferenceFrames frames(sc.vol, sc.tf);
  frames.render(sc.s, got);
  EXPECT_TRUE(test::identical(got, want));
}

TEST(FrameRenderer, LodFramesRendersTheFixedLevelAndRejectsOneItLacks) {
  Fixture sc;
  LodSession session(sc.vol, sc.tf, sc.s);
  ASSERT_GT(session.hierarchy().levelCount(), 2);
  LodFrames frames(session);
  for (int level : {0, 2}) {
    Settings s = sc.s;
    s.level = level;
    LodFrame f;
    f.settings = s;
    Image want, got;
    session.renderer().render(f, want);
    const FrameStats st = frames.render(s, got);
    EXPECT_TRUE(test::identical(got, want)) << "level " << level;
    EXPECT_EQ(st.level, level);
  }
  Settings bad = sc.s;
  bad.level = session.hierarchy().levelCount();
  Image img;
  EXPECT_THROW(frames.render(bad, img), Error);
}

TEST(FrameRenderer, LodFramesUnderABudgetAsksTheController) {
  Fixture sc;
  sc.s.budgetMs = 1000;
  LodSession session(sc.vol, sc.tf, sc.s);
  LodFrames frames(session);
  Image img;
  const FrameStats st = frames.render(sc.s, img);
  EXPECT_GT(st.predictedMs, 0);  // planned by the controller
  EXPECT_EQ(img.width, sc.s.width);
  EXPECT_EQ(img.height, sc.s.height);
}

}  // namespace
