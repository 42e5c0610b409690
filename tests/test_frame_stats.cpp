// FrameStats accumulation (the views of a stereo frame) and its per-view share.
#include <gtest/gtest.h>

#include "renderer/frame_stats.h"

using namespace tcvol;

namespace {

FrameStats stats(double t, std::uint64_t n, int level) {
  FrameStats f;
  f.ms = t;
  f.classifyMs = t / 2;
  f.projectionMs = t / 4;
  f.traversalMs = t / 8;
  f.predictedMs = 2 * t;
  f.samples = n;
  f.samplesNeeded = 2 * n;
  f.viablePixels = 3 * n;
  f.castPixels = 4 * n;
  f.boundaryCells = 5 * n;
  f.level = level;
  return f;
}

TEST(FrameStats, SumAddsEveryTimeAndCountAndKeepsTheLastLevel) {
  FrameStats sum;
  sum += stats(8, 10, 2);
  sum += stats(16, 20, 3);
  const FrameStats want = stats(24, 30, 3);
  EXPECT_DOUBLE_EQ(sum.ms, want.ms);
  EXPECT_DOUBLE_EQ(sum.classifyMs, want.classifyMs);
  EXPECT_DOUBLE_EQ(sum.projectionMs, want.projectionMs);
  EXPECT_DOUBLE_EQ(sum.traversalMs, want.traversalMs);
  EXPECT_DOUBLE_EQ(sum.predictedMs, want.predictedMs);
  EXPECT_EQ(sum.samples, want.samples);
  EXPECT_EQ(sum.samplesNeeded, want.samplesNeeded);
  EXPECT_EQ(sum.viablePixels, want.viablePixels);
  EXPECT_EQ(sum.castPixels, want.castPixels);
  EXPECT_EQ(sum.boundaryCells, want.boundaryCells);
  EXPECT_EQ(sum.level, 3);
}

TEST(FrameStats, ShareDividesEveryTimeAndCount) {
  const FrameStats half = stats(24, 31, 1).share(2);
  const FrameStats want = stats(12, 15, 1);  // counts truncate: 31 / 2 = 15
  EXPECT_DOUBLE_EQ(half.ms, want.ms);
  EXPECT_DOUBLE_EQ(half.classifyMs, want.classifyMs);
  EXPECT_DOUBLE_EQ(half.projectionMs, want.projectionMs);
  EXPECT_DOUBLE_EQ(half.traversalMs, want.traversalMs);
  EXPECT_DOUBLE_EQ(half.predictedMs, want.predictedMs);
  EXPECT_EQ(half.samples, 15u);
  EXPECT_EQ(half.samplesNeeded, 31u);  // 62 / 2
  EXPECT_EQ(half.viablePixels, 46u);   // 93 / 2
  EXPECT_EQ(half.castPixels, 62u);
  EXPECT_EQ(half.boundaryCells, 77u);  // 155 / 2
  EXPECT_EQ(half.level, 1);
}

}  // namespace
