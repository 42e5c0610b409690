#include "lod/lod_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include <glm/geometric.hpp>

#include "renderer/clock.h"
#include "renderer/error.h"
#include "renderer/parallel_guard.h"

namespace tcvol {

Camera downsampledCamera(const Camera& full, double d) {
  Camera c = full;
  c.width = std::max(1, static_cast<int>(std::ceil(full.width / d - 1e-9)));
  c.height = std::max(1, static_cast<int>(std::ceil(full.height / d - 1e-9)));
  c.scale = full.scale * d;
  // Full-image coordinate X (pixel x's centre at x + 0.5) maps to X / d in the coarse image.
  c.panX = (full.width * 0.5 + full.panX) / d - c.width * 0.5;
  c.panY = (full.height * 0.5 + full.panY) / d - c.height * 0.5;
  return c;
}

Camera rowRangeCamera(const Camera& full, int y0, int y1) {
  Camera c = full;
  c.height = y1 - y0;
  c.panY = full.panY + (full.height - c.height) * 0.5 - y0;
  return c;
}

void upscaleBilinear(const Image& small, double d, int width, int height, Image& out) {
  out.reshape(width, height);
  const int sw = small.width, sh = small.height;
  // Per column: the two source columns and the weight, once.
  std::vector<int> x0(width), x1(width);
  std::vector<float> fx(width);
  for (int x = 0; x < width; ++x) {
    double u = std::clamp((x + 0.5) / d - 0.5, 0.0, static_cast<double>(sw - 1));
    int i = std::min(static_cast<int>(u), sw - 1);
    x0[x] = i;
    x1[x] = std::min(i + 1, sw - 1);
    fx[x] = static_cast<float>(u - i);
  }
  ParallelGuard guard("lod.upsample");  // renderer/parallel_guard.h
#pragma omp parallel for schedule(static)
  for (int y = 0; y < height; ++y) guard.run([&] {
    double v = std::clamp((y + 0.5) / d - 0.5, 0.0, static_cast<double>(sh - 1));
    int j = std::min(static_cast<int>(v), sh - 1), j1 = std::min(j + 1, sh - 1);
    float fy = static_cast<float>(v - j);
    float* o = out.pixel(0, y);
    for (int x = 0; x < width; ++x) {
      const float *a = small.pixel(x0[x], j), *b = small.pixel(x1[x], j), *c = small.pixel(x0[x], j1),
                  *e = small.pixel(x1[x], j1);
      for (int ch = 0; ch < 4; ++ch) {
        float top = a[ch] + fx[x] * (b[ch] - a[ch]), bot = c[ch] + fx[x] * (e[ch] - c[ch]);
        o[4 * x + ch] = top + fy * (bot - top);
      }
    }
  });
  guard.rethrow();
}

LodRenderer::LodRenderer(std::shared_ptr<const LodHierarchy> lod, Start start) : lod_(std::move(lod)) {
  if (!lod_) throw Error("LodRenderer needs a hierarchy");
  renderers_.resize(static_cast<std::size_t>(lod_->levelCount()));
  levelVersion_.assign(renderers_.size(), 0);
  if (start == DefaultTf) setTransferFunction(TransferFunction());
}

double LodRenderer::setTransferFunction(const TransferFunction& tf) {
  const auto t0 = Clock::now();
  const std::uint64_t v = newTransferFunction();
  for (int l = 0; l < levelCount(); ++l)
    if (lod_->built(l)) install(l, TfStructures::build(lod_->grid(l), tf), v);
  return msSince(t0);
}

bool LodRenderer::install(int level, std::shared_ptr<const TfStructures> s, std::uint64_t version) {
  if (level < 0 || level >= levelCount()) throw Error("install: no level " + std::to_string(level));
  if (version != tfVersion_) return false;
  auto& r = renderers_[static_cast<std::size_t>(level)];
  if (r) r->install(std::move(s));
  else r = std::make_unique<FastRenderer>(lod_->gridPtr(level), std::move(s));
  levelVersion_[static_cast<std::size_t>(level)] = version;
  return true;
}

bool LodRenderer::ready(int level) const {
  return level >= 0 && level < levelCount() && renderers_[static_cast<std::size_t>(level)] &&
         levelVersion_[static_cast<std::size_t>(level)] == tfVersion_;
}

std::shared_ptr<const TfStructures> LodRenderer::structures(int level) const {
  const auto& r = renderers_.at(static_cast<std::size_t>(level));
  return r ? r->structures() : nullptr;
}

std::vector<LevelInfo> LodRenderer::levelInfo() const {
  std::vector<LevelInfo> out;
  for (int l = 0; l < levelCount(); ++l) {
    const LevelDims& d = lod_->dims(l);
    const glm::dvec3& sp = lod_->spacing(l), &s0 = lod_->spacing(0);
    LevelInfo li;
    li.nx = d[0];
    li.ny = d[1];
    li.nz = d[2];
    li.spacingRatio = lod_->spacingRatio(l);
    li.l0 = std::min({sp.x, sp.y, sp.z});
    li.l0Original = std::min({s0.x, s0.y, s0.z});
    li.diagonal = 2 * std::sqrt(glm::dot(lod_->halfExtent(), lod_->halfExtent()));
    li.ready = ready(l);
    li.boundaryCells = li.ready ? renderers_[static_cast<std::size_t>(l)]->boundaryCells().cellCount : 0;
    out.push_back(li);
  }
  return out;
}

FrameStats LodRenderer::render(const LodFrame& f, Image& out, int slot) {
  const auto t0 = Clock::now();
  const Settings& s = f.settings;
  if (s.level < 0 || s.level >= levelCount())
    throw Error("level " + std::to_string(s.level) + " out of range: the hierarchy has levels 0.." +
                std::to_string(levelCount() - 1));
  if (!(f.downsample >= 1 && f.downsample <= 64)) throw Error("downsample must be in [1, 64]");
  if (s.mode == RenderMode::Reference) throw Error("the LOD renderer runs the fast or brute-force path only");
  if (slot < 0 || slot >= kPieceSlots) throw Error("piece slot out of range");
  if (!ready(s.level))
    throw Error("internal: level " + std::to_string(s.level) + " is not ready (its structures are being prepared)");
  FastRenderer& r = *renderers_[static_cast<std::size_t>(s.level)];
  const Camera full = Camera::make(s.camera, lod_->halfExtent(), s.width, s.height);
  out.reshape(s.width, s.height);
  FrameStats st;
  if (f.piece) {
    st = renderPiece(f, full, pieces_[slot], out);
  } else if (f.downsample == 1) {
    st = r.render(s, full, out, depth_);
  } else {
    st = r.render(s, downsampledCamera(full, f.downsample), small_, depth_);
    upscaleBilinear(small_, f.downsample, s.width, s.height, out);
  }
  if (!f.piece) st.boundaryCells = r.boundaryCells().cellCount;
  st.level = s.level;
  st.ms = msSince(t0);
  return st;
}

namespace {

// Same frame: the same rays and depth buffers (size, camera, mode, level), so that the pieces
// of one frame fit together.
bool sameFrame(const Settings& a, const Settings& b) { return sameFields(a, b, kRoleGeometry | kRoleLevel); }

}  // namespace

FrameStats LodRenderer::renderPiece(const LodFrame& f, const Camera& full, PieceState& p, Image& out) {
  const Settings& s = f.settings;
  FastRenderer& r = *renderers_[static_cast<std::size_t>(s.level)];
  if (f.downsample != 1) throw Error("a frame in pieces needs downsample 1");
  const bool fast = s.mode == RenderMode::Fast;
  FrameStats st;
  if (f.projectEnd > f.projectBegin) {
    if (!(f.projectBegin >= 0 && f.projectEnd <= 1)) throw Error("projection part outside [0, 1]");
    if (f.projectBegin == 0) {
      p.settings = s;
      p.started = true;
      p.projected = 0;
      p.depth.reset(s.width, s.height);
    } else if (!p.started || !sameFrame(s, p.settings) || f.projectBegin != p.projected) {
      throw Error("projection piece out of order or of another frame");
    }
    if (fast) {
      const auto tp = Clock::now();
      // The runs holding cells [begin, end) of the count, by cumulative cell count.
      const BoundaryCells& all = r.boundaryCells();
      const double total = static_cast<double>(all.cellCount);
      const auto first = static_cast<std::uint64_t>(std::llround(f.projectBegin * total));
      const auto last = static_cast<std::uint64_t>(std::llround(f.projectEnd * total));
      BoundaryCells part;
      std::uint64_t acc = 0;
      for (const CellRun& run : all.runs) {
        const std::uint64_t at = acc;
        acc += static_cast<std::uint64_t>(run.count);
        if (at >= first && at < last) {
          part.runs.push_back(run);
          part.cellCount += static_cast<std::uint64_t>(run.count);
        }
      }
      projectBoundaryCells(part, ProjectionTemplate::build(full, r.grid()), p.depth, resolveThreads(s.threads));
      st.projectionMs = msSince(tp);
      st.boundaryCells = part.cellCount;
    }
    p.projected = f.projectEnd;
  }
  if (f.rowEnd > f.rowBegin) {
    if (!p.started || !sameFrame(s, p.settings) || p.projected < 1)
      throw Error("rows of a frame whose projection is not complete");
    const int y0 = std::clamp(f.rowBegin, 0, s.height), y1 = std::clamp(f.rowEnd, 0, s.height);
    if (y1 <= y0) throw Error("empty row range");
    const Camera rows = rowRangeCamera(full, y0, y1);
    const DepthBuffers* depth = nullptr;
    if (fast) {
      rowDepth_.width = s.width;
      rowDepth_.height = y1 - y0;
      const std::size_t from = static_cast<std::size_t>(y0) * s.width, to = static_cast<std::size_t>(y1) * s.width;
      rowDepth_.zn.assign(p.depth.zn.begin() + static_cast<std::ptrdiff_t>(from), p.depth.zn.begin() + static_cast<std::ptrdiff_t>(to));
      rowDepth_.zf.assign(p.depth.zf.begin() + static_cast<std::ptrdiff_t>(from), p.depth.zf.begin() + static_cast<std::ptrdiff_t>(to));
      depth = &rowDepth_;
    }
    FrameStats t = r.traverse(s, rows, depth, small_);
    std::copy(small_.rgba.begin(), small_.rgba.end(), out.rgba.begin() + static_cast<std::ptrdiff_t>(y0) * s.width * 4);
    st.traversalMs = t.traversalMs;
    st.traversalBusyMs = t.traversalBusyMs;
    st.samples = t.samples;
    st.castPixels = t.castPixels;
    st.viablePixels = t.viablePixels;
  }
  return st;
}

FastRenderer::Memory LodRenderer::levelMemory() const {
  FastRenderer::Memory sum;
  for (auto& r : renderers_) {
    if (!r) continue;
    const FastRenderer::Memory m = r->memory();
    sum.voxels += m.voxels;
    sum.bricks += m.bricks;
    sum.boundaryCells += m.boundaryCells;
    sum.emptyDistance += m.emptyDistance;
    sum.tfTable += m.tfTable;
    sum.depthBuffers += m.depthBuffers;
  }
  return sum;
}

std::size_t LodRenderer::scratchBytes() const {
  std::size_t b = (small_.rgba.capacity() + rowDepth_.zn.capacity() + rowDepth_.zf.capacity() + depth_.zn.capacity() +
                   depth_.zf.capacity()) *
                  sizeof(float);
  for (const PieceState& p : pieces_) b += (p.depth.zn.capacity() + p.depth.zf.capacity()) * sizeof(float);
  return b;
}

std::size_t LodRenderer::memoryBytes() const { return levelMemory().total() + scratchBytes(); }

}  // namespace tcvol
