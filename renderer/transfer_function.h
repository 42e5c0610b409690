#pragma once
// Transfer functions (docs/rendering-model.md section 2): sorted control points (v, r, g, b, a),
// linearly interpolated, clamped outside; plus the per-frame tables the fast path uses.
#include <array>
#include <istream>
#include <string>
#include <vector>

namespace tcvol {

struct TfPoint {
  double v, r, g, b, a;
  bool operator==(const TfPoint&) const = default;  // exact: two TFs with equal points are equal
};

class TransferFunction {
 public:
  TransferFunction() = default;
  explicit TransferFunction(std::vector<TfPoint> points);  // validates; throws Error

  // Text format: one "v r g b a" per line, '#' starts a comment, all values in [0, 1],
  // v non-decreasing. `source` names the input in error messages.
  static TransferFunction parse(std::istream& in, const std::string& source);
  static TransferFunction load(const std::string& path);
  // A file path, or the name of a preset in assets/tf (e.g. "mri-brain").
  static TransferFunction fromSpec(const std::string& spec);
  static std::vector<std::string> presetNames();
  void save(const std::string& path) const;

  const std::vector<TfPoint>& points() const { return points_; }
  // Exact evaluation (double) at v: {r, g, b, a}.
  std::array<double, 4> eval(double v) const;
  // True when the opacity is > 0 somewhere on the closed interval [v0, v1].
  bool opaqueSomewhere(double v0, double v1) const;

 private:
  std::vector<TfPoint> points_{{0, 0, 0, 0, 0}, {1, 1, 1, 1, 1}};
};

// Opacity correction for a step of `stepRatio` = delta / L0: 1 - (1 - a)^stepRatio, computed
// as -expm1(log1p(-a) * stepRatio) so that tiny opacities keep their precision.
double correctOpacity(double a, double stepRatio);

// The fast path's classification table: kBins + 1 entries at v = b / kBins, each
// {r, g, b, alpha} with alpha opacity-corrected for the frame's step; linear in between.
struct TfTable {
  static constexpr int kBins = 4096;
  std::vector<float> rgba;  // (kBins + 1) * 4
  double stepRatio = 1;
  void build(const TransferFunction& tf, double stepRatio);
};

// Which table entries carry opacity, with a prefix count, so that a cell is tested for
// emptiness with one subtraction: the fast path's alpha on a value range [lo, hi] can only be
// non-zero if an entry in [entryLo(lo), entryHi(hi)] is (it interpolates between entries).
struct OpacityBins {
  std::vector<int> prefix;  // kBins + 2 entries: prefix[e] = number of opaque entries < e
  void build(const TransferFunction& tf);
  static int entryLo(float v);  // floor(v * kBins), rounded outward, clamped to [0, kBins]
  static int entryHi(float v);  // ceil(v * kBins), rounded outward, clamped to [0, kBins]
  bool anyOpaque(int lo, int hi) const { return prefix[hi + 1] - prefix[lo] > 0; }
};

}  // namespace tcvol
