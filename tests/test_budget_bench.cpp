// The budget bench's bookkeeping and its three policies on a tiny scene (what they choose,
// not how fast they are: timings are never pass/fail).
#include <memory>

#include <gtest/gtest.h>

#include "io/builtin_datasets.h"
#include "bench/budget_bench.h"
#include "renderer/error.h"

using namespace tcvol;

namespace {

TEST(BudgetBench, Summaries) {
  BudgetRun run;
  run.budgetMs = 10;
  for (auto [ms, level, psnr] : {std::tuple{5.0, 2, 30.0}, {10.0, 2, -1.0}, {15.0, 3, 40.0}, {30.0, 0, -1.0}}) {
    BudgetFrame f;
    f.ms = ms;
    f.level = level;
    f.psnr = psnr;
    run.frames.push_back(f);
  }
  EXPECT_DOUBLE_EQ(run.withinFraction(), 0.5);
  EXPECT_DOUBLE_EQ(run.withinFraction(1.5), 0.75);
  EXPECT_DOUBLE_EQ(run.medianMs(), 12.5);
  EXPECT_DOUBLE_EQ(run.percentileMs(99), 30);
  EXPECT_DOUBLE_EQ(run.percentileMs(50), 10);
  EXPECT_DOUBLE_EQ(run.meanPsnr(), 35);
  EXPECT_EQ(run.psnrFrames(), 2);
  EXPECT_EQ(run.levelHistogram(), "0:1 2:2 3:1");
  EXPECT_DOUBLE_EQ(run.meanLevel(), 1.75);
}

TEST(BudgetBench, PoliciesOnATinyScene) {
  Volume vol = makeBuiltin("efield");
  auto lod = std::make_shared<LodHierarchy>(LodHierarchy::fromVolume(vol));
  LodRenderer r(lod);
  r.setTransferFunction(TransferFunction::fromSpec("efield"));
  CameraPath path = CameraPath::orbit(CameraParams{}, 4, 360);
  Settings s;
  s.width = s.height = 40;
  s.budgetMs = 5;
  // The full-quality frames stand in for references: PSNR 99 means identical.
  std::vector<Image> refs(4);
  for (int i = 0; i < 4; ++i) {
    LodFrame f;
    f.settings = s;
    f.settings.camera = path.frames[static_cast<std::size_t>(i)];
    r.render(f, refs[static_cast<std::size_t>(i)]);
  }
  auto lookup = [&](int i) -> const Image* { return i % 2 == 0 ? &refs[static_cast<std::size_t>(i)] : nullptr; };

  BudgetRun fixed = runBudgetPath(r, path, s, BudgetPolicy::FixedLevel, lookup, nullptr);
  ASSERT_EQ(fixed.frames.size(), 4u);
  for (auto& f : fixed.frames) {
    EXPECT_EQ(f.level, fixed.frames[0].level);
    EXPECT_EQ(f.downsample, 1);
  }
  EXPECT_EQ(fixed.psnrFrames(), 2);
  EXPECT_LT(fixed.refineToFinalMs, 0);

  BudgetRun isd = runBudgetPath(r, path, s, BudgetPolicy::ImageSampleDistance, lookup, nullptr);
  ASSERT_EQ(isd.frames.size(), 4u);
  EXPECT_EQ(isd.frames[0].downsample, 1);  // VTK starts at full resolution
  for (auto& f : isd.frames) {
    EXPECT_EQ(f.level, 0);
    EXPECT_GE(f.downsample, 1);
    EXPECT_LE(f.downsample, 10);
  }
  EXPECT_EQ(isd.frames[0].psnr, 99);

  BudgetRun ctl = runBudgetPath(r, path, s, BudgetPolicy::Controller, lookup, &refs[3]);
  ASSERT_EQ(ctl.frames.size(), 4u);
  EXPECT_GE(ctl.refineToFinalMs, 0) << "refinement did not reach the full-quality frame";
  EXPECT_GE(ctl.refineTo50dBMs, 0);
  EXPECT_LE(ctl.refineTo50dBMs, ctl.refineToFinalMs);
  EXPECT_EQ(ctl.finalPsnr, 99);
  EXPECT_GE(ctl.refineFrames, 1);

  s.budgetMs = 0;
  EXPECT_THROW(runBudgetPath(r, path, s, BudgetPolicy::Controller, lookup, nullptr), Error);
}

}  // namespace
