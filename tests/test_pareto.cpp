// The Pareto front of (ms, PSNR) points and the SVG plot.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "bench/pareto.h"

using namespace tcvol::bench;

TEST(Pareto, FrontKeepsOnlyUndominatedPoints) {
  std::vector<ParetoPoint> p = {{10, 40, "a"}, {5, 35, "b"}, {20, 45, "c"}, {12, 38, "dominated by a"},
                                {5, 30, "dominated by b"}, {2, 20, "d"}, {1, 50, "peer", "peer"}};
  auto f = paretoFront(p);
  EXPECT_EQ(f, (std::vector<std::size_t>{5, 1, 0, 2}));  // d, b, a, c by time; the peer is never on it
}

TEST(Pareto, TiesAndInfinitePsnr) {
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<ParetoPoint> p = {{3, 40, "x"}, {3, 40, "same as x"}, {8, inf, "identical image"}};
  auto f = paretoFront(p);
  EXPECT_EQ(f, (std::vector<std::size_t>{0, 2}));
}

TEST(Pareto, SvgHasOnePointPerSettingAndTheFront) {
  ParetoPanel panel{"efield 256x256 unshaded", {{10, 40, "a"}, {5, 35, "b"}, {12, 38, "c <&>", "sweep"}, {3, 30, "vp", "peer"}}};
  std::string svg = paretoSvg({panel, panel}, "test");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  auto count = [&](const std::string& what) {
    std::size_t n = 0;
    for (auto pos = svg.find(what); pos != std::string::npos; pos = svg.find(what, pos + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("<circle"), 2 * 3 + 5u);  // 3 settings per panel + the legend's 5 markers
  EXPECT_EQ(count("<polyline"), 2u);        // one front per panel
  EXPECT_EQ(count("<rect x="), 2 * 2u);     // frame + peer marker per panel
  EXPECT_NE(svg.find("c &lt;&amp;&gt;"), std::string::npos);  // labels are escaped
}
