// Background preparation (lod/preparation.h, lod/lod_session.h): the order of the jobs (level
// 0's structures first at open, then the missing levels coarsest first; after a TF change
// every level's structures coarse to fine), structures of a replaced TF never delivered, and
// a session preparing in the background renders only ready levels, never waits in a frame,
// and ends with exactly the images of a session prepared before. Deterministic: the manual
// mode steps through the jobs, the background mode is only waited on for states.
#include <memory>
#include <new>
#include <vector>

#include <gtest/gtest.h>

#include "io/builtin_datasets.h"
#include "lod/lod_frames.h"
#include "lod/lod_session.h"
#include "lod/preparation.h"
#include "renderer/error.h"

using namespace tcvol;

namespace {

std::vector<int> levelsOf(const std::vector<Preparation::Result>& r) {
  std::vector<int> v;
  for (const auto& x : r) v.push_back(x.level);
  return v;
}

TEST(Preparation, LevelZeroFirstThenCoarsestFirstAndStaleResultsDropped) {
  const Volume vol = makeBuiltin("efield");
  auto lod = LodHierarchy::deferred(std::make_shared<Grid>(normalisedGrid(vol)));
  const int n = lod->levelCount();
  ASSERT_GE(n, 4);
  Preparation::Options po;
  po.mode = Preparation::Mode::Manual;
  int finallyRuns = 0;
  po.finally = [&](const Preparation& p) {
    ++finallyRuns;
    EXPECT_TRUE(p.allReady());
    return true;
  };
  Preparation prep(lod, TransferFunction::fromSpec("efield"), 1, po);
  EXPECT_EQ(prep.readyCount(), 0);
  // At open only level 0 exists: its structures first.
  ASSERT_TRUE(prep.runNext());
  EXPECT_EQ(levelsOf(prep.take()), std::vector<int>{0});
  // Then the coarsest level's grid, then its structures, and so on towards level 1.
  std::vector<int> order;
  for (int l = n - 1; l >= 1; --l) {
    EXPECT_FALSE(lod->built(l));
    ASSERT_TRUE(prep.runNext());  // the grid
    EXPECT_TRUE(lod->built(l));
    EXPECT_TRUE(prep.take().empty());
    ASSERT_TRUE(prep.runNext());  // its structures
    const auto r = prep.take();
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].level, l);
    EXPECT_EQ(r[0].version, 1u);
    EXPECT_EQ(r[0].structures->cells.cellCount, TfStructures::build(lod->grid(l), TransferFunction::fromSpec("efield"))->cells.cellCount);
    if (l == n / 2) break;  // a TF change half-way
  }
  const int stopped = n / 2;
  // A new TF: finished structures of the old one are not delivered; the built levels are
  // prepared coarse to fine (level 0 last among them), then the missing levels.
  prep.setTransferFunction(TransferFunction::fromSpec("spheres"), 2);
  EXPECT_EQ(prep.readyCount(), 0);
  std::vector<int> built;
  for (int l = n - 1; l >= stopped; --l) built.push_back(l);
  built.push_back(0);
  for (int expect : built) {
    ASSERT_TRUE(prep.runNext());
    const auto r = prep.take();
    ASSERT_EQ(r.size(), 1u);
    EXPECT_EQ(r[0].level, expect);
    EXPECT_EQ(r[0].version, 2u);
  }
  prep.waitAll();
  EXPECT_TRUE(prep.allReady());
  EXPECT_EQ(finallyRuns, 1);
  EXPECT_EQ(levelsOf(prep.take()).size(), static_cast<std::size_t>(stopped - 1));  // levels 1 .. stopped-1
  EXPECT_FALSE(prep.runNext());
}

TEST(Preparation, AFailedJobIsReportedNotThrownByTakeAndANewTfTriesAgain) {
  const Volume vol = makeBuiltin("efield");
  auto lod = LodHierarchy::deferred(std::make_shared<Grid>(normalisedGrid(vol)));
  Preparation::Options po;
  po.mode = Preparation::Mode::Manual;
  int finallyRuns = 0;
  po.finally = [&](const Preparation&) -> bool {
    if (++finallyRuns == 1) throw std::bad_alloc();
    return true;
  };
  Preparation prep(lod, TransferFunction::fromSpec("efield"), 1, po);
  while (prep.runNext()) {
  }
  EXPECT_EQ(finallyRuns, 1);
  EXPECT_EQ(prep.failure(), "out of memory");
  // The levels finished before the failure are still delivered, and take() does not throw.
  std::vector<Preparation::Result> got;
  ASSERT_NO_THROW(got = prep.take());
  EXPECT_EQ(got.size(), static_cast<std::size_t>(lod->levelCount()));
  EXPECT_TRUE(prep.allReady());
  EXPECT_FALSE(prep.runNext());  // nothing more after a failure
  EXPECT_THROW(prep.waitAll(), std::bad_alloc);
  // A new TF clears it and runs the jobs again.
  prep.setTransferFunction(TransferFunction::fromSpec("spheres"), 2);
  EXPECT_EQ(prep.failure(), "");
  prep.waitAll();
  EXPECT_EQ(finallyRuns, 2);
  EXPECT_TRUE(prep.allReady());
}

