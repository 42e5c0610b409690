// The bench orbit and its reference-view subset.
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
