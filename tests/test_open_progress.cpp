// Opening a volume in the viewer's render worker (view/render_worker.h): the phases come in
// order (reading, then preparing), the levels follow in the background, and a cancelled
// open keeps the old volume, its session and its image. No timing: the cancel is asked for
// before the worker takes the open (it reads the file to its end, then drops it), and every
// wait is for a state.
#include <gtest/gtest.h>

#include "tests/render_worker_fixture.h"

namespace tcvol {
namespace {

using ui::RenderedFrame;
using ui::RenderJob;

// Every run waits until the worker is settled (the background preparation done too).
struct Worker : test::WorkerFixture {
  RenderedFrame run(RenderJob job) { return WorkerFixture::run(std::move(job), true); }
};

TEST(OpenProgress, ACompletedOpenReportsItsPhasesInOrder) {
  Worker w;
  w.run(w.base);
  RenderJob open = w.base;
  open.volumeSpec = "builtin:efield";
  open.volumeVersion = 1;
  const RenderedFrame f = w.run(open);
  const ui::SceneInfo s = w.worker->scene();
  EXPECT_EQ(s.spec, "builtin:efield");
  EXPECT_EQ(s.errorVersion, 0u) << s.error;
  EXPECT_EQ(s.openPhases, (std::vector<std::string>{"reading", "preparing"}));
  EXPECT_EQ(s.openStage, "");  // the open is over
  EXPECT_FALSE(f.rgba8.empty());
  // Settled: the background preparation is done too, every level ready.
  EXPECT_TRUE(s.prepared);
  EXPECT_EQ(s.readyLevels, s.levels);
}

TEST(OpenProgress, ACancelledOpenKeepsTheOldVolumeAndImage) {
  Worker w;
  const RenderedFrame before = w.run(w.base);
  ASSERT_FALSE(before.rgba8.empty());
  const ui::SceneInfo s0 = w.worker->scene();
  RenderJob open = w.base;
  open.volumeSpec = "builtin:efield";
  open.volumeVersion = 1;
  w.worker->cancelOpen(1);  // the user's cancel, before the worker has taken the open
  const RenderedFrame during = w.run(open);
  const ui::SceneInfo s = w.worker->scene();
  EXPECT_EQ(s.spec, "builtin:spheres");
  EXPECT_EQ(s.version, s0.version);  // no volume was opened
  EXPECT_EQ(s.cancelVersion, s0.cancelVersion + 1);
  EXPECT_NE(s.cancelMessage.find("cancelled"), std::string::npos) << s.cancelMessage;
  EXPECT_EQ(s.errorVersion, 0u) << s.error;
  EXPECT_TRUE(during.rgba8.empty());  // nothing changed: nothing rendered
  // Turned away and back: the old volume's image, bit for bit.
  RenderJob turned = open;
  turned.settings.camera.azimuth += 30;
  EXPECT_FALSE(w.run(turned).rgba8.empty());
  const RenderedFrame back = w.run(open);
  EXPECT_EQ(back.rgba8, before.rgba8);
  // A later open (a newer version) is not cancelled by the old request.
  RenderJob again = w.base;
  again.volumeSpec = "builtin:efield";
  again.volumeVersion = 2;
  w.run(again);
  EXPECT_EQ(w.worker->scene().spec, "builtin:efield");
}

}  // namespace
}  // namespace tcvol
