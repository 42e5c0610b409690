#include "lod/lod_hierarchy.h"
#include "lod/lod_part.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>

#include <omp.h>

#include "renderer/error.h"
#include "renderer/parallel_guard.h"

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

// Outputs [outLo, outHi) of the whole axis of `to` voxels, made from a whole axis of `from`
// voxels of which the source holds [srcLo, srcLo + srcCount) (all of it for a whole grid): a
// part's level has the very taps and weights of the whole level's voxels (lod/lod_part.h).
AxisTaps makeTaps(int from, int to, double sigmaFactor, double truncation, int outLo, int outHi, int srcLo,
                  int srcCount) {
  AxisTaps t;
  const double sigma = lodSigma(from, to, sigmaFactor);
  t.identity = (from == to);
  const double ratio = to > 1 ? static_cast<double>(from - 1) / (to - 1) : 0.0;
  const double radius = sigma * truncation;
  t.stride = t.identity ? 1 : 2 * static_cast<int>(std::ceil(radius)) + 2;
  const int outs = outHi - outLo;
  t.count.assign(outs, 0);
  t.index.assign(static_cast<std::size_t>(outs) * t.stride, 0);
  t.weight.assign(static_cast<std::size_t>(outs) * t.stride, 0.f);
  auto local = [&](int m) {  // a whole source index in the source's own voxels
    const int i = m - srcLo;
    if (i < 0 || i >= srcCount) throw Error("internal: a LOD filter tap outside the part's source voxels");
    return i;
  };
  for (int oi = 0; oi < outs; ++oi) {
    const int o = outLo + oi;
    int* idx = &t.index[static_cast<std::size_t>(oi) * t.stride];
    float* w = &t.weight[static_cast<std::size_t>(oi) * t.stride];
    if (t.identity) {
      idx[0] = local(o);
      w[0] = 1;
      t.count[oi] = 1;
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
      idx[n] = local(std::clamp(m, 0, from - 1));  // clamp to edge: replicate the border voxel
      sum += w2[n];
    }
    for (int q = 0; q < n; ++q) w[q] = static_cast<float>(w2[q] / sum);
    t.count[oi] = n;
  }
  return t;
}

// One x-then-y filtered source slice: ox x oy floats.
template <class T>
void filterSlice(const T* slice, int nx, int ny, const AxisTaps& tx, const AxisTaps& ty, std::vector<float>& rows,
                 float* out) {
  const int ox = static_cast<int>(tx.count.size()), oy = static_cast<int>(ty.count.size());
  rows.resize(static_cast<std::size_t>(ox) * ny);
  for (int j = 0; j < ny; ++j) {
    const T* src = slice + static_cast<std::size_t>(j) * nx;
    float* dst = rows.data() + static_cast<std::size_t>(j) * ox;
    for (int o = 0; o < ox; ++o) {
      const int* idx = &tx.index[static_cast<std::size_t>(o) * tx.stride];
      const float* w = &tx.weight[static_cast<std::size_t>(o) * tx.stride];
      float acc = 0;
      for (int q = 0; q < tx.count[o]; ++q) acc += w[q] * static_cast<float>(src[idx[q]]);
      dst[o] = acc;
    }
  }
  for (int o = 0; o < oy; ++o) {
    float* dst = out + static_cast<std::size_t>(o) * ox;
    const int* idx = &ty.index[static_cast<std::size_t>(o) * ty.stride];
    const float* w = &ty.weight[static_cast<std::size_t>(o) * ty.stride];
    for (int i = 0; i < ox; ++i) dst[i] = 0;
    for (int q = 0; q < ty.count[o]; ++q) {
      const float* src = rows.data() + static_cast<std::size_t>(idx[q]) * ox;
      for (int i = 0; i < ox; ++i) dst[i] += w[q] * src[i];
    }
  }
}

