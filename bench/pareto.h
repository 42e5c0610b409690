#pragma once
// The Pareto front of (frame ms, PSNR) points and its plot as a hand-written SVG.
#include <cstddef>
#include <string>
#include <vector>

namespace tcvol::bench {

struct ParetoPoint {
  double ms = 0;    // x: median frame ms (plotted on a log axis)
  double psnr = 0;  // y: dB (infinite PSNR is plotted at the panel's top)
  std::string label;
  std::string kind = "ladder";  // "ladder", "sweep", "combined", "threads", "peer": the marker style
};

// Indices of the points no other point dominates (another is at least as fast and at least as
// accurate, and strictly better in one), sorted by ms. Peers are never on the front.
std::vector<std::size_t> paretoFront(const std::vector<ParetoPoint>& points);

struct ParetoPanel {
  std::string title;
  std::vector<ParetoPoint> points;
};

// Small multiples, two panels a row: points by kind, the front as a line, front labels.
std::string paretoSvg(const std::vector<ParetoPanel>& panels, const std::string& title);

}  // namespace tcvol::bench
