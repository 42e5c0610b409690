// The viewer edits the TF while a camera path plays (headless, scripted): the new TF is
// prepared in the background (lod/preparation.h), so no frame is rendered after structures
// built on the render thread (FrameStats.classifyMs stays 0 in every frame), frames keep
// coming while it is prepared, and nothing fails. The frame times against the budget are
// printed, not asserted: they depend on the machine's load.
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/test_util.h"

namespace tcvol {
namespace {

#ifndef TCVOL_HAVE_UI
TEST(ViewerPreparation, Skipped) { GTEST_SKIP() << "built without the viewer (TCVOL_BUILD_UI=OFF)"; }
#else

namespace fs = std::filesystem;

TEST(ViewerPreparation, TfEditWhileAPathPlaysNeverWaitsForPreparation) {
  const fs::path dir = test::outputDir();
  const fs::path ev = dir / "view-tf-orbit.events", state = dir / "view-tf-orbit.json", log = dir / "view-tf-orbit.log";
  fs::remove(state);
  // The TF tab, then two clicks on the TF canvas (each adds a point: a new TF) while the
  // orbit plays.
  std::ofstream(ev) << "2 click @tab.tf 0.5 0.5\n12 click @tf.canvas 0.55 0.1\n24 click @tf.canvas 0.3 0.6\n";
  const double budget = 33;
  const std::string cmd = std::string("'") + TCVOL_BINARY + "' view --headless --size 600x400 --budget 33 --frames 40 --play '" +
                          (fs::path(TCVOL_ASSET_DIR) / "paths" / "orbit.path").string() + "' --events '" + ev.string() +
                          "' --state '" + state.string() + "' > '" + log.string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << cmd;
  std::ifstream in(state);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["error"], "");
  ASSERT_GE(j["tf"].size(), 2u);
  const nlohmann::json& frames = j["frame_log"];
  ASSERT_FALSE(frames.empty());
  int after = 0;
  double worst = 0;
  int over = 0;
  std::ostringstream times;
  for (const auto& f : frames) {
    // Structural: no frame followed TF structures built on the render thread.
    EXPECT_EQ(f["classify_ms"].get<double>(), 0.0) << f.dump();
    const int ui = f["ui_frame"].get<int>();
    const double ms = f["ms"].get<double>();
    if (ui > 12) {
      ++after;
      worst = std::max(worst, ms);
      over += ms > 1.5 * budget;
      times << " " << static_cast<int>(ms + 0.5);
    }
  }
  // Frames came after the last edit (how many depends on how fast the worker delivers the
  // coarsest level against how fast the headless UI loop runs: printed, not asserted).
  EXPECT_TRUE(std::any_of(frames.begin(), frames.end(), [](const nlohmann::json& f) { return f["ui_frame"].get<int>() > 24; }))
      << frames.dump();
  std::printf("%d frames shown in the 27 UI frames after the first TF edit; their ms (budget %.0f):%s\n"
              "worst %.1f ms, %d over 1.5x the budget\n",
              after, budget, times.str().c_str(), worst, over);
}

#endif

}  // namespace
}  // namespace tcvol
