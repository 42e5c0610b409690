// The viewer's render worker (view/render_worker.h) without a window: jobs in, frames out,
// and the change signal: a settings change the UI reports always reaches the renderer.
#include <gtest/gtest.h>

#include <memory>
#include <mutex>
#include <vector>

#include "renderer/transfer_function.h"
#include "tests/render_worker_fixture.h"
#include "tests/settings_fields.h"
#include "view/render_worker.h"
#include "view/scene.h"

using namespace tcvol;
using namespace tcvol::test;
using tcvol::ui::RenderedFrame;
using tcvol::ui::RenderJob;
using tcvol::ui::RenderWorker;

namespace {

constexpr double kWait = kWorkerWait;

TEST(RenderWorker, RendersTheFirstJobAtItsSize) {
  WorkerFixture w;
  const RenderedFrame f = w.run(w.base);
  EXPECT_EQ(f.jobId, 1u);
  EXPECT_EQ(f.width, 40);
  EXPECT_EQ(f.height, 32);
  EXPECT_EQ(f.rgba8.size(), 40u * 32u * 4u);
  EXPECT_TRUE(f.final);  // level 0 without a budget: the full-quality frame
  EXPECT_GT(f.stats.castPixels, 0u);
  EXPECT_TRUE(w.worker->waitSettled(kWait));
  const auto info = w.worker->scene();
  EXPECT_TRUE(info.idle);
  EXPECT_EQ(info.errorVersion, 0u);
  EXPECT_GT(info.levels, 1);
}

TEST(RenderWorker, AnUnchangedJobRendersNothingNew) {
  WorkerFixture w;
  const RenderedFrame first = w.run(w.base);
  EXPECT_FALSE(first.rgba8.empty());
  RenderJob same = w.base;
  same.interacting = false;
  EXPECT_TRUE(ui::sameRequest(same, w.last));
  const RenderedFrame second = w.run(same);  // sent anyway: the worker must not render it again
  EXPECT_TRUE(second.rgba8.empty());
  EXPECT_EQ(second.seq, 0u);
}

TEST(RenderWorker, EverySettingsChangeReachesTheRenderer) {
  WorkerFixture w;
  w.run(w.base);
  for (int k = 0; k < kSettingsFields; ++k) {
    std::string name;
    RenderJob changed = w.base;
    changed.settings = withFieldChanged(w.base.settings, k, &name);
    // The viewer's side: the job is not the one sent before, so it is sent.
    EXPECT_FALSE(ui::sameRequest(changed, w.last)) << name;
    // The worker's side: it renders the job (a frame of that job comes out).
    const RenderedFrame f = w.run(changed);
    EXPECT_EQ(f.jobId, w.last.id) << name;
    EXPECT_FALSE(f.rgba8.empty()) << name;
    // And back to the base, which is again a change.
    EXPECT_EQ(w.run(w.base).jobId, w.last.id) << name;
  }
  EXPECT_EQ(w.worker->scene().errorVersion, 0u) << w.worker->scene().error;
}

TEST(RenderWorker, TheSignalCoversTheTfTheVolumeAndInteraction) {
  RenderJob a;
  a.id = 1;
  RenderJob b = a;
  b.id = 2;  // the id is a label, not a change
  EXPECT_TRUE(ui::sameRequest(a, b));
  b.tfVersion = 1;
  EXPECT_FALSE(ui::sameRequest(a, b));
  b = a;
  b.volumeVersion = 1;
  EXPECT_FALSE(ui::sameRequest(a, b));
  b = a;
  b.interacting = true;
  EXPECT_FALSE(ui::sameRequest(a, b));
}

TEST(RenderWorker, TheBudgetAloneKeepsTheImageAndTheLevelCountsOnlyWithoutOne) {
  Settings a, b;
  a.budgetMs = 33;
  b.budgetMs = 10;
  b.level = 3;  // the controller picks the level under a budget
  EXPECT_TRUE(ui::sameImage(a, b));
  a.budgetMs = b.budgetMs = 0;
  EXPECT_FALSE(ui::sameImage(a, b));
  b.level = 0;
  EXPECT_TRUE(ui::sameImage(a, b));
  b.budgetMs = 10;  // time-critical switched on
  EXPECT_FALSE(ui::sameImage(a, b));
}

// A still view under a budget far below one full-quality frame: the controller refines in
// row pieces, and the worker shows each pass only once it is whole (docs/viewer.md,
// "Frames"), so the picture sharpens as a whole instead of a sharp band sweeping down.
TEST(RenderWorker, RefinementShowsWholePassesOnly) {
  WorkerFixture w;
  std::mutex m;
  std::vector<RenderedFrame> seen;
  w.worker->setFrameObserver([&](const RenderedFrame& f) {
    std::lock_guard lock(m);
    seen.push_back(f);
  });
  RenderJob still = w.base;
  still.settings.width = 64;
  still.settings.height = 48;
  still.settings.budgetMs = 0.01;  // nothing fits: the final frame is rendered in pieces
  w.run(still);
  ASSERT_TRUE(w.worker->waitSettled(kWait));
  // The same view without a budget: the full-quality frame in one piece.
  RenderJob fixed = still;
  fixed.settings.budgetMs = 0;
  fixed.settings.level = 0;
  const RenderedFrame full = w.run(fixed);
  ASSERT_TRUE(full.final);
  std::lock_guard lock(m);
  ASSERT_GE(seen.size(), 3u);
  seen.pop_back();  // the fixed frame itself
  // Exactly one frame of the refinement is at full quality, the last: the pieces of the
  // final pass were not shown before it was whole, and it is the full-quality image.
  int atFull = 0;
  for (const RenderedFrame& f : seen) atFull += f.settings.level == 0 && f.downsample == 1 && f.kind == FrameKind::Refine;
  EXPECT_EQ(atFull, 1);
  const RenderedFrame& last = seen.back();
  EXPECT_TRUE(last.final);
  EXPECT_GT(last.pieces, 1) << "the final pass was not cut into pieces: the test shows nothing";
  EXPECT_EQ(last.rgba8, full.rgba8);
}

TEST(RenderWorker, ABadVolumeKeepsTheOldOneAndSaysWhy) {
  WorkerFixture w;
  w.run(w.base);
  const auto before = w.worker->scene();
  RenderJob open = w.base;
  open.volumeSpec = "/nonexistent/volume.nrrd";
  open.volumeVersion = 1;
  w.run(open);
  const auto after = w.worker->scene();
  EXPECT_EQ(after.version, before.version);
  EXPECT_EQ(after.spec, before.spec);
  EXPECT_GT(after.errorVersion, before.errorVersion);
  EXPECT_NE(after.error.find("volume.nrrd"), std::string::npos) << after.error;
}

}  // namespace
