// The idle full-quality frame stays: what does not change the image (a tab click, a button,
// a screenshot, hovering, a click in the view without a drag) never restarts refinement
// (docs/viewer.md, "Frames"). Headless runs (tests/viewer_run.h).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "tests/viewer_run.h"

namespace tcvol {
namespace {

#ifdef TCVOL_HAVE_UI

namespace fs = std::filesystem;
using test::crop;
using test::runView;
using test::ViewRun;

// Frames the UI showed at or after UI frame `from`.
int framesShownFrom(const nlohmann::json& state, int from) {
  int n = 0;
  for (const auto& e : state["frame_log"]) n += e["ui_frame"].get<int>() >= from;
  return n;
}

TEST(ViewerIdle, PanelClicksScreenshotsAndHoverKeepTheIdleFrame) {
  const fs::path dir = test::outputDir();
  const fs::path a = dir / "view-idle-a.png", b = dir / "view-idle-b.png", c = dir / "view-idle-c.png";
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().rfind("tcvol-view-", 0) == 0) fs::remove(e.path());
  const ViewRun r = runView("view-idle",
                            "4 screenshot \"" + a.string() + "\"\n"
                            "5 click @tab.budget 0.5 0.5\n"   // a tab
                            "9 click @tab.view 0.5 0.5\n"
                            "13 click @view.screenshot 0.5 0.5\n"  // the screenshot button
                            "16 move @view 0.1 0.1\n"            // off the button: no tooltip
                            "17 screenshot \"" + b.string() + "\"\n"
                            "18 move @view 0.3 0.3\n"          // hovering the view
                            "19 move @view 0.6 0.4\n"
                            "20 click @view 0.5 0.5\n"         // a click without a drag
                            "24 key p\n"                        // the screenshot key
                            "28 screenshot \"" + c.string() + "\"\n");
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_TRUE(r.state["idle"].get<bool>());
  ASSERT_FALSE(r.state["frame_log"].empty());
  EXPECT_TRUE(r.state["frame_log"].back()["final"].get<bool>());
  // Nothing was rendered after the first click: the full-quality frame shown at frame 4 stayed.
  EXPECT_EQ(framesShownFrom(r.state, 5), 0) << r.state["frame_log"].dump();
  // The image above the status lines at the view's foot (they say what was saved).
  nlohmann::json rect = r.state["widgets"]["image"];
  ASSERT_TRUE(r.state["widgets"].contains("message"));
  rect[3] = std::min(rect[3].get<double>(), r.state["widgets"]["message"][1].get<double>() - 2);
  const Image ia = crop(readPng(a.string()), rect), ib = crop(readPng(b.string()), rect), ic = crop(readPng(c.string()), rect);
  EXPECT_TRUE(test::identical(ia, ib)) << "a tab click or the screenshot button changed the image";
  EXPECT_TRUE(test::identical(ia, ic)) << "hovering, a click or P changed the image";
}

#endif

}  // namespace
}  // namespace tcvol