// Streams the source slab by slab (docs/lod.md, "Building"): each thread owns a contiguous
// range of output slices and keeps only the x-y filtered source slices its z taps need, so
// the temporaries are a few slices per thread, never a float copy of the volume.
template <class T>
std::size_t filterInto(const T* src, const LevelDims& din, const AxisTaps& tx, const AxisTaps& ty, const AxisTaps& tz,
                       Grid& out) {
  const int ox = out.nx, oy = out.ny, oz = out.nz;
  const std::size_t plane = static_cast<std::size_t>(ox) * oy;
  const std::size_t srcPlane = static_cast<std::size_t>(din[0]) * din[1];
  const std::uint32_t maxCode = out.maxCode();
  std::size_t perThread = 0;
  ParallelGuard guard("lod.filter");  // renderer/parallel_guard.h
#pragma omp parallel
  {
    const int slots = tz.stride;
    std::vector<std::vector<float>> cache;
    std::vector<int> cached;
    std::vector<float> rows, acc;
    guard.run([&] {  // a thread whose buffers fail skips its slices (the guard's failure)
      cache.assign(static_cast<std::size_t>(slots), std::vector<float>(plane));
      cached.assign(static_cast<std::size_t>(slots), -1);
      acc.assign(plane, 0.f);
    });
    int next = 0;
    auto sliceOf = [&](int s) -> const float* {
      for (int c = 0; c < slots; ++c)
        if (cached[c] == s) return cache[c].data();
      const int c = next;
      next = (next + 1) % slots;
      filterSlice(src + static_cast<std::size_t>(s) * srcPlane, din[0], din[1], tx, ty, rows, cache[c].data());
      cached[c] = s;
      return cache[c].data();
    };
#pragma omp for schedule(static)
    for (int o = 0; o < oz; ++o) guard.run([&] {
      const int* idx = &tz.index[static_cast<std::size_t>(o) * tz.stride];
      const float* w = &tz.weight[static_cast<std::size_t>(o) * tz.stride];
      std::fill(acc.begin(), acc.end(), 0.f);
      for (int q = 0; q < tz.count[o]; ++q) {
        const float* sl = sliceOf(idx[q]);
        for (std::size_t i = 0; i < plane; ++i) acc[i] += w[q] * sl[i];
      }
      const std::size_t base = static_cast<std::size_t>(o) * plane;
      for (std::size_t i = 0; i < plane; ++i) {
        const float c = std::min(std::max(acc[i], 0.f), static_cast<float>(maxCode));
        out.setCode(base + i, static_cast<std::uint32_t>(std::lround(c)));
      }
    });
#pragma omp single
    perThread = (static_cast<std::size_t>(slots) + 1) * plane * sizeof(float) + rows.capacity() * sizeof(float);
  }
  guard.rethrow();
  return perThread;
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
  return filterResampleBox(src, dims, {0, 0, 0}, dims, sigmaFactor, truncation, peakBytes);
}

Grid filterResampleBox(const Grid& src, const LevelDims& dims, const LevelDims& outLo, const LevelDims& outHi,
                       double sigmaFactor, double truncation, std::size_t* peakBytes) {
  const LevelDims din = src.wholeDims();
  for (int a = 0; a < 3; ++a) {
    if (dims[a] < 1 || dims[a] > din[a] || (din[a] >= 2 && dims[a] < 2))
      throw Error("LOD: cannot resample an axis of " + std::to_string(din[a]) + " voxels to " + std::to_string(dims[a]));
    if (outLo[a] < 0 || outHi[a] > dims[a] || outLo[a] >= outHi[a]) throw Error("LOD: an empty or outside box of a level");
  }
  glm::dvec3 spacing;
  for (int a = 0; a < 3; ++a)
    spacing[a] = dims[a] > 1 ? src.spacing[a] * (din[a] - 1) / (dims[a] - 1) : src.spacing[a];
  // A level keeps its source's code: 8-bit levels of 8-bit data (the quantisation, 1/510 at
  // most, is far below what the low-pass changes), 16-bit otherwise.
  Grid g = Grid::zeros(outHi[0] - outLo[0], outHi[1] - outLo[1], outHi[2] - outLo[2], spacing, src.code);
  if (src.isPart() || outLo != LevelDims{0, 0, 0} || outHi != dims) {
    g.offset = outLo;  // a part of the whole level (renderer/grid.h)
    g.whole = dims;
  }
  g.opacityLength = src.opacityLength > 0 ? src.opacityLength : std::min({src.spacing.x, src.spacing.y, src.spacing.z});
  const AxisTaps tx = makeTaps(din[0], dims[0], sigmaFactor, truncation, outLo[0], outHi[0], src.offset[0], src.nx);
  const AxisTaps ty = makeTaps(din[1], dims[1], sigmaFactor, truncation, outLo[1], outHi[1], src.offset[1], src.ny);
  const AxisTaps tz = makeTaps(din[2], dims[2], sigmaFactor, truncation, outLo[2], outHi[2], src.offset[2], src.nz);
  const LevelDims own{src.nx, src.ny, src.nz};
  std::size_t perThread = src.code == VoxelCode::U8 ? filterInto(src.u8(), own, tx, ty, tz, g)
                                                    : filterInto(src.u16(), own, tx, ty, tz, g);
  g.summarise();
  if (peakBytes) *peakBytes = perThread * static_cast<std::size_t>(std::max(1, omp_get_max_threads()));
  return g;
}

