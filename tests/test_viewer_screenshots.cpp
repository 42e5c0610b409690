// Screenshot tests of `tcvol view --headless` (OSMesa): the default scene against a golden
// image, and scripted input driving the panels as a user would. Every run writes its
// screenshot, state JSON and log into the test output folder; a failed image comparison
// adds the golden and a diff there. Golden images change only by scripts/update-golden.sh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <tuple>
#include <sstream>

#include <glm/vec2.hpp>
#include <nlohmann/json.hpp>

#include "io/camera_path.h"
#include "renderer/transfer_function.h"
#include "renderer/image.h"
#include "tests/test_util.h"
#include "tests/viewer_run.h"

namespace tcvol {
namespace {

#ifndef TCVOL_HAVE_UI
TEST(ViewerScreenshot, Skipped) { GTEST_SKIP() << "built without the viewer (TCVOL_BUILD_UI=OFF)"; }
#else

namespace fs = std::filesystem;

using test::centroid;
using test::crop;
using test::readText;
using test::runView;
using test::ViewRun;

ViewRun defaultRun(const std::string& name) { return runView(name, "", "--frames 3"); }

TEST(ViewerScreenshot, DefaultSceneMatchesGolden) {
  const ViewRun r = defaultRun("view-default");
  ASSERT_EQ(r.rc, 0) << r.log;
  const fs::path golden = fs::path(TCVOL_ASSET_DIR) / "golden" / "view-default.png";
  ASSERT_TRUE(fs::exists(golden)) << golden << " is missing: run scripts/update-golden.sh";
  const Image ref = readPng(golden.string());
  ASSERT_EQ(r.shot.width, ref.width);
  ASSERT_EQ(r.shot.height, ref.height);
  // Same machine, same Mesa: identical; elsewhere font rasterisation may differ a little.
  EXPECT_TRUE(test::psnrAtLeast(r.shot, ref, 35.0, "view-default-vs-golden"));
  EXPECT_EQ(r.state["volume"], "builtin:efield");
  EXPECT_EQ(r.state["error"], "");
  // The view is still: the controller refined up to the full-quality frame (level 0, full
  // image sampling, the default settings) and went idle, so the golden is deterministic.
  EXPECT_TRUE(r.state["time_critical"].get<bool>());
  EXPECT_TRUE(r.state["idle"].get<bool>());
  ASSERT_FALSE(r.state["frame_log"].empty());
  const auto& last = r.state["frame_log"].back();
  EXPECT_TRUE(last["final"].get<bool>());
  EXPECT_EQ(last["level"], 0);
  EXPECT_EQ(last["downsample"], 1.0);
}

TEST(ViewerScreenshot, TrackerPadDragMovesTheVolume) {
  // Without the overlays: the centroids are of the volume's image alone.
  const ViewRun base = runView("view-pad-base", "", "--frames 3 --no-overlays");
  // Press the pad's centre, drag right and up: the tracker's x, y become about 0.6, 0.4.
  const ViewRun r = runView("view-pad-drag", "2 drag @tracker.pad 0.5 0.5 0.8 0.3 6\n", "--no-overlays");
  ASSERT_EQ(base.rc, 0) << base.log;
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_NEAR(r.state["tracker"]["x"].get<double>(), 0.6, 0.02);
  EXPECT_NEAR(r.state["tracker"]["y"].get<double>(), 0.4, 0.02);
  const int w = r.state["settings"]["width"], h = r.state["settings"]["height"];
  EXPECT_NEAR(r.state["camera"]["pan_x"].get<double>(), 0.6 * w / 2, 0.02 * w);
  EXPECT_NEAR(r.state["camera"]["pan_y"].get<double>(), -0.4 * h / 2, 0.02 * h);
  // The volume's image moved right and up by about that many pixels.
  const glm::dvec2 c0 = centroid(crop(base.shot, base.state["widgets"]["image"]));
  const glm::dvec2 c1 = centroid(crop(r.shot, r.state["widgets"]["image"]));
  EXPECT_GT(c1.x - c0.x, 0.6 * w / 2 * 0.6) << "image centroid " << c0.x << " -> " << c1.x;
  EXPECT_LT(c1.y - c0.y, -0.4 * h / 2 * 0.6) << "image centroid " << c0.y << " -> " << c1.y;
}

TEST(ViewerScreenshot, BudgetSliderChangesTheShownBudget) {
  const std::string open = "2 click @tab.budget 0.5 0.5\n";
  const ViewRun base = runView("view-budget-base", open + "8 move 0 0\n");
  const ViewRun r = runView("view-budget-drag", open + "6 drag @budget.slider 0.05 0.5 0.3 0.5 4\n");
  ASSERT_EQ(base.rc, 0) << base.log;
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_DOUBLE_EQ(base.state["settings"]["budget_ms"].get<double>(), 33);
  const double budget = r.state["settings"]["budget_ms"];
  EXPECT_NE(budget, 33);
  EXPECT_GE(budget, 1);
  EXPECT_LE(budget, 1000);
  // What the panel prints as the budget is not what it printed before.
  ASSERT_TRUE(r.state["widgets"].contains("budget.value"));
  const Image a = crop(base.shot, base.state["widgets"]["budget.value"]), b = crop(r.shot, r.state["widgets"]["budget.value"]);
  EXPECT_FALSE(test::identical(a, b)) << "the shown budget did not change";
}

// The controller's choices (level, step, image sampling) and their expected errors for the
// interactive frames rendered at `budget`, in order.
struct Choice {
  int level;
  double step, downsample, error;
  auto key() const { return std::make_tuple(level, step, downsample); }
};
std::vector<Choice> choicesAtBudget(const nlohmann::json& log, double budget) {
  std::vector<Choice> out;
  for (const auto& e : log)
    if (e["kind"] == "interactive" && e["budget_ms"].get<double>() == budget)
      out.push_back({e["level"].get<int>(), e["step"].get<double>(), e["downsample"].get<double>(),
                     e["expected_error"].get<double>()});
  return out;
}

// The choice of the last run of `n` frames in a row with one choice (what `wait steady n`
// waited for; frames after it may already differ, the path keeps playing), or nothing.
std::optional<Choice> lastSteady(const std::vector<Choice>& c, std::size_t n) {
  for (std::size_t end = c.size(); end >= n; --end) {
    bool same = true;
    for (std::size_t i = end - n; i < end && same; ++i) same = c[i].key() == c[end - 1].key();
    if (same) return c[end - 1];
  }
  return std::nullopt;
}

// ch2 at 512x512 while a camera path plays (every frame an interactive one), unshaded (the costs this was measured at): at 500 ms the
// controller can afford a fine choice (level 0 at full image sampling takes about 100 ms a
// frame here), at 1 ms nothing fits and it takes the coarse end of the front. The script
// waits for states, not for a count of frames: the levels built, then the choice steady at
// each budget (the same level, step and image sampling for 5 frames in a row), so a loaded
// machine only makes the run longer. Asserts on the choices only, never on timings: the
// small budget's has the larger expected error (the front's order, docs/lod.md).
TEST(ViewerScreenshot, BudgetSliderChangesTheChosenLevel) {
  const fs::path ch2 = "/usr/share/mricron/templates/ch2.nii.gz";
  if (!fs::exists(ch2)) GTEST_SKIP() << ch2 << " is missing (Debian package mricron-data)";
  // A path far longer than the waits take, so the view moves in every frame of the run.
  const fs::path path = test::outputDir() / "view-budget-level.path";
  {
    std::ofstream p(path);
    p << "# tcvol camera path: azimuth elevation roll zoom panX panY (degrees, pixels)\n";
    for (int i = 0; i < 20000; ++i) p << (i * 5) % 360 << " 20 0 1 0 0\n";
  }
  // The panel takes 290 of the 802 pixels: a 512x512 view.
  const std::string events =
      "2 click @tab.budget 0.5 0.5\n"
      "5 wait levels\n"
      "5 wait steady 5\n"
      "6 drag @budget.slider 0.5 0.5 -0.5 0.5 6\n"  // ends left of the slider: 1 ms
      "15 wait steady 5\n"
      "15 quit\n";
  const ViewRun r = runView("view-budget-level", events,
                            "'" + ch2.string() + "' --no-shading --budget 500 --play '" + path.string() + "'", "802x512");
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_EQ(r.state["settings"]["width"], 512);
  EXPECT_EQ(r.state["settings"]["height"], 512);
  EXPECT_DOUBLE_EQ(r.state["settings"]["budget_ms"].get<double>(), 1);
  const std::vector<Choice> large = choicesAtBudget(r.state["frame_log"], 500);
  const std::vector<Choice> small = choicesAtBudget(r.state["frame_log"], 1);
  ASSERT_GE(large.size(), 5u) << r.state["frame_log"].dump();
  ASSERT_GE(small.size(), 5u) << r.state["frame_log"].dump();
  // Each phase settled on one choice for 5 frames (the waits); those are compared.
  const std::optional<Choice> l = lastSteady(large, 5), sm = lastSteady(small, 5);
  ASSERT_TRUE(l && sm) << r.state["frame_log"].dump();
  EXPECT_NE(sm->key(), l->key()) << r.state["frame_log"].dump();
  EXPECT_GT(sm->error, l->error) << r.state["frame_log"].dump();
  // The budget panel shows the chosen level.
  EXPECT_TRUE(r.state["widgets"].contains("budget.choice"));
}

// Time-critical off: the level slider's level, rendered once, then nothing more to do.
TEST(ViewerScreenshot, TimeCriticalOffRendersTheFixedLevel) {
  const ViewRun r = runView("view-fixed-level", "2 click @tab.budget 0.5 0.5\n8 move 0 0\n", "--budget 0 --level 3");
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_FALSE(r.state["time_critical"].get<bool>());
  EXPECT_EQ(r.state["last_frame"]["level"], 3);
  EXPECT_TRUE(r.state["idle"].get<bool>());
  // Switched on by its checkbox: the still view refines to level 0.
  const ViewRun on = runView("view-fixed-level-on", "2 click @tab.budget 0.5 0.5\n5 click @budget.timecritical 0.1 0.5\n10 move 0 0\n",
                             "--budget 0 --level 3");
  ASSERT_EQ(on.rc, 0) << on.log;
  EXPECT_TRUE(on.state["time_critical"].get<bool>());
  EXPECT_EQ(on.state["last_frame"]["level"], 0);
  EXPECT_TRUE(on.state["frame_log"].back()["final"].get<bool>());
}

TEST(ViewerScreenshot, BadFileShowsTheErrorAndKeepsTheVolume) {
  const fs::path bad = test::outputDir() / "not-a-volume.nrrd";
  std::ofstream(bad) << "this is not a volume\n";
  const ViewRun base = defaultRun("view-bad-base");
  const ViewRun r = runView("view-bad-file", "2 click @tab.data 0.5 0.5\n5 click @data.path 0.5 0.5\n9 type \"" +
                                             bad.string() + "\"\n10 key enter\n14 move 0 0\n");
  ASSERT_EQ(base.rc, 0) << base.log;
  ASSERT_EQ(r.rc, 0) << r.log;
  const std::string err = r.state["error"];
  EXPECT_NE(err.find(bad.string()), std::string::npos) << err;
  EXPECT_EQ(r.state["volume"], "builtin:efield");
  // The error is drawn (red text where the widget says) and the old volume still shows.
  ASSERT_TRUE(r.state["widgets"].contains("data.error"));
  const Image e = crop(r.shot, r.state["widgets"]["data.error"]);
  int red = 0;
  for (int i = 0; i < e.width * e.height; ++i)
    if (e.rgba[i * 4] > 0.8f && e.rgba[i * 4 + 1] < 0.6f) ++red;
  EXPECT_GT(red, 20) << "no red error text";
  // The old volume still shows: the image above the status line at the view's foot is the
  // default scene's.
  ASSERT_TRUE(r.state["widgets"].contains("error"));
  nlohmann::json above = r.state["widgets"]["image"];
  above[3] = std::min(above[3].get<double>(), r.state["widgets"]["error"][1].get<double>() - 2);
  EXPECT_TRUE(test::psnrAtLeast(crop(r.shot, above), crop(base.shot, above), 40.0, "view-bad-file-image"));
}

TEST(ViewerScreenshot, TfEditorClickAddsAPointAndChangesTheImage) {
  const ViewRun base = defaultRun("view-tf-base");
  const ViewRun r = runView("view-tf-click", "2 click @tab.tf 0.5 0.5\n6 click @tf.canvas 0.55 0.1\n10 move 0 0\n");
  ASSERT_EQ(base.rc, 0) << base.log;
  ASSERT_EQ(r.rc, 0) << r.log;
  ASSERT_EQ(r.state["tf"].size(), base.state["tf"].size() + 1);
  bool found = false;
  for (auto& p : r.state["tf"])
    if (std::abs(p[0].get<double>() - 0.55) < 0.01 && std::abs(p[4].get<double>() - 0.9) < 0.02) found = true;
  EXPECT_TRUE(found) << r.state["tf"].dump();
  const Image a = crop(base.shot, base.state["widgets"]["image"]), b = crop(r.shot, r.state["widgets"]["image"]);
  EXPECT_FALSE(test::identical(a, b)) << "a new opaque point did not change the image";
}

TEST(ViewerScreenshot, MouseInTheViewRotatesAndZooms) {
  // A left drag to the right turns the volume's front to the right: azimuth goes negative.
  const ViewRun r = runView("view-mouse", "2 drag @view 0.5 0.5 0.7 0.5 5\n12 move @view 0.5 0.5\n13 wheel 2\n");
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_LT(r.state["base_camera"]["azimuth"].get<double>(), -5);
  EXPECT_NEAR(r.state["base_camera"]["elevation"].get<double>(), 0, 1);
  EXPECT_NEAR(r.state["base_camera"]["zoom"].get<double>(), 1.21, 1e-6);
}

TEST(ViewerScreenshot, TfEditorSavesWhatItShows) {
  const fs::path file = test::outputDir() / "view-saved.tf";
  fs::remove(file);
  const ViewRun r = runView("view-tf-save", "2 click @tab.tf 0.5 0.5\n6 click @tf.canvas 0.3 0.5\n10 click @tf.path 0.5 0.5\n"
                                            "13 key ctrl+a\n15 type \"" + file.string() + "\"\n16 click @tf.save 0.5 0.5\n20 move 0 0\n");
  ASSERT_EQ(r.rc, 0) << r.log;
  const TransferFunction saved = TransferFunction::load(file.string());
  ASSERT_EQ(saved.points().size(), r.state["tf"].size());
  for (std::size_t i = 0; i < saved.points().size(); ++i) {
    EXPECT_NEAR(saved.points()[i].v, r.state["tf"][i][0].get<double>(), 1e-5);
    EXPECT_NEAR(saved.points()[i].a, r.state["tf"][i][4].get<double>(), 1e-5);
  }
}

TEST(ViewerScreenshot, ResizeChangesTheRenderSize) {
  const ViewRun r = runView("view-resize", "3 resize 400 300\n6 move 0 0\n");
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_EQ(r.shot.width, 400);
  EXPECT_EQ(r.shot.height, 300);
  // The panels take half of a narrow window; the image is the rest at render scale 1.
  EXPECT_EQ(r.state["settings"]["width"], 200);
  EXPECT_EQ(r.state["settings"]["height"], 300);
  // Frames at the new size were rendered and show something (the last one may be a
  // refinement piece of empty rows).
  const nlohmann::json size = {200, 300};
  EXPECT_EQ(r.state["frame_log"].back()["size"], size);
  bool cast = false;
  for (const auto& e : r.state["frame_log"]) cast |= e["size"] == size && e["cast_pixels"].get<double>() > 0;
  EXPECT_TRUE(cast) << r.state["frame_log"].dump();
  const ViewRun scaled = runView("view-render-scale", "", "--frames 2 --render-scale 0.5");
  ASSERT_EQ(scaled.rc, 0) << scaled.log;
  EXPECT_EQ(scaled.state["settings"]["width"], 120);  // (480 - 240) / 2
  EXPECT_EQ(scaled.state["settings"]["height"], 160);
}

TEST(ViewerScreenshot, StereoKeysSwitchTheMode) {
  const ViewRun r = runView("view-stereo", "2 move @view 0.5 0.5\n3 key 3\n6 move 0 0\n");
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_EQ(r.state["settings"]["stereo"], "side-by-side");
  // Two half-width views: something bright in each half of the image.
  const Image img = crop(r.shot, r.state["widgets"]["image"]);
  double left = 0, right = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) (x < img.width / 2 ? left : right) += img.pixel(x, y)[0] + img.pixel(x, y)[2];
  EXPECT_GT(left, 20);
  EXPECT_GT(right, 20);
  EXPECT_NEAR(left / right, 1, 0.3);
  const glm::dvec2 c = centroid(img);
  EXPECT_NEAR(c.x, img.width / 2.0, img.width * 0.1);
}

// --restore: a session changed by the mouse and the panels (camera, zoom, TF point, shading,
// a fixed level) starts again from its state file with the same session and the same image.
TEST(ViewerScreenshot, RestoreStartsFromTheSavedSession) {
  const ViewRun a = runView("view-restore-a",
                            "2 click @tab.tf 0.5 0.5\n6 click @tf.canvas 0.55 0.1\n10 drag @view 0.5 0.5 0.6 0.45 4\n"
                            "18 move @view 0.5 0.5\n19 wheel 2\n22 move 0 0\n",
                            "-v builtin:spheres --shading --budget 0 --level 1");
  ASSERT_EQ(a.rc, 0) << a.log;
  const std::string saved = (test::outputDir() / "view-restore-a.json").string();
  const ViewRun b = runView("view-restore-b", "", "--frames 3 --restore '" + saved + "'");
  ASSERT_EQ(b.rc, 0) << b.log;
  EXPECT_EQ(b.state["session"], a.state["session"]);
  EXPECT_EQ(b.state["camera"], a.state["camera"]);
  EXPECT_NE(a.state["session"]["settings"]["azimuth"], 0.0);  // the drag turned the base camera
  EXPECT_EQ(b.state["time_critical"], false);
  EXPECT_EQ(b.state["last_frame"]["level"], 1);
  EXPECT_TRUE(test::identical(crop(a.shot, a.state["widgets"]["image"]), crop(b.shot, b.state["widgets"]["image"])));
  // A malformed state file is one line and exit 1, before any window opens.
  const fs::path bad = test::outputDir() / "restore-bad-input.json";
  std::string text = readText(saved);
  text.replace(text.find("\"render_scale\": 1.0", text.find("\"session\"")), 19, "\"render_scale\": 5");
  std::ofstream(bad) << text;
  const ViewRun r = runView("view-restore-bad", "", "--frames 3 --restore '" + bad.string() + "'");
  EXPECT_EQ(r.rc, 1);
  EXPECT_NE(r.log.find("session.render_scale: must lie in [0.05, 1]"), std::string::npos) << r.log;
}

TEST(ViewerScreenshot, CameraPathPlaysAndRecords) {
  const fs::path rec = test::outputDir() / "view-played.path";
  fs::remove(rec);
  const fs::path orbit = fs::path(TCVOL_ASSET_DIR) / "paths" / "orbit.path";
  const ViewRun r = runView("view-path", "", "--frames 6 --play '" + orbit.string() + "' --record '" + rec.string() + "'");
  ASSERT_EQ(r.rc, 0) << r.log;
  const CameraPath played = CameraPath::load(rec.string()), source = CameraPath::load(orbit.string());
  ASSERT_EQ(played.frames.size(), 6u);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(played.frames[i].azimuth, source.frames[i].azimuth, 1e-4);
    EXPECT_NEAR(played.frames[i].elevation, source.frames[i].elevation, 1e-4);
  }
}

