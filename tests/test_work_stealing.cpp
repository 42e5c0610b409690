// Work stealing over contiguous ranges (renderer/work_stealing.h): every item exactly once,
// each thread's own range in order, steals of the back half, any team size.
#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "renderer/error.h"
#include "renderer/work_stealing.h"

using namespace tcvol;

TEST(WorkStealing, OneThreadTakesItsRangeInOrderThenStealsBackHalves) {
  StealingRanges r({0, 10, 20});
  std::vector<int> got;
  for (int i; r.next(0, i);) got.push_back(i);
  const std::vector<int> want = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9,  // its own range
                                 15, 16, 17, 18, 19,             // the back half of [10, 20)
                                 12, 13, 14,                     // of [10, 15)
                                 11,                             // of [10, 12)
                                 10};                            // the last one
  EXPECT_EQ(got, want);
  EXPECT_EQ(r.steals(), 4);
  int i = -1;
  EXPECT_FALSE(r.next(1, i));
  EXPECT_FALSE(r.next(0, i));
}

TEST(WorkStealing, EqualRangesSplitTheItems) {
  EXPECT_EQ(equalRanges(10, 3), (std::vector<int>{0, 3, 6, 10}));
  EXPECT_EQ(equalRanges(2, 4), (std::vector<int>{0, 0, 1, 1, 2}));
  StealingRanges none(equalRanges(0, 4));
  int i = -1;
  for (int t = 0; t < 4; ++t) EXPECT_FALSE(none.next(t, i));
}

TEST(WorkStealing, EveryItemExactlyOnceUnderContention) {
  constexpr int kItems = 200000;
  for (int ranges : {2, 3, 8})
    for (int team : {1, 2, ranges}) {  // a team smaller than the ranges leaves some to thieves only
      StealingRanges r(equalRanges(kItems, ranges));
      std::vector<std::atomic<int>> taken(kItems);
      std::vector<std::thread> pool;
      for (int t = 0; t < team; ++t)
        pool.emplace_back([&, t] {
          for (int i; r.next(t, i);) {
            ASSERT_GE(i, 0);
            ASSERT_LT(i, kItems);
            taken[i].fetch_add(1, std::memory_order_relaxed);
          }
        });
      for (auto& th : pool) th.join();
      int wrong = 0;
      for (auto& c : taken) wrong += c.load() != 1;
      EXPECT_EQ(wrong, 0) << ranges << " ranges, " << team << " threads";
    }
}

TEST(WorkStealing, BadBoundsAreRefused) {
  EXPECT_THROW(StealingRanges(std::vector<int>{0}), Error);
  EXPECT_THROW(StealingRanges(std::vector<int>{0, 5, 3}), Error);
  EXPECT_THROW(StealingRanges(std::vector<int>{-1, 5}), Error);
}
