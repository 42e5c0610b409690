// Still images of the view (view/render_worker.h StillRequest): the rendered image alone,
// offscreen at full quality, at any size; it is the renderer's image at that size.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/viewer_run.h"

namespace tcvol {
namespace {

#ifdef TCVOL_HAVE_UI

namespace fs = std::filesystem;

TEST(ViewerStill, AnImageAtTwiceTheSizeIsTheRenderersImage) {
  const fs::path dir = test::outputDir();
  const fs::path still = dir / "view-still-2x.png", ref = dir / "view-still-ref.png";
  fs::remove(still);
  // Turned a little, so the camera is not the default one.
  const test::ViewRun r = test::runView("view-still", "2 key right\n5 image \"" + still.string() + "\" 2\n8 move 0 0\n");
  ASSERT_EQ(r.rc, 0) << r.log;
  const int w = r.state["settings"]["width"], h = r.state["settings"]["height"];
  const Image img = readPng(still.string());
  ASSERT_EQ(img.width, 2 * w);
  ASSERT_EQ(img.height, 2 * h);
  EXPECT_NE(r.state["message"].get<std::string>().find("saved"), std::string::npos) << r.state["message"];
  // `tcvol render` of the same view at that size, with the viewer's defaults (shading on,
  // the window from the data).
  const std::string window = std::to_string(r.state["value_window"][0].get<double>()) + "," +
                             std::to_string(r.state["value_window"][1].get<double>());
  const std::string cmd = std::string("'") + TCVOL_BINARY + "' render -v builtin:efield --size " + std::to_string(2 * w) + "x" +
                          std::to_string(2 * h) + " --azimuth 5 --shading --window " + window + " --out '" + ref.string() + "' > '" +
                          (dir / "view-still-ref.log").string() + "' 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << test::readText(dir / "view-still-ref.log");
  EXPECT_TRUE(test::identical(img, readPng(ref.string()))) << "the 2x image is not the renderer's";
  // The shown frame is untouched: nothing was rendered for the view after the image.
  for (const auto& e : r.state["frame_log"]) EXPECT_LT(e["ui_frame"].get<int>(), 5);
}

#endif

}  // namespace
}  // namespace tcvol
