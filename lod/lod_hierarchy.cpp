#include "lod/lod_hierarchy.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>

#include "renderer/error.h"

namespace tcvol {
namespace {

// The weights of one output sample along one axis: `count` taps from `first` (source
// indices already clamped to the axis), normalised to sum 1.
struct AxisTaps {
  int stride = 0;                 // taps per output (the largest count)
  std::vector<int> count;         // per output
  std::vector<int> index;         // stride per output
  std::vector<float> weight;      // stride per output
  bool identity = true;
};

AxisTaps makeTaps(int from, int to, double sigmaFactor, double truncation) {
  AxisTaps t;
  const double sigma = lodSigma(from, to, sigmaFactor);
  t.identity = (from == to);
  const double ratio = to > 1 ? static_cast<double>(from - 1) / (to - 1) : 0.0;
  const double radius = sigma * truncation;
  t.stride = t.identity ? 1 : 2 * static_cast<int>(std::ceil(radius)) + 2;
  t.count.assign(to, 0);
  t.index.assign(static_cast<std::size_t>(to) * t.stride, 0);
  t.weight.assign(static_cast<std::size_t>(to) * t.stride, 0.f);
  for (int o = 0; o < to; ++o) {
    int* idx = &t.index[static_cast<std::size_t>(o) * t.stride];
    float* w = &t.weight[static_cast<std::size_t>(o) * t.stride];
    if (t.identity) {
      idx[0] = o;
      w[0] = 1;
      t.count[o] = 1;
      continue;
    }
    // Output voxel o sits at source coordinate x: the corners coincide (same world box).
    const double x = o * ratio;
    const int m0 = static_cast<int>(std::ceil(x - radius)), m1 = static_cast<int>(std::floor(x + radius));
    std::vector<double> w2(static_cast<std::size_t>(t.stride));
    int n = 0;
    double sum = 0;
    for (int m = m0; m <= m1 && n < t.stride; ++m, ++n) {
      const double d = m - x;
      w2[n] = std::exp(-0.5 * d * d / (sigma * sigma));
      idx[n] = std::clamp(m, 0, from - 1);  // clamp to edge: replicate the border voxel
      sum += w2[n];
    }
    for (int q = 0; q < n; ++q) w[q] = static_cast<float>(w2[q] / sum);
    t.count[o] = n;
  }
  return t;
}

// One separable pass along `axis`: in has dims `din`, out has din with din[axis] = to.
std::vector<float> filterAxis(const std::vector<float>& in, const LevelDims& din, int axis, const AxisTaps& t,
                              LevelDims& dout) {
  dout = din;
  dout[axis] = static_cast<int>(t.count.size());
  const std::int64_t nx = din[0], ny = din[1], nz = din[2];
  const std::int64_t ox = dout[0], oy = dout[1], oz = dout[2];
  std::vector<float> out(static_cast<std::size_t>(ox * oy * oz));
  if (axis == 0) {
#pragma omp parallel for schedule(static)
    for (std::int64_t row = 0; row < ny * nz; ++row) {
      const float* src = &in[static_cast<std::size_t>(row * nx)];
      float* dst = &out[static_cast<std::size_t>(row * ox)];
      for (std::int64_t o = 0; o < ox; ++o) {
        const int* idx = &t.index[static_cast<std::size_t>(o) * t.stride];
        const float* w = &t.weight[static_cast<std::size_t>(o) * t.stride];
        float acc = 0;
        for (int q = 0; q < t.count[o]; ++q) acc += w[q] * src[idx[q]];
        dst[o] = acc;
      }
    }
  } else if (axis == 1) {
#pragma omp parallel for collapse(2) schedule(static)
    for (std::int64_t k = 0; k < nz; ++k)
      for (std::int64_t o = 0; o < oy; ++o) {
        float* dst = &out[static_cast<std::size_t>((k * oy + o) * ox)];
        const int* idx = &t.index[static_cast<std::size_t>(o) * t.stride];
        const float* w = &t.weight[static_cast<std::size_t>(o) * t.stride];
        for (std::int64_t i = 0; i < ox; ++i) dst[i] = 0;
        for (int q = 0; q < t.count[o]; ++q) {
          const float* src = &in[static_cast<std::size_t>((k * ny + idx[q]) * nx)];
          for (std::int64_t i = 0; i < ox; ++i) dst[i] += w[q] * src[i];
        }
      }
  } else {
    const std::int64_t plane = nx * ny;
#pragma omp parallel for collapse(2) schedule(static)
    for (std::int64_t o = 0; o < oz; ++o)
      for (std::int64_t j = 0; j < ny; ++j) {
        float* dst = &out[static_cast<std::size_t>(o * plane + j * nx)];
        const int* idx = &t.index[static_cast<std::size_t>(o) * t.stride];
        const float* w = &t.weight[static_cast<std::size_t>(o) * t.stride];
        for (std::int64_t i = 0; i < nx; ++i) dst[i] = 0;
        for (int q = 0; q < t.count[o]; ++q) {
          const float* src = &in[static_cast<std::size_t>(idx[q] * plane + j * nx)];
          for (std::int64_t i = 0; i < nx; ++i) dst[i] += w[q] * src[i];
        }
      }
  }
  return out;
}

void checkOptions(const LodOptions& opt) {
  if (!(opt.scale > 0 && opt.scale < 1)) throw Error("LOD scale must be in (0, 1), got " + std::to_string(opt.scale));
  if (opt.maxLevels < 1) throw Error("LOD maxLevels must be at least 1");
  if (!(opt.sigmaFactor > 0 && opt.sigmaFactor < 10)) throw Error("LOD sigmaFactor must be in (0, 10)");
  if (!(opt.truncation >= 1 && opt.truncation <= 10)) throw Error("LOD truncation must be in [1, 10]");
}

}  // namespace

std::vector<LevelDims> lodLevelDims(const LevelDims& dims, double scale, int maxLevels) {
  LodOptions o;
  o.scale = scale;
  o.maxLevels = maxLevels;
  checkOptions(o);
  for (int a = 0; a < 3; ++a)
    if (dims[a] < 1) throw Error("LOD: every axis needs at least one voxel");
  std::vector<LevelDims> out{dims};
  double f = 1;
  // Far enough that every axis of >= 2 voxels has dropped below 2 (the loop ends earlier).
  for (int step = 1; static_cast<int>(out.size()) < maxLevels && step < 10000; ++step) {
    f *= scale;
    LevelDims d = dims;
    bool tooSmall = false;
    for (int a = 0; a < 3; ++a) {
      if (dims[a] < 2) continue;
      d[a] = static_cast<int>(std::lround(dims[a] * f));
      if (d[a] < 2) tooSmall = true;
    }
    if (tooSmall) break;
    if (d != out.back()) out.push_back(d);
  }
  return out;
}

double lodSigma(int from, int to, double sigmaFactor) {
  if (from == to || to < 2) return 0.0;
  // Level 0 counts as band-limited by a Gaussian of sigmaFactor voxels; a level of spacing
  // ratio r gets the same relative bandwidth, sigmaFactor * r, and Gaussians compose in
  // quadrature, so the filter adds sigmaFactor * sqrt(r^2 - 1).
  const double r = static_cast<double>(from - 1) / (to - 1);
  return sigmaFactor * std::sqrt(r * r - 1);
}

Grid filterResample(const Grid& src, const LevelDims& dims, double sigmaFactor, double truncation, std::size_t* peakBytes) {
  const LevelDims din{src.nx, src.ny, src.nz};
  for (int a = 0; a < 3; ++a)
    if (dims[a] < 1 || dims[a] > din[a] || (din[a] >= 2 && dims[a] < 2))
      throw Error("LOD: cannot resample an axis of " + std::to_string(din[a]) + " voxels to " + std::to_string(dims[a]));
  Grid g;
  g.nx = dims[0];
  g.ny = dims[1];
  g.nz = dims[2];
  for (int a = 0; a < 3; ++a)
    g.spacing[a] = dims[a] > 1 ? src.spacing[a] * (din[a] - 1) / (dims[a] - 1) : src.spacing[a];
  g.opacityLength = src.opacityLength > 0 ? src.opacityLength : std::min({src.spacing.x, src.spacing.y, src.spacing.z});

  std::size_t peak = 0;
  std::vector<float> cur;  // empty: still the source
  LevelDims dcur = din;
  for (int a = 0; a < 3; ++a) {
    if (dims[a] == dcur[a]) continue;
    AxisTaps taps = makeTaps(din[a], dims[a], sigmaFactor, truncation);
    LevelDims dnext;
    std::vector<float> next = filterAxis(cur.empty() ? src.v : cur, dcur, a, taps, dnext);
    peak = std::max(peak, (cur.size() + next.size()) * sizeof(float));
    cur = std::move(next);
    dcur = dnext;
  }
  if (cur.empty()) cur = src.v;  // nothing to filter (same dims)
  peak = std::max(peak, cur.size() * sizeof(float));
  g.v = std::move(cur);
  if (peakBytes) *peakBytes = peak;
  return g;
}

LodHierarchy::LodHierarchy(std::shared_ptr<const Grid> level0, const LodOptions& opt, const Progress& progress)
    : opt_(opt) {
  checkOptions(opt_);
  if (!level0 || level0->v.empty()) throw Error("LOD: empty level-0 grid");
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<LevelDims> dims = lodLevelDims({level0->nx, level0->ny, level0->nz}, opt_.scale, opt_.maxLevels);
  const int count = static_cast<int>(dims.size());
  double totalWork = 0, done = 0;
  for (int l = 1; l < count; ++l) totalWork += static_cast<double>(dims[l][0]) * dims[l][1] * dims[l][2];

  std::size_t held = level0->v.size() * sizeof(float);
  buildPeakBytes_ = held;
  levels_.push_back(std::move(level0));
  if (progress) progress(count == 1 ? 1.0 : 0.0, 1, count);
  for (int l = 1; l < count; ++l) {
    std::size_t temp = 0;
    auto g = std::make_shared<Grid>(filterResample(*levels_[0], dims[l], opt_.sigmaFactor, opt_.truncation, &temp));
    buildPeakBytes_ = std::max(buildPeakBytes_, held + temp);
    held += g->v.size() * sizeof(float);
    levels_.push_back(std::move(g));
    done += static_cast<double>(dims[l][0]) * dims[l][1] * dims[l][2];
    if (progress) progress(done / totalWork, l + 1, count);
  }
  buildMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

LodHierarchy LodHierarchy::fromVolume(const Volume& vol, const LodOptions& opt, const Progress& progress) {
  return LodHierarchy(std::make_shared<Grid>(normalisedGrid(vol)), opt, progress);
}

double LodHierarchy::spacingRatio(int level) const {
  const Grid& g = grid(level);
  const Grid& g0 = *levels_[0];
  return std::max({g.spacing.x / g0.spacing.x, g.spacing.y / g0.spacing.y, g.spacing.z / g0.spacing.z});
}

std::size_t LodHierarchy::gridBytes() const {
  std::size_t b = 0;
  for (auto& g : levels_) b += g->v.size() * sizeof(float);
  return b;
}

}  // namespace tcvol
