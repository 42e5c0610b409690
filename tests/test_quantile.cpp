// The project's one quantile: linear interpolation between order statistics.
#include <gtest/gtest.h>

#include "renderer/error.h"
#include "renderer/quantile.h"

using namespace tcvol;

namespace {

TEST(Quantile, InterpolatesOrderStatistics) {
  EXPECT_DOUBLE_EQ(median({3, 1, 2}), 2);
  EXPECT_DOUBLE_EQ(median({4, 1, 3, 2}), 2.5);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11}, 0.9), 10);
  EXPECT_DOUBLE_EQ(quantile({10, 20}, 0.9), 19);
  EXPECT_DOUBLE_EQ(quantile({5}, 0.9), 5);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3}, 0), 1);
  EXPECT_DOUBLE_EQ(quantile({1, 2, 3}, 1), 3);
  EXPECT_THROW(median({}), Error);
}

TEST(Quantile, OutOfRangeQIsClampedAndOrderDoesNotMatter) {
  EXPECT_DOUBLE_EQ(quantile({3, 1, 2}, -1), 1);
  EXPECT_DOUBLE_EQ(quantile({3, 1, 2}, 2), 3);
  EXPECT_DOUBLE_EQ(quantile({30, 10, 20, 40}, 0.5), quantile({10, 20, 30, 40}, 0.5));
}

}  // namespace
