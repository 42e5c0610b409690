// The k-d split of a volume over ranks and its visibility order (parallel/kd_split.h).
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "parallel/kd_split.h"
#include "renderer/grid.h"

using namespace tcvol;

namespace {

constexpr int kBrick = BrickRanges::kBrickCells;

// Every cell lies in exactly one part, and every inner plane is on the brick grid.
void expectPartition(const KdSplit& s, const std::array<int, 3>& cells) {
  long long total = 0;
  for (const auto& p : s.parts) total += p.cellCount();
  EXPECT_EQ(total, static_cast<long long>(cells[0]) * cells[1] * cells[2]);
  for (std::size_t a = 0; a < s.parts.size(); ++a)
    for (std::size_t b = a + 1; b < s.parts.size(); ++b) {
      const auto &A = s.parts[a], &B = s.parts[b];
      if (A.empty() || B.empty()) continue;
      bool apart = false;
      for (int k = 0; k < 3; ++k) apart = apart || A.hi[k] <= B.lo[k] || B.hi[k] <= A.lo[k];
      EXPECT_TRUE(apart) << "parts " << a << " and " << b << " overlap";
    }
  for (const auto& n : s.nodes)
    if (n.rank < 0) {
      EXPECT_TRUE(n.plane % kBrick == 0 || n.plane == cells[n.axis]) << "plane " << n.plane << " off the brick grid";
    }
}

}  // namespace

TEST(KdSplit, OneRankHoldsTheWholeGrid) {
  const KdSplit s = splitCells({63, 40, 17}, 1, kBrick);
  ASSERT_EQ(s.parts.size(), 1u);
  EXPECT_EQ(s.parts[0].lo, (std::array<int, 3>{0, 0, 0}));
  EXPECT_EQ(s.parts[0].hi, (std::array<int, 3>{63, 40, 17}));
  EXPECT_EQ(visibilityOrder(s, {0, 0, -1}), std::vector<int>{0});
}

TEST(KdSplit, PartitionsTheCellsOnTheBrickGrid) {
  for (const std::array<int, 3> cells : {std::array<int, 3>{63, 63, 63}, {127, 40, 17}, {255, 255, 99}, {9, 9, 200}})
    for (int n = 1; n <= 9; ++n) {
      SCOPED_TRACE(testing::Message() << cells[0] << "x" << cells[1] << "x" << cells[2] << " over " << n);
      const KdSplit s = splitCells(cells, n, kBrick);
      ASSERT_EQ(s.parts.size(), static_cast<std::size_t>(n));
      expectPartition(s, cells);
    }
}

TEST(KdSplit, SharesFollowTheRankCountsWithinABrick) {
  // Two ranks of a 64-cell-long axis: halves. Three ranks: one third, then halves of the rest.
  const KdSplit two = splitCells({20, 20, 64}, 2, kBrick);
  EXPECT_EQ(two.nodes[0].axis, 2);
  EXPECT_EQ(two.nodes[0].plane, 32);
  const KdSplit three = splitCells({20, 20, 96}, 3, kBrick);
  EXPECT_EQ(three.nodes[0].plane, 32);  // 96 / 3 = 32: rank 0 below, ranks 1, 2 above
  EXPECT_EQ(three.parts[0].cellCount() * 2, three.parts[1].cellCount() + three.parts[2].cellCount());
  // Every share is within one brick layer of the ideal one.
  const KdSplit four = splitCells({100, 100, 100}, 4, kBrick);
  for (const auto& p : four.parts) EXPECT_NEAR(static_cast<double>(p.cellCount()), 250000.0, 100 * 100 * kBrick);
}

TEST(KdSplit, MoreRanksThanBricksLeavesEmptyParts) {
  const KdSplit s = splitCells({10, 10, 10}, 4, kBrick);  // two bricks per axis: 8 bricks, fine
  expectPartition(s, {10, 10, 10});
  const KdSplit t = splitCells({7, 7, 7}, 3, kBrick);  // one brick: nothing to split
  expectPartition(t, {7, 7, 7});
  int nonEmpty = 0;
  for (const auto& p : t.parts) nonEmpty += !p.empty();
  EXPECT_EQ(nonEmpty, 1);
}

TEST(KdSplit, RejectsNoRanks) { EXPECT_THROW(splitCells({8, 8, 8}, 0, kBrick), Error); }

// The order is a permutation in which a part comes before every part behind it: for two parts
// separated along one axis only, the one the rays enter first (lower along +w) is first.
TEST(KdSplit, VisibilityOrderPutsFrontPartsFirst) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int n = 1; n <= 8; ++n) {
    const KdSplit s = splitCells({64, 48, 80}, n, kBrick);
    for (int trial = 0; trial < 50; ++trial) {
      glm::dvec3 w{u(rng), u(rng), u(rng)};
      if (trial == 0) w = {0, 0, -1};
      if (trial == 1) w = {1, 0, 0};
      const std::vector<int> order = visibilityOrder(s, w);
      ASSERT_EQ(order.size(), static_cast<std::size_t>(n));
      EXPECT_EQ(std::set<int>(order.begin(), order.end()).size(), static_cast<std::size_t>(n));
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j) {
          const KdPart &F = s.parts[order[i]], &B = s.parts[order[j]];
          int axes = 0, axis = -1;
          for (int a = 0; a < 3; ++a)
            if (F.hi[a] <= B.lo[a] || B.hi[a] <= F.lo[a]) ++axes, axis = a;
          if (axes != 1 || w[axis] == 0) continue;
          const bool frontIsLow = F.hi[axis] <= B.lo[axis];
          EXPECT_EQ(frontIsLow, w[axis] > 0) << "ranks " << order[i] << " before " << order[j] << " along " << axis;
        }
    }
  }
}
