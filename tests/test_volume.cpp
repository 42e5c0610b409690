#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "io/builtin_datasets.h"
#include "renderer/volume.h"

using namespace tcvol;

TEST(Volume, RefusesBadDims) {
  EXPECT_THROW(Volume(VoxelType::U8, {0, 4, 4}), Error);
  EXPECT_THROW(Volume(VoxelType::U8, {-3, 4, 4}), Error);
  EXPECT_THROW(Volume(VoxelType::F32, {1 << 30, 1 << 30, 1 << 30}), Error);
  EXPECT_THROW(Volume(VoxelType::U8, {std::int64_t(1) << 40, 1, 1}), Error);
}

TEST(Volume, DefaultWindowsFollowTheContract) {
  Volume u8(VoxelType::U8, {2, 2, 2});
  u8.setRaw(0, 51);
  u8.updateStatistics();
  EXPECT_EQ(u8.windowLo(), 0);
  EXPECT_EQ(u8.windowHi(), 255);
  EXPECT_DOUBLE_EQ(u8.value(0), 51.0 / 255.0);

  Volume f(VoxelType::F32, {3, 1, 1});
  f.setRaw(0, -2);
  f.setRaw(1, std::nan(""));
  f.setRaw(2, 6);
  f.updateStatistics();
  EXPECT_EQ(f.nonFiniteCount(), 1u);
  EXPECT_EQ(f.windowLo(), -2);
  EXPECT_EQ(f.windowHi(), 6);
  EXPECT_EQ(f.value(1), 0.0);  // NaN renders as 0, never propagates
  EXPECT_EQ(f.value(2), 1.0);

  Volume c(VoxelType::I16, {2, 1, 1});
  c.setRaw(0, 7);
  c.setRaw(1, 7);
  c.updateStatistics();
  EXPECT_EQ(c.value(0), 0.0);  // constant volume maps to 0
}

// The data range of every type, the extremes anywhere (first, last, middle voxel), and the
// non-finite voxels of a float volume counted and left out of the range.
TEST(Volume, DataRangeOfEveryTypeAndNonFiniteVoxels) {
  const double lows[] = {3, 1000, -3000, -2.5}, highs[] = {250, 65000, 12000, 7.25};
  const VoxelType types[] = {VoxelType::U8, VoxelType::U16, VoxelType::I16, VoxelType::F32};
  for (int t = 0; t < 4; ++t) {
    for (std::size_t at : {std::size_t(0), std::size_t(17), std::size_t(39)}) {
      Volume v(types[t], {5, 4, 2});
      for (std::size_t i = 0; i < v.voxelCount(); ++i) v.setRaw(i, (lows[t] + highs[t]) / 2);
      v.setRaw(at, lows[t]);
      v.setRaw(39 - at == at ? 20 : 39 - at, highs[t]);
      v.updateStatistics();
      EXPECT_EQ(v.dataMin(), lows[t]) << voxelTypeName(types[t]) << " at " << at;
      EXPECT_EQ(v.dataMax(), highs[t]) << voxelTypeName(types[t]) << " at " << at;
      EXPECT_EQ(v.nonFiniteCount(), 0u);
    }
  }
  Volume f(VoxelType::F32, {4, 1, 1});
  f.setRaw(0, std::numeric_limits<double>::infinity());
  f.setRaw(1, 4);
  f.setRaw(2, std::nan(""));
  f.setRaw(3, -std::numeric_limits<double>::infinity());
  f.updateStatistics();
  EXPECT_EQ(f.nonFiniteCount(), 3u);
  EXPECT_EQ(f.dataMin(), 4);
  EXPECT_EQ(f.dataMax(), 4);
  Volume allBad(VoxelType::F32, {2, 1, 1});
  allBad.setRaw(0, std::nan(""));
  allBad.setRaw(1, std::nan(""));
  allBad.updateStatistics();
  EXPECT_EQ(allBad.nonFiniteCount(), 2u);
  EXPECT_EQ(allBad.dataMin(), 0);
  EXPECT_EQ(allBad.dataMax(), 0);
}

TEST(Volume, GridIsCentredOnTheOrigin) {
  Volume v(VoxelType::U8, {5, 3, 2}, {1, 2, 0.5});
  auto p = v.voxelPosition(0, 0, 0);
  EXPECT_DOUBLE_EQ(p.x, -2);
  EXPECT_DOUBLE_EQ(p.y, -2);
  EXPECT_DOUBLE_EQ(p.z, -0.25);
}

TEST(Builtins, AllLoad) {
  for (auto& n : builtinNames()) {
    Volume v = makeBuiltin(n);
    EXPECT_GT(v.voxelCount(), 1000u) << n;
    EXPECT_LT(v.dataMin(), v.dataMax()) << n;
  }
  EXPECT_THROW(makeBuiltin("nope"), Error);
}