TEST(Preparation, ABackgroundFailureEndsTheWorkersJobs) {
  const Volume vol = makeBuiltin("efield");
  auto lod = LodHierarchy::deferred(std::make_shared<Grid>(normalisedGrid(vol)));
  Preparation::Options po;
  po.finally = [](const Preparation&) -> bool { throw Error("no room for the calibration"); };
  Preparation prep(lod, TransferFunction::fromSpec("efield"), 1, po);
  EXPECT_THROW(prep.waitAll(), Error);  // returns (does not hang) once the job failed
  EXPECT_EQ(prep.failure(), "no room for the calibration");
  EXPECT_TRUE(prep.allReady());
}

TEST(LodSession, BackgroundRendersOnlyReadyLevelsAndEndsWithTheSameImages) {
  const Volume vol = makeBuiltin("marschner-lobb");
  const TransferFunction tf = TransferFunction::fromSpec("marschner-lobb");
  Settings s;
  s.width = s.height = 48;
  s.shading = true;
  s.budgetMs = 30;
  LodSession bg(vol, tf, s, {}, {}, {}, LodSession::Prepare::Background);
  EXPECT_GE(bg.readyLevels(), 1);  // the constructor waits for the first level only
  EXPECT_TRUE(bg.renderer().ready(0));
  // Frames while the worker prepares: planned among ready levels only (rendering an unready
  // level throws), each one reporting the level it rendered ready.
  Image img;
  double now = 0;
  for (int f = 0; f < 30; ++f) {
    s.camera.azimuth += 3;
    LodSession::Frame fr = bg.frame(now, s, true, img);
    ASSERT_NE(fr.request.kind, FrameKind::Idle);
    EXPECT_TRUE(bg.renderer().ready(fr.request.frame.settings.level));
    now += 33;
  }
  bg.waitAll();
  EXPECT_TRUE(bg.allReady());
  // A TF change: nothing is built on this thread and no level is ready for the new TF until
  // the worker delivers (a frame then plans nothing); the coarsest level comes first.
  const TransferFunction tf2 = TransferFunction::fromSpec("efield");
  EXPECT_EQ(bg.setTransferFunction(tf2), 0.0);
  const int coarsest = bg.hierarchy().levelCount() - 1;
  for (int f = 0; f < 5; ++f) {
    s.camera.azimuth += 3;
    LodSession::Frame fr = bg.frame(now, s, true, img);
    if (fr.request.kind != FrameKind::Idle) {
      EXPECT_TRUE(bg.renderer().ready(fr.request.frame.settings.level));
    }
    EXPECT_EQ(fr.stats.classifyMs, 0.0);
    now += 33;
  }
  bg.waitReady(coarsest);
  for (int f = 0; f < 5; ++f) {
    s.camera.azimuth += 3;
    LodSession::Frame fr = bg.frame(now, s, true, img);
    ASSERT_NE(fr.request.kind, FrameKind::Idle);  // a ready level now: frames come
    EXPECT_TRUE(bg.renderer().ready(fr.request.frame.settings.level));
    now += 33;
  }
  bg.waitAll();
  // Every level then renders exactly what a session prepared before renders.
  Settings fixed = s;
  fixed.budgetMs = 0;
  LodSession before(vol, tf2, fixed);
  LodFrames a(bg), b(before);
  for (int level : {0, 2, bg.hierarchy().levelCount() - 1}) {
    fixed.level = level;
    Image ia, ib;
    a.render(fixed, ia);
    b.render(fixed, ib);
    EXPECT_EQ(ia.rgba, ib.rgba) << "level " << level;
  }
}

// A fixed level waits for that level (render's deterministic output), even right after open.
TEST(LodSession, FixedLevelWaitsForItsLevel) {
  const Volume vol = makeBuiltin("efield");
  const TransferFunction tf = TransferFunction::fromSpec("efield");
  Settings s;
  s.width = s.height = 32;
  s.level = 1;  // the last level the worker builds
  LodSession bg(vol, tf, s, {}, {}, {}, LodSession::Prepare::Background);
  LodSession before(vol, tf, s);
  LodFrames a(bg), b(before);
  Image ia, ib;
  a.render(s, ia);
  b.render(s, ib);
  EXPECT_TRUE(bg.renderer().ready(1));
  EXPECT_EQ(ia.rgba, ib.rgba);
}

}  // namespace
