#include "bench/pareto.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

namespace tcvol::bench {

std::vector<std::size_t> paretoFront(const std::vector<ParetoPoint>& pts) {
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    if (pts[i].kind == "peer" || !std::isfinite(pts[i].ms) || std::isnan(pts[i].psnr)) continue;
    bool dominated = false;
    for (std::size_t j = 0; j < pts.size() && !dominated; ++j) {
      if (j == i || pts[j].kind == "peer") continue;
      const bool noWorse = pts[j].ms <= pts[i].ms && pts[j].psnr >= pts[i].psnr;
      const bool better = pts[j].ms < pts[i].ms || pts[j].psnr > pts[i].psnr;
      // Exact ties: keep the first of equal points only.
      const bool tieBefore = pts[j].ms == pts[i].ms && pts[j].psnr == pts[i].psnr && j < i;
      dominated = (noWorse && better) || tieBefore;
    }
    if (!dominated) front.push_back(i);
  }
  std::sort(front.begin(), front.end(), [&](std::size_t a, std::size_t b) { return pts[a].ms < pts[b].ms; });
  return front;
}

namespace {

std::string esc(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

const char* colourOf(const std::string& kind) {
  if (kind == "ladder") return "#1f77b4";
  if (kind == "sweep") return "#ff7f0e";
  if (kind == "combined") return "#2ca02c";
  if (kind == "threads") return "#7f7f7f";
  return "#d62728";  // peer
}

std::string fmt(const char* f, double a) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), f, a);
  return buf;
}

}  // namespace

