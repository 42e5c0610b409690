// The empty-space distance field (over blocks of cells) against a brute-force Chebyshev distance.
#include <algorithm>
#include <array>
#include <cstdlib>
#include <random>

#include <gtest/gtest.h>

#include "renderer/empty_distance.h"

using namespace tcvol;

namespace {

// Blocks bx x by x bz with the listed ones non-empty.
BoundaryCells cellsWith(int cx, int cy, int cz, const std::vector<std::array<int, 3>>& nonEmpty) {
  BoundaryCells b;
  b.bx = cx;
  b.by = cy;
  b.bz = cz;
  b.blockNonEmpty.assign(static_cast<std::size_t>(cx) * cy * cz, 0);
  for (auto& c : nonEmpty) b.blockNonEmpty[b.blockIndex(c[0], c[1], c[2])] = 1;
  return b;
}

int bruteDistance(int i, int j, int k, const std::vector<std::array<int, 3>>& nonEmpty) {
  int best = EmptyDistance::kMax;
  for (auto& c : nonEmpty)
    best = std::min(best, std::max({std::abs(c[0] - i), std::abs(c[1] - j), std::abs(c[2] - k)}));
  return best;
}

}  // namespace

TEST(EmptyDistance, MatchesBruteForceChebyshevDistance) {
  const int cx = 23, cy = 17, cz = 29;
  std::mt19937 rng(7);
  std::vector<std::array<int, 3>> pts;
  for (int n = 0; n < 6; ++n)
    pts.push_back({static_cast<int>(rng() % cx), static_cast<int>(rng() % cy), static_cast<int>(rng() % cz)});
  const EmptyDistance e = EmptyDistance::build(cellsWith(cx, cy, cz, pts));
  ASSERT_EQ(e.d.size(), static_cast<std::size_t>(cx) * cy * cz);
  for (int k = 0; k < cz; ++k)
    for (int j = 0; j < cy; ++j)
      for (int i = 0; i < cx; ++i) ASSERT_EQ(e.at(i, j, k), bruteDistance(i, j, k, pts)) << i << " " << j << " " << k;
}

TEST(EmptyDistance, CapsFarCellsAndHandlesAllEmptyAndTinyGrids) {
  const int c = 40;
  const EmptyDistance one = EmptyDistance::build(cellsWith(c, c, c, {{0, 0, 0}}));
  EXPECT_EQ(one.at(0, 0, 0), 0);
  EXPECT_EQ(one.at(3, 1, 2), 3);
  EXPECT_EQ(one.at(c - 1, c - 1, c - 1), EmptyDistance::kMax);
  const EmptyDistance none = EmptyDistance::build(cellsWith(5, 4, 3, {}));
  EXPECT_EQ(none.at(2, 2, 2), EmptyDistance::kMax);
  const EmptyDistance tiny = EmptyDistance::build(cellsWith(1, 1, 1, {{0, 0, 0}}));
  EXPECT_EQ(tiny.at(0, 0, 0), 0);
  const EmptyDistance flat = EmptyDistance::build(BoundaryCells{});  // no cells at all
  EXPECT_TRUE(flat.d.empty());
}
