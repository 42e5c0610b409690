#include "parallel/kd_split.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "renderer/error.h"

namespace tcvol {

namespace {

int build(KdSplit& s, const KdPart& box, int firstRank, int ranks, int brick) {
  const int id = static_cast<int>(s.nodes.size());
  s.nodes.emplace_back();
  if (ranks == 1) {
    s.nodes[id].rank = firstRank;
    s.parts[firstRank] = box;
    return id;
  }
  const int nLow = ranks / 2;
  // Axes by extent, longest first; ties to the higher axis (z, then y).
  int axes[3] = {2, 1, 0};
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      if (box.hi[axes[j]] - box.lo[axes[j]] > box.hi[axes[i]] - box.lo[axes[i]]) std::swap(axes[i], axes[j]);
  int axis = axes[0], plane = box.hi[axes[0]];  // no boundary anywhere: the high half is empty
  for (int a : axes) {
    const int lo = box.lo[a], hi = box.hi[a];
    // Brick boundaries strictly inside (lo, hi): multiples of `brick`.
    const int first = (lo / brick + 1) * brick, last = ((hi - 1) / brick) * brick;
    if (hi - lo < 2 || first > last) continue;
    const double ideal = lo + static_cast<double>(hi - lo) * nLow / ranks;
    int best = first;
    for (int c = first; c <= last; c += brick)
      if (std::abs(c - ideal) < std::abs(best - ideal)) best = c;
    axis = a;
    plane = best;
    break;
  }
  KdPart low = box, high = box;
  low.hi[axis] = plane;
  high.lo[axis] = plane;
  s.nodes[id].axis = axis;
  s.nodes[id].plane = plane;
  const int c0 = build(s, low, firstRank, nLow, brick);
  const int c1 = build(s, high, firstRank + nLow, ranks - nLow, brick);
  s.nodes[id].child[0] = c0;
  s.nodes[id].child[1] = c1;
  return id;
}

void order(const KdSplit& s, int id, const glm::dvec3& w, std::vector<int>& out) {
  const KdSplit::Node& n = s.nodes[id];
  if (n.rank >= 0) {
    out.push_back(n.rank);
    return;
  }
  const int front = w[n.axis] < 0 ? 1 : 0;
  order(s, n.child[front], w, out);
  order(s, n.child[1 - front], w, out);
}

}  // namespace

KdSplit splitCells(const std::array<int, 3>& cells, int ranks, int brickCells) {
  if (ranks < 1) throw Error("a k-d split needs at least one rank");
  if (brickCells < 1) throw Error("a k-d split needs a brick size of at least one cell");
  KdSplit s;
  s.cells = cells;
  s.parts.resize(static_cast<std::size_t>(ranks));
  KdPart all;
  for (int a = 0; a < 3; ++a) all.hi[a] = std::max(cells[a], 0);
  build(s, all, 0, ranks, brickCells);
  return s;
}

PartVoxels partVoxels(const KdPart& part, const std::array<int, 3>& voxels) {
  PartVoxels v;
  if (part.empty()) return v;
  for (int a = 0; a < 3; ++a) {
    v.lo[a] = std::max(0, part.lo[a] - 2);
    v.hi[a] = std::min(voxels[a], part.hi[a] + 3);
  }
  return v;
}

std::vector<int> visibilityOrder(const KdSplit& split, const glm::dvec3& w) {
  std::vector<int> out;
  if (!split.nodes.empty()) order(split, 0, w, out);
  return out;
}

}  // namespace tcvol