std::string paretoSvg(const std::vector<ParetoPanel>& panels, const std::string& title) {
  const double pw = 520, ph = 340, ml = 56, mr = 16, mt = 30, mb = 44;
  const int cols = panels.size() > 1 ? 2 : 1;
  const int rows = static_cast<int>((panels.size() + cols - 1) / cols);
  const double W = cols * pw, H = 40 + std::max(1, rows) * ph + 30;
  std::string s;
  s += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + fmt("%.0f", W) + "\" height=\"" + fmt("%.0f", H) +
       "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += "<text x=\"12\" y=\"24\" font-size=\"15\">" + esc(title) + "</text>\n";
  // Legend.
  double lx = W - 545;
  for (const char* k : {"ladder", "sweep", "combined", "threads", "peer"}) {
    s += "<circle cx=\"" + fmt("%.1f", lx) + "\" cy=\"20\" r=\"4\" fill=\"" + colourOf(k) + "\"/>";
    s += "<text x=\"" + fmt("%.1f", lx + 8) + "\" y=\"24\">" + k + "</text>\n";
    lx += 75;
  }
  s += "<line x1=\"" + fmt("%.1f", lx) + "\" y1=\"20\" x2=\"" + fmt("%.1f", lx + 20) +
       "\" y2=\"20\" stroke=\"black\" stroke-width=\"1.5\"/><text x=\"" + fmt("%.1f", lx + 24) + "\" y=\"24\">Pareto front</text>\n";

  for (std::size_t p = 0; p < panels.size(); ++p) {
    const auto& pan = panels[p];
    const double ox = (p % cols) * pw, oy = 40 + (p / cols) * ph;
    const double x0 = ox + ml, x1 = ox + pw - mr, y0 = oy + mt, y1 = oy + ph - mb;
    // Axis ranges: ms in decades (log), PSNR padded; infinite PSNR drawn at the top.
    double msLo = std::numeric_limits<double>::infinity(), msHi = 0, dbLo = 1e9, dbHi = -1e9;
    for (auto& q : pan.points) {
      if (!(q.ms > 0) || !std::isfinite(q.ms)) continue;
      msLo = std::min(msLo, q.ms);
      msHi = std::max(msHi, q.ms);
      if (std::isfinite(q.psnr)) {
        dbLo = std::min(dbLo, q.psnr);
        dbHi = std::max(dbHi, q.psnr);
      }
    }
    s += "<g>\n<text x=\"" + fmt("%.1f", ox + ml) + "\" y=\"" + fmt("%.1f", oy + 18) + "\" font-size=\"13\">" + esc(pan.title) +
         "</text>\n";
    s += "<rect x=\"" + fmt("%.1f", x0) + "\" y=\"" + fmt("%.1f", y0) + "\" width=\"" + fmt("%.1f", x1 - x0) + "\" height=\"" +
         fmt("%.1f", y1 - y0) + "\" fill=\"none\" stroke=\"#999\"/>\n";
    if (!(msHi > 0)) {
      s += "</g>\n";
      continue;
    }
    if (dbLo > dbHi) dbLo = 20, dbHi = 40;
    const double lo = std::floor(std::log10(msLo) * 2) / 2, hi = std::max(lo + 0.5, std::ceil(std::log10(msHi) * 2) / 2);
    const double dLo = std::floor((dbLo - 1) / 5) * 5, dHi = std::ceil((dbHi + 1) / 5) * 5 + 5;  // +5: room for "inf"
    auto X = [&](double ms) { return x0 + (std::log10(ms) - lo) / (hi - lo) * (x1 - x0); };
    auto Y = [&](double db) {
      if (!std::isfinite(db)) db = dHi - 1;
      return y1 - (std::clamp(db, dLo, dHi) - dLo) / (dHi - dLo) * (y1 - y0);
    };
    // Grid and ticks.
    for (int e = static_cast<int>(std::floor(lo)); e <= static_cast<int>(std::ceil(hi)); ++e)
      for (double m : {1.0, 2.0, 5.0}) {
        const double v = m * std::pow(10.0, e), l = std::log10(v);
        if (l < lo - 1e-9 || l > hi + 1e-9) continue;
        const double x = X(v);
        s += "<line x1=\"" + fmt("%.1f", x) + "\" y1=\"" + fmt("%.1f", y0) + "\" x2=\"" + fmt("%.1f", x) + "\" y2=\"" +
             fmt("%.1f", y1) + "\" stroke=\"#eee\"/>";
        s += "<text x=\"" + fmt("%.1f", x) + "\" y=\"" + fmt("%.1f", y1 + 14) + "\" text-anchor=\"middle\">" + fmt("%g", v) +
             "</text>\n";
      }
    const double dStep = (dHi - dLo) > 40 ? 10 : 5;
    for (double d = dLo; d <= dHi + 1e-9; d += dStep) {
      const double y = Y(d);
      s += "<line x1=\"" + fmt("%.1f", x0) + "\" y1=\"" + fmt("%.1f", y) + "\" x2=\"" + fmt("%.1f", x1) + "\" y2=\"" +
           fmt("%.1f", y) + "\" stroke=\"#eee\"/>";
      s += "<text x=\"" + fmt("%.1f", x0 - 4) + "\" y=\"" + fmt("%.1f", y + 4) + "\" text-anchor=\"end\">" + fmt("%g", d) + "</text>\n";
    }
    s += "<text x=\"" + fmt("%.1f", (x0 + x1) / 2) + "\" y=\"" + fmt("%.1f", y1 + 32) +
         "\" text-anchor=\"middle\">median frame ms (log)</text>\n";
    s += "<text transform=\"translate(" + fmt("%.1f", ox + 14) + "," + fmt("%.1f", (y0 + y1) / 2) +
         ") rotate(-90)\" text-anchor=\"middle\">PSNR vs reference (dB)</text>\n";
    // Front.
    auto front = paretoFront(pan.points);
    if (!front.empty()) {
      s += "<polyline fill=\"none\" stroke=\"black\" stroke-width=\"1.5\" points=\"";
      for (auto i : front) s += fmt("%.1f", X(pan.points[i].ms)) + "," + fmt("%.1f", Y(pan.points[i].psnr)) + " ";
      s += "\"/>\n";
    }
    // Points, with a tooltip each; front points and peers labelled.
    for (std::size_t i = 0; i < pan.points.size(); ++i) {
      const auto& q = pan.points[i];
      if (!(q.ms > 0) || !std::isfinite(q.ms)) continue;
      const double x = X(q.ms), y = Y(q.psnr);
      const bool onFront = std::find(front.begin(), front.end(), i) != front.end();
      if (q.kind == "peer")
        s += "<rect x=\"" + fmt("%.1f", x - 4) + "\" y=\"" + fmt("%.1f", y - 4) + "\" width=\"8\" height=\"8\" fill=\"" +
             colourOf(q.kind) + "\">";
      else
        s += "<circle cx=\"" + fmt("%.1f", x) + "\" cy=\"" + fmt("%.1f", y) + "\" r=\"" + (onFront ? "4.5" : "3.5") +
             "\" fill=\"" + colourOf(q.kind) + "\" fill-opacity=\"0.8\">";
      s += "<title>" + esc(q.label) + ": " + fmt("%.3g", q.ms) + " ms, " +
           (std::isfinite(q.psnr) ? fmt("%.1f", q.psnr) + " dB" : std::string("identical")) + "</title>";
      s += q.kind == "peer" ? "</rect>\n" : "</circle>\n";
      if (onFront || q.kind == "peer")
        s += "<text x=\"" + fmt("%.1f", x + 6) + "\" y=\"" + fmt("%.1f", y - 5) + "\" font-size=\"9\">" + esc(q.label) + "</text>\n";
    }
    s += "</g>\n";
  }
  s += "</svg>\n";
  return s;
}

}  // namespace tcvol::bench
