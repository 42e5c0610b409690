// The bench orbit, its reference-view subset and the order statistics of frame times.
#include <gtest/gtest.h>

#include "bench/orbit.h"
#include "renderer/error.h"

using namespace tcvol;
using namespace tcvol::bench;

TEST(Orbit, ThirtySixViewsEveryTenDegrees) {
  auto v = orbitViews(36, 20);
  ASSERT_EQ(v.size(), 36u);
  for (int i = 0; i < 36; ++i) {
    EXPECT_DOUBLE_EQ(v[i].azimuth, 10.0 * i);
    EXPECT_DOUBLE_EQ(v[i].elevation, 20);
    EXPECT_DOUBLE_EQ(v[i].roll, 0);
    EXPECT_DOUBLE_EQ(v[i].zoom, 1);
  }
  EXPECT_THROW(orbitViews(0, 20), Error);
}

TEST(Orbit, ReferenceViewsAreEvenlySpread) {
  EXPECT_EQ(referenceViewIndices(36, 6), (std::vector<int>{0, 6, 12, 18, 24, 30}));
  EXPECT_EQ(referenceViewIndices(12, 3), (std::vector<int>{0, 4, 8}));
  EXPECT_EQ(referenceViewIndices(5, 2), (std::vector<int>{0, 2}));
  EXPECT_EQ(referenceViewIndices(4, 10), (std::vector<int>{0, 1, 2, 3}));  // clamped to the orbit
  EXPECT_EQ(referenceViewIndices(4, 0), (std::vector<int>{0}));
}

TEST(Orbit, QuantilesInterpolateOrderStatistics) {
  EXPECT_DOUBLE_EQ(median({3, 1, 2}), 2);
  EXPECT_DOUBLE_EQ(median({4, 1, 3, 2}), 2.5);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}, 0.9), 10);
  EXPECT_DOUBLE_EQ(quantile({10, 20}, 0.9), 19);
  EXPECT_DOUBLE_EQ(quantile({5}, 0.9), 5);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3}, 0), 1);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3}, 1), 3);
  EXPECT_THROW(median({}), Error);
}
