#include "lod/quality_front.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "renderer/atomic_file.h"
#include "renderer/error.h"

namespace tcvol {

LodFrame Candidate::apply(const Settings& base) const {
  LodFrame f;
  f.settings = base;
  if (f.settings.mode == RenderMode::Reference) f.settings.mode = RenderMode::Fast;
  f.settings.level = level;
  f.settings.step = step;
  f.settings.ert = ert;
  f.settings.imageRegion = imageRegion;
  f.settings.colorThreshold = colorThreshold;
  f.downsample = downsample;
  return f;
}

bool Candidate::sameSettings(const Candidate& o) const {
  return level == o.level && step == o.step && ert == o.ert && downsample == o.downsample &&
         imageRegion == o.imageRegion && colorThreshold == o.colorThreshold;
}

double QualityFront::heuristicError(const Candidate& c, double r, double pixelVoxels) {
  const double lv = 1.5 * r, img = c.downsample * pixelVoxels, step = c.step * r;
  return std::sqrt(lv * lv + img * img + step * step);
}

QualityFront QualityFront::defaultFront(const std::vector<LevelInfo>& levels) {
  QualityFront f;
  const double d = Settings().effectiveStep();  // the default frame's step first
  for (int l = 0; l < static_cast<int>(levels.size()); ++l)
    for (double step : {d, 1.5 * d, 2 * d, 2.5 * d})
      for (double ds : {1.0, 1.25, 1.5, 2.0, 2.5, 3.0, 4.0, 6.0, 8.0}) {
        Candidate c;
        c.level = l;
        c.step = step;
        c.downsample = ds;
        c.ert = Settings().ert;
        f.candidates.push_back(c);
      }
  f.rank(levels, 0.5);
  return f;
}

double QualityFront::levelContent(const std::vector<LevelInfo>& levels, int level) {
  if (levels.empty() || level <= 0 || level >= static_cast<int>(levels.size())) return 1;
  const double c0 = static_cast<double>(levels[0].boundaryCells);
  if (c0 <= 0) return 1;  // nothing visible at level 0 either
  const LevelInfo& li = levels[static_cast<std::size_t>(level)];
  // Boundary cells are a surface: in cells of r voxels their count scales as 1 / r^2.
  return std::min(1.0, static_cast<double>(li.boundaryCells) * li.spacingRatio * li.spacingRatio / c0);
}

namespace {

// Piecewise linear through sorted (x, y) points; below the first x: the first y; beyond the
// last: the last segment's slope continued (never decreasing).
double interpolate(const std::vector<std::pair<double, double>>& pts, double x) {
  if (pts.empty()) return 0;
  if (x <= pts.front().first) return pts.front().second;
  for (std::size_t i = 1; i < pts.size(); ++i)
    if (x <= pts[i].first) {
      const auto [x0, y0] = pts[i - 1];
      const auto [x1, y1] = pts[i];
      return x1 > x0 ? y0 + (y1 - y0) * (x - x0) / (x1 - x0) : y1;
    }
  if (pts.size() < 2) return pts.back().second;
  const auto [x0, y0] = pts[pts.size() - 2];
  const auto [x1, y1] = pts.back();
  const double slope = x1 > x0 ? std::max(0.0, (y1 - y0) / (x1 - x0)) : 0.0;
  return y1 + slope * (x - x1);
}

}  // namespace

double MeasuredErrors::eval(const Candidate& c, double r, double pixelVoxels) const {
  const double eL = c.level > 0 ? interpolate(level, r) : 0.0;
  double eD = 0;
  if (c.downsample > 1 && !image.empty()) {
    auto f = [&](double x) { return x <= image.front().first ? 0.0 : interpolate(image, x); };
    eD = std::max(0.0, f(c.downsample * pixelVoxels) - f(pixelVoxels));
  }
  const double m = c.step / defaultStep;
  const double eS = stepRatio > 1 ? stepError * std::max(0.0, (m - 1) / (stepRatio - 1)) : 0.0;
  return std::sqrt(eL * eL + eD * eD + eS * eS);
}

void QualityFront::rank(const std::vector<LevelInfo>& levels, double pixelVoxels) {
  if (measured) return;
  for (auto& c : candidates) {
    const double r = c.level < static_cast<int>(levels.size()) ? levels[static_cast<std::size_t>(c.level)].spacingRatio : 1.0;
    const double q = levelContent(levels, c.level);
    const double h = heuristicError(c, r, pixelVoxels);
    if (!(q > 0)) c.expectedError = std::numeric_limits<double>::infinity();
    else if (errors.valid) c.expectedError = errors.eval(c, r, pixelVoxels) + 1e-6 * h;  // ties: the heuristic
    else c.expectedError = h / (q * q);
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.expectedError < b.expectedError; });
}

QualityFront QualityFront::parse(std::istream& in, const std::string& source) {
  QualityFront f;
  f.measured = true;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (auto h = line.find('#'); h != std::string::npos) line.erase(h);
    std::istringstream ls(line);
    std::string first;
    if (!(ls >> first)) continue;
    std::istringstream all(line);
    Candidate c;
    std::string extra;
    if (!(all >> c.level >> c.step >> c.ert >> c.downsample >> c.imageRegion >> c.colorThreshold >> c.expectedError) ||
        (all >> extra))
      throw Error(source + ":" + std::to_string(n) +
                  ": expected 'level step ert downsample imageRegion colorThreshold error'");
    if (c.level < 0 || !(c.step > 0) || !(c.ert > 0 && c.ert <= 1) || !(c.downsample >= 1 && c.downsample <= 64) ||
        c.imageRegion < 1 || !(c.colorThreshold >= 0) || !std::isfinite(c.expectedError))
      throw Error(source + ":" + std::to_string(n) + ": value out of range");
    f.candidates.push_back(c);
  }
  if (f.candidates.empty()) throw Error(source + ": no candidates");
  return f;
}

QualityFront QualityFront::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot open front '" + path + "'");
  return parse(in, path);
}

void QualityFront::save(const std::string& path) const {
  std::ostringstream out;
  out << "# level step ert downsample imageRegion colorThreshold expectedError (best first)\n";
  for (const auto& c : candidates)
    out << c.level << ' ' << c.step << ' ' << c.ert << ' ' << c.downsample << ' ' << c.imageRegion << ' '
        << c.colorThreshold << ' ' << c.expectedError << '\n';
  writeFileAtomically(path, out.str());  // all or nothing (renderer/atomic_file.h)
}

}  // namespace tcvol
