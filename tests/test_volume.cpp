#include <gtest/gtest.h>

#include <cmath>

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