TEST(ViewerScreenshot, BadEventsFileFailsWithItsLine) {
  const ViewRun r = runView("view-bad-events", "2 click @tab.tracker 0.5 0.5\n3 fly away\n");
  EXPECT_NE(r.rc, 0);
  EXPECT_NE(r.log.find(":2: unknown action 'fly'"), std::string::npos) << r.log;
  const ViewRun hidden = runView("view-hidden-widget", "2 click @tf.canvas 0.5 0.5\n");
  EXPECT_NE(hidden.rc, 0);
  EXPECT_NE(hidden.log.find("widget 'tf.canvas' is not on screen"), std::string::npos) << hidden.log;
}

TEST(ViewerScreenshot, NoDisplayFallsBackToAHeadlessScreenshot) {
  const fs::path dir = test::outputDir() / "no-display";
  fs::create_directories(dir);
  fs::remove(dir / "tcvol-view.png");
  const std::string cmd = "cd '" + dir.string() + "' && env -u DISPLAY -u WAYLAND_DISPLAY '" + TCVOL_BINARY +
                          "' view --size 320x240 > out.log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << readText(dir / "out.log");
  EXPECT_NE(readText(dir / "out.log").find("no display"), std::string::npos);
  const Image img = readPng((dir / "tcvol-view.png").string());
  EXPECT_EQ(img.width, 320);
  EXPECT_EQ(img.height, 240);
}

#endif

}  // namespace
}  // namespace tcvol
