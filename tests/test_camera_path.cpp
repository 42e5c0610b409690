// Camera path files: format, comments, errors with line numbers, the stored assets.
#include <sstream>

#include <gtest/gtest.h>

#include "lod/camera_path.h"
#include "renderer/error.h"

using namespace tcvol;

namespace {

TEST(CameraPath, ParsesFramesAndSkipsComments) {
  std::istringstream in("# header\n\n10 20 30 1.5 -4 5   # trailing comment\n  0 -90 0 1 0 0\n");
  CameraPath p = CameraPath::parse(in, "t");
  ASSERT_EQ(p.frames.size(), 2u);
  EXPECT_EQ(p.frames[0].azimuth, 10);
  EXPECT_EQ(p.frames[0].elevation, 20);
  EXPECT_EQ(p.frames[0].roll, 30);
  EXPECT_EQ(p.frames[0].zoom, 1.5);
  EXPECT_EQ(p.frames[0].panX, -4);
  EXPECT_EQ(p.frames[0].panY, 5);
  EXPECT_EQ(p.frames[1].elevation, -90);
}

TEST(CameraPath, BadLinesNameTheLine) {
  for (const char* text : {"1 2 3 1 0\n", "1 2 3 1 0 0 7\n", "1 2 3 0 0 0\n", "1 2 nan 1 0 0\n", "a b c d e f\n"}) {
    std::istringstream in(std::string("0 0 0 1 0 0\n") + text);
    try {
      CameraPath::parse(in, "p.path");
      FAIL() << "accepted: " << text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("p.path:2"), std::string::npos) << e.what();
    }
  }
  std::istringstream empty("# only a comment\n");
  EXPECT_THROW(CameraPath::parse(empty, "e"), Error);
  EXPECT_THROW(CameraPath::load("/nonexistent.path"), Error);
}

TEST(CameraPath, SaveLoadRoundTrip) {
  CameraPath p = CameraPath::orbit(7, 15, 1.25);
  p.frames[3].roll = 12.5;
  p.frames[3].panX = -3.25;
  std::string path = ::testing::TempDir() + "orbit-test.path";
  p.save(path);
  CameraPath q = CameraPath::load(path);
  ASSERT_EQ(q.frames.size(), 7u);
  for (std::size_t i = 0; i < 7; ++i) {
    EXPECT_DOUBLE_EQ(q.frames[i].azimuth, p.frames[i].azimuth);
    EXPECT_DOUBLE_EQ(q.frames[i].roll, p.frames[i].roll);
    EXPECT_DOUBLE_EQ(q.frames[i].panX, p.frames[i].panX);
    EXPECT_DOUBLE_EQ(q.frames[i].zoom, 1.25);
  }
}

TEST(CameraPath, StoredPathsLoad) {
  CameraPath orbit = CameraPath::fromSpec("orbit.path");
  EXPECT_EQ(orbit.frames.size(), 120u);
  CameraPath six = CameraPath::fromSpec("sixdof");
  EXPECT_EQ(six.frames.size(), 240u);
  double zmin = 1e9, zmax = 0, rmax = 0;
  for (auto& c : six.frames) {
    zmin = std::min(zmin, c.zoom);
    zmax = std::max(zmax, c.zoom);
    rmax = std::max(rmax, std::abs(c.roll));
  }
  EXPECT_LT(zmin, 1);
  EXPECT_GT(zmax, 2);
  EXPECT_GT(rmax, 20);
}

}  // namespace
