// The one clock: milliseconds since a time point, never negative, at least the time passed.
#include <gtest/gtest.h>

#include "renderer/clock.h"

using namespace tcvol;

TEST(Clock, MillisecondsSinceAPoint) {
  const auto now = Clock::now();
  EXPECT_GE(msSince(now), 0);
  EXPECT_GE(msSince(now - std::chrono::milliseconds(250)), 250);
  EXPECT_LT(msSince(now + std::chrono::hours(1)), 0);  // a point in the future: negative, not clamped
}
