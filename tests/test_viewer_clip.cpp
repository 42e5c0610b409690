// The viewer's clip tab (ui/clip_panel.h), driven by scripted input: a crop slider changes the
// image, and the full-quality image of a cropped view is `tcvol render --crop` of it bit for
// bit; a plane moved by Ctrl+drag in the view; the projection mode; the state file carries the
// region and --restore brings it back.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>

#include "tests/viewer_run.h"

namespace tcvol {
namespace {

#ifdef TCVOL_HAVE_UI

namespace fs = std::filesystem;

std::string exact(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// `tcvol render` of the viewer's session (camera default, the viewer's shading and window).
Image renderLikeTheViewer(const test::ViewRun& r, const std::string& name, const std::string& flags) {
  const fs::path dir = test::outputDir();
  const fs::path out = dir / (name + ".png");
  const int w = r.state["settings"]["width"], h = r.state["settings"]["height"];
  const std::string window = exact(r.state["value_window"][0].get<double>()) + "," + exact(r.state["value_window"][1].get<double>());
  const std::string cmd = std::string("'") + TCVOL_BINARY + "' render -v builtin:efield --size " + std::to_string(w) + "x" +
                          std::to_string(h) + " --shading --window " + window + " " + flags + " --out '" + out.string() + "' > '" +
                          (dir / (name + ".log")).string() + "' 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << test::readText(dir / (name + ".log"));
  return readPng(out.string());
}

std::string cropFlag(const nlohmann::json& clip) {
  std::string s = "--crop ";
  for (int a = 0; a < 3; ++a)
    s += (a ? "," : "") + exact(clip["lo"][a].get<double>()) + ":" + exact(clip["hi"][a].get<double>());
  for (const auto& p : clip["planes"])
    s += " --clip-plane " + exact(p[0].get<double>()) + "," + exact(p[1].get<double>()) + "," + exact(p[2].get<double>()) + "," +
         exact(p[3].get<double>());
  return s;
}

TEST(ViewerClip, ACropSliderCutsTheImageAndItIsTheRenderersImage) {
  const fs::path dir = test::outputDir();
  const fs::path base = dir / "view-clip-base.png", still = dir / "view-clip-still.png";
  fs::remove(base);
  fs::remove(still);
  // The z crop's upper end dragged from the right end to about a third.
  const test::ViewRun r = test::runView("view-clip-crop",
                                        "3 wait idle\n4 image \"" + base.string() + "\" 1\n6 drag @clip.z.hi 0.97 0.5 0.35 0.5 6\n"
                                        "16 wait idle\n17 image \"" + still.string() + "\" 1\n20 move 0 0\n",
                                        "--panel clip");
  ASSERT_EQ(r.rc, 0) << r.log;
  const nlohmann::json clip = r.state["session"]["settings"]["clip"];
  const double hiZ = clip["hi"][2].get<double>();
  EXPECT_LT(hiZ, 0.6) << clip.dump();
  EXPECT_GT(hiZ, 0.05) << clip.dump();
  EXPECT_EQ(clip["lo"], nlohmann::json({0.0, 0.0, 0.0}));
  EXPECT_EQ(clip["hi"][0], 1.0);
  const Image a = readPng(base.string()), b = readPng(still.string());
  EXPECT_LT(compareImages(a, b).psnr, 30) << "the crop did not change the image";
  // The uncut and the cut image are the renderer's, with the same crop.
  EXPECT_TRUE(test::identical(a, renderLikeTheViewer(r, "view-clip-base-ref", "")));
  EXPECT_TRUE(test::identical(b, renderLikeTheViewer(r, "view-clip-still-ref", cropFlag(clip)))) << cropFlag(clip);
}

TEST(ViewerClip, APlaneMovesWithCtrlDragAndTheProjectionModeApplies) {
  const fs::path dir = test::outputDir();
  const fs::path still = dir / "view-clip-plane-still.png";
  fs::remove(still);
  // Plane 1 on (normal +x through the centre), its "z" preset, then Ctrl+drag up in the view
  // (keeps more), then MIP.
  const test::ViewRun r = test::runView("view-clip-plane",
                                        "3 click @clip.plane1.on 0.1 0.5\n7 click @clip.plane1.z 0.5 0.2\n"
                                        "11 drag ctrl+left @view 0.7 0.6 0.7 0.5 5\n20 click @clip.mip 0.2 0.5\n"
                                        "30 wait idle\n31 image \"" + still.string() + "\" 1\n34 move 0 0\n",
                                        "--panel clip");
  ASSERT_EQ(r.rc, 0) << r.log;
  const nlohmann::json s = r.state["session"]["settings"];
  ASSERT_EQ(s["clip"]["planes"].size(), 1u) << s["clip"].dump();
  const nlohmann::json p = s["clip"]["planes"][0];
  EXPECT_EQ(p[0], 0.0);
  EXPECT_EQ(p[1], 0.0);
  EXPECT_EQ(p[2], 1.0);
  // A tenth of the view's height up: a fifth of the half diagonal, more kept.
  const double reach = std::sqrt(3.0) * 0.5 * (r.state["dims"][0].get<double>() - 1);  // efield: a cube of unit spacing
  EXPECT_NEAR(p[3].get<double>(), 0.1 * 2 * reach, 0.02 * reach) << p.dump();
  EXPECT_EQ(s["composite"], "mip") << r.log;
  // The camera never turned: the drag went to the plane.
  EXPECT_EQ(r.state["base_camera"]["azimuth"], 0.0);
  EXPECT_EQ(r.state["base_camera"]["elevation"], 0.0);
  EXPECT_TRUE(test::identical(readPng(still.string()), renderLikeTheViewer(r, "view-clip-plane-ref", cropFlag(s["clip"]) + " --composite mip")));
}

TEST(ViewerClip, TheStateFileCarriesTheRegion) {
  const test::ViewRun a = test::runView("view-clip-state-a", "", "--frames 3 --crop 0.1:0.9,0:0.75,0.2:1 --clip-plane 1,1,0,2.5 --composite minip");
  ASSERT_EQ(a.rc, 0) << a.log;
  const nlohmann::json clip = a.state["session"]["settings"]["clip"];
  EXPECT_EQ(clip["lo"], nlohmann::json({0.1, 0.0, 0.2}));
  EXPECT_EQ(clip["hi"], nlohmann::json({0.9, 0.75, 1.0}));
  ASSERT_EQ(clip["planes"].size(), 1u);
  EXPECT_DOUBLE_EQ(clip["planes"][0][0].get<double>(), std::sqrt(0.5));
  EXPECT_EQ(clip["planes"][0][3], 2.5);
  const fs::path saved = test::outputDir() / "view-clip-state-a.json";
  const test::ViewRun b = test::runView("view-clip-state-b", "", "--frames 3 --restore '" + saved.string() + "'");
  ASSERT_EQ(b.rc, 0) << b.log;
  EXPECT_EQ(b.state["session"]["settings"]["clip"], clip);
  EXPECT_EQ(b.state["session"]["settings"]["composite"], "minip");
}

#endif

}  // namespace
}  // namespace tcvol