LodHierarchy::LodHierarchy(std::shared_ptr<const Grid> level0, const LodOptions& opt, bool)
    : opt_(opt) {
  checkOptions(opt_);
  if (!level0 || level0->empty()) throw Error("LOD: empty level-0 grid");
  dims_ = lodLevelDims(level0->wholeDims(), opt_.scale, opt_.maxLevels);
  const LevelDims& din = dims_[0];
  for (const LevelDims& d : dims_) {
    glm::dvec3 sp;
    for (int a = 0; a < 3; ++a) sp[a] = d[a] > 1 ? level0->spacing[a] * (din[a] - 1) / (d[a] - 1) : level0->spacing[a];
    spacing_.push_back(sp);
  }
  levels_.resize(dims_.size());
  built_ = std::make_unique<std::atomic<bool>[]>(dims_.size());
  for (std::size_t l = 0; l < dims_.size(); ++l) built_[l].store(false);
  buildPeakBytes_ = level0->voxelBytes() + level0->bricks.bytes();
  levels_[0] = std::move(level0);
  built_[0].store(true, std::memory_order_release);
}

LodHierarchy::LodHierarchy(std::shared_ptr<const Grid> level0, const LodOptions& opt, const Progress& progress)
    : LodHierarchy(std::move(level0), opt, true) {
  const auto t0 = std::chrono::steady_clock::now();
  const int count = levelCount();
  double totalWork = 0, done = 0;
  for (int l = 1; l < count; ++l) totalWork += static_cast<double>(dims_[l][0]) * dims_[l][1] * dims_[l][2];
  if (progress) progress(count == 1 ? 1.0 : 0.0, 1, count);
  for (int l = 1; l < count; ++l) {
    buildLevel(l);
    done += static_cast<double>(dims_[l][0]) * dims_[l][1] * dims_[l][2];
    if (progress) progress(done / totalWork, l + 1, count);
  }
  buildMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

LodHierarchy LodHierarchy::forPart(std::shared_ptr<const Grid> level0, const LodPartCells& cells, const LodOptions& opt) {
  LodHierarchy h(std::move(level0), opt, true);
  h.part_ = cells;
  for (int l = 1; l < h.levelCount(); ++l) h.buildLevel(l);
  return h;
}

std::shared_ptr<LodHierarchy> LodHierarchy::deferred(std::shared_ptr<const Grid> level0, const LodOptions& opt) {
  return std::shared_ptr<LodHierarchy>(new LodHierarchy(std::move(level0), opt, true));
}

void LodHierarchy::buildLevel(int level) {
  if (level < 0 || level >= levelCount()) throw Error("LOD: no level " + std::to_string(level));
  if (built(level)) return;
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t temp = 0;
  const LevelDims& d = dims_[static_cast<std::size_t>(level)];
  std::shared_ptr<Grid> g;
  if (part_) {
    const LodPartBox box = lodPartVoxels(dims_[0], d, *part_);
    g = std::make_shared<Grid>(filterResampleBox(*levels_[0], d, box.lo, box.hi, opt_.sigmaFactor, opt_.truncation, &temp));
  } else {
    g = std::make_shared<Grid>(filterResample(*levels_[0], d, opt_.sigmaFactor, opt_.truncation, &temp));
  }
  buildPeakBytes_ = std::max(buildPeakBytes_, gridBytes() + temp);
  levels_[static_cast<std::size_t>(level)] = std::move(g);
  built_[static_cast<std::size_t>(level)].store(true, std::memory_order_release);
  buildMs_ += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

std::shared_ptr<const Grid> LodHierarchy::gridPtr(int level) const {
  if (level < 0 || level >= levelCount()) throw Error("LOD: no level " + std::to_string(level));
  if (!built(level)) throw Error("internal: level " + std::to_string(level) + " is not built yet");
  return levels_[static_cast<std::size_t>(level)];
}

LodHierarchy LodHierarchy::fromVolume(const Volume& vol, const LodOptions& opt, const Progress& progress) {
  return LodHierarchy(std::make_shared<Grid>(normalisedGrid(vol)), opt, progress);
}

double LodHierarchy::spacingRatio(int level) const {
  const glm::dvec3& s = spacing(level);
  const glm::dvec3& s0 = spacing_[0];
  return std::max({s.x / s0.x, s.y / s0.y, s.z / s0.z});
}

std::size_t LodHierarchy::gridBytes() const {
  std::size_t b = 0;
  for (int l = 0; l < levelCount(); ++l)
    if (built(l)) b += levels_[static_cast<std::size_t>(l)]->voxelBytes() + levels_[static_cast<std::size_t>(l)]->bricks.bytes();
  return b;
}

}  // namespace tcvol
