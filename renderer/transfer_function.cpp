#include "renderer/transfer_function.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "renderer/atomic_file.h"
#include "renderer/error.h"
#include "renderer/input_file.h"

namespace tcvol {

TransferFunction::TransferFunction(std::vector<TfPoint> points) : points_(std::move(points)) {
  if (points_.empty()) throw Error("transfer function has no control points");
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const TfPoint& p = points_[i];
    for (double x : {p.v, p.r, p.g, p.b, p.a})
      if (!(x >= 0 && x <= 1)) throw Error("transfer function values must lie in [0, 1]");
    if (i > 0 && p.v < points_[i - 1].v) throw Error("transfer function control points must be sorted by value");
  }
}

TransferFunction TransferFunction::parse(std::istream& in, const std::string& source) {
  std::vector<TfPoint> pts;
  std::string line;
  int lineNo = 0;
  while (getLineLimited(in, line, source, lineNo + 1)) {
    ++lineNo;
    if (pts.size() >= 65536) throw Error(source + ":" + std::to_string(lineNo) + ": more than 65536 control points");
    if (auto h = line.find('#'); h != std::string::npos) line.erase(h);
    std::istringstream ls(line);
    TfPoint p;
    if (!(ls >> p.v)) {
      std::string rest;
      ls.clear();
      if (ls >> rest) throw Error(source + ":" + std::to_string(lineNo) + ": expected 'v r g b a'");
      continue;  // blank line
    }
    std::string extra;
    if (!(ls >> p.r >> p.g >> p.b >> p.a) || (ls >> extra))
      throw Error(source + ":" + std::to_string(lineNo) + ": expected five numbers 'v r g b a'");
    pts.push_back(p);
  }
  if (pts.empty()) throw Error(source + ": no control points");
  try {
    return TransferFunction(std::move(pts));
  } catch (const Error& e) {
    throw Error(source + ": " + e.what());
  }
}

TransferFunction TransferFunction::load(const std::string& path) {
  requireRegularFile(path, "transfer function");
  std::ifstream f(path);
  if (!f) throw Error("cannot open transfer function '" + path + "'");
  return parse(f, path);
}

static std::filesystem::path presetDir() {
  if (const char* env = std::getenv("TCVOL_ASSETS")) return std::filesystem::path(env) / "tf";
  return std::filesystem::path(TCVOL_ASSET_DIR) / "tf";
}

std::vector<std::string> TransferFunction::presetNames() {
  std::vector<std::string> names;
  std::error_code ec;
  for (auto& e : std::filesystem::directory_iterator(presetDir(), ec))
    if (e.path().extension() == ".tf") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

TransferFunction TransferFunction::fromSpec(const std::string& spec) {
  if (std::filesystem::exists(spec)) return load(spec);
  auto p = presetDir() / (spec + ".tf");
  if (std::filesystem::exists(p)) return load(p.string());
  std::string known;
  for (auto& n : presetNames()) known += (known.empty() ? "" : ", ") + n;
  throw Error("no transfer function file or preset named '" + spec + "' (presets: " + known + ")");
}

void TransferFunction::save(const std::string& path) const {
  std::ostringstream f;
  f << "# tcvol transfer function: v r g b a\n";
  for (auto& p : points_) f << p.v << ' ' << p.r << ' ' << p.g << ' ' << p.b << ' ' << p.a << '\n';
  writeFileAtomically(path, f.str());
}

std::array<double, 4> TransferFunction::eval(double v) const {
  const auto& P = points_;
  if (v <= P.front().v) return {P.front().r, P.front().g, P.front().b, P.front().a};
  if (v >= P.back().v) return {P.back().r, P.back().g, P.back().b, P.back().a};
  // First point with p.v > v; its predecessor has p.v <= v.
  auto it = std::upper_bound(P.begin(), P.end(), v, [](double x, const TfPoint& p) { return x < p.v; });
  const TfPoint& b = *it;
  const TfPoint& a = *(it - 1);
  double t = b.v > a.v ? (v - a.v) / (b.v - a.v) : 1.0;
  return {a.r + t * (b.r - a.r), a.g + t * (b.g - a.g), a.b + t * (b.b - a.b), a.a + t * (b.a - a.a)};
}

bool TransferFunction::opaqueSomewhere(double v0, double v1) const {
  // Piecewise linear: the maximum on [v0, v1] is at an end or at a control point inside.
  if (eval(v0)[3] > 0 || eval(v1)[3] > 0) return true;
  for (auto& p : points_)
    if (p.v >= v0 && p.v <= v1 && p.a > 0) return true;
  return false;
}

double correctOpacity(double a, double stepRatio) {
  if (a >= 1) return 1;
  if (a <= 0) return 0;
  return -std::expm1(std::log1p(-a) * stepRatio);
}

void TfTable::build(const TransferFunction& tf, double ratio) {
  stepRatio = ratio;
  rgba.resize((kBins + 1) * 4);
  for (int b = 0; b <= kBins; ++b) {
    auto c = tf.eval(static_cast<double>(b) / kBins);
    rgba[b * 4 + 0] = static_cast<float>(c[0]);
    rgba[b * 4 + 1] = static_cast<float>(c[1]);
    rgba[b * 4 + 2] = static_cast<float>(c[2]);
    rgba[b * 4 + 3] = static_cast<float>(correctOpacity(c[3], ratio));
  }
}

// A sample interpolated from values in [lo, hi] may stray from it by a few ulps of rounding:
// widen by a relative 1e-6 (exact zeros stay exact, so all-zero cells stay empty).
int OpacityBins::entryLo(float v) {
  double x = (static_cast<double>(v) - std::abs(static_cast<double>(v)) * 1e-6) * TfTable::kBins;
  return std::clamp(static_cast<int>(std::floor(x)), 0, TfTable::kBins);
}

int OpacityBins::entryHi(float v) {
  double x = (static_cast<double>(v) + std::abs(static_cast<double>(v)) * 1e-6) * TfTable::kBins;
  return std::clamp(static_cast<int>(std::ceil(x)), 0, TfTable::kBins);
}

void OpacityBins::build(const TransferFunction& tf) {
  prefix.assign(TfTable::kBins + 2, 0);
  for (int e = 0; e <= TfTable::kBins; ++e) {
    bool opaque = tf.eval(static_cast<double>(e) / TfTable::kBins)[3] > 0;
    prefix[e + 1] = prefix[e] + (opaque ? 1 : 0);
  }
}

}  // namespace tcvol
