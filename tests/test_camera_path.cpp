// Camera path files (io/camera_path.h): parse, round trip, and clear errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "io/camera_path.h"
#include "renderer/error.h"
#include "tests/test_util.h"

namespace tcvol {
namespace {

TEST(CameraPath, ParsesFramesCommentsAndBlankLines) {
  std::istringstream in("# a path\n\n10 20 30 1.5 -4 5  # first\n  -10 0 0 2 0 0\n");
  const CameraPath p = CameraPath::parse(in, "test");
  ASSERT_EQ(p.frames.size(), 2u);
  EXPECT_DOUBLE_EQ(p.frames[0].azimuth, 10);
  EXPECT_DOUBLE_EQ(p.frames[0].elevation, 20);
  EXPECT_DOUBLE_EQ(p.frames[0].roll, 30);
  EXPECT_DOUBLE_EQ(p.frames[0].zoom, 1.5);
  EXPECT_DOUBLE_EQ(p.frames[0].panX, -4);
  EXPECT_DOUBLE_EQ(p.frames[0].panY, 5);
  EXPECT_DOUBLE_EQ(p.frames[1].azimuth, -10);
}

TEST(CameraPath, RejectsBadLinesWithTheLineNumber) {
  for (const char* bad : {"1 2 3 4 5", "1 2 3 4 5 6 7", "a b c d e f", "0 0 0 0 0 0", "0 0 0 -1 0 0", "0 0 0 nan 0 0"}) {
    std::istringstream in(std::string("0 0 0 1 0 0\n") + bad + "\n");
    try {
      CameraPath::parse(in, "p.path");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("p.path:2"), std::string::npos) << e.what();
    }
  }
  std::istringstream empty("# nothing\n");
  EXPECT_THROW(CameraPath::parse(empty, "empty"), Error);
  EXPECT_THROW(CameraPath::load("/nonexistent/x.path"), Error);
}

TEST(CameraPath, SaveLoadRoundTrip) {
  CameraParams start;
  start.elevation = 15;
  start.zoom = 1.25;
  start.panX = 7;
  const CameraPath p = CameraPath::orbit(start, 12, 360);
  ASSERT_EQ(p.frames.size(), 12u);
  EXPECT_DOUBLE_EQ(p.frames[3].azimuth, 90);
  const auto file = test::outputDir() / "roundtrip.path";
  p.save(file.string(), "test orbit");
  const CameraPath q = CameraPath::load(file.string());
  ASSERT_EQ(q.frames.size(), p.frames.size());
  for (std::size_t i = 0; i < p.frames.size(); ++i) {
    EXPECT_NEAR(q.frames[i].azimuth, p.frames[i].azimuth, 1e-4);
    EXPECT_NEAR(q.frames[i].elevation, 15, 1e-9);
    EXPECT_NEAR(q.frames[i].zoom, 1.25, 1e-9);
    EXPECT_NEAR(q.frames[i].panX, 7, 1e-9);
  }
  EXPECT_THROW(p.save("/nonexistent-dir/x.path"), Error);
}

TEST(CameraPath, ShippedPathsParse) {
  const std::filesystem::path dir = std::filesystem::path(TCVOL_ASSET_DIR) / "paths";
  int n = 0;
  for (auto& e : std::filesystem::directory_iterator(dir)) {
    if (e.path().extension() != ".path") continue;
    EXPECT_NO_THROW(CameraPath::load(e.path().string())) << e.path();
    ++n;
  }
  EXPECT_GT(n, 0);
}

TEST(CameraPath, BenchPathsByName) {
  EXPECT_EQ(CameraPath::fromSpec("orbit").frames.size(), CameraPath::fromSpec("orbit.path").frames.size());
  const CameraPath six = CameraPath::fromSpec("sixdof.path");
  EXPECT_EQ(six.frames.size(), 240u);
  double zmin = 1e9, zmax = 0, rmax = 0;
  for (auto& c : six.frames) {
    zmin = std::min(zmin, c.zoom);
    zmax = std::max(zmax, c.zoom);
    rmax = std::max(rmax, std::abs(c.roll));
  }
  EXPECT_LT(zmin, 1);  // zooms out and in, and rolls
  EXPECT_GT(zmax, 2);
  EXPECT_GT(rmax, 20);
  EXPECT_THROW(CameraPath::fromSpec("no-such-path"), Error);
}

}  // namespace
}  // namespace tcvol
