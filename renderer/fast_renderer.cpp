#include "renderer/fast_renderer.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <string>

#include "renderer/error.h"
#include "renderer/memory_budget.h"
#include "renderer/traversal.h"

namespace tcvol {
namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }
}  // namespace

int resolveThreads(int requested) {
  const int n = requested > 0 ? requested : std::max(1, omp_get_num_procs());
  requireThreads(n);  // a count the system cannot start: tcvol's message, not the runtime's exit
  return n;
}

namespace {
// Ray packets with --simd (the default): the AVX2 build where the CPU has it. TCVOL_PACKETS=off
// or =portable overrides it, for measuring (docs/renderer.md, "Ray packets"); the image is the
// same for every choice.
Packets packetsFor(const Settings& s) {
  if (!s.simd) return Packets::Off;
  const char* e = std::getenv("TCVOL_PACKETS");
  if (e && std::string(e) == "off") return Packets::Off;
  if (e && std::string(e) == "portable") return Packets::Portable;
  return Packets::Auto;
}

void checkGrid(const Grid& g) {
  if (!g.summarised()) throw Error("internal: a grid whose brick ranges are not current (call Grid::summarise)");
  if (g.cx() > kMaxCells || g.cy() > kMaxCells || g.cz() > kMaxCells)
    throw Error("volumes of more than " + std::to_string(kMaxCells + 1) + " voxels along an axis are not supported");
}
}  // namespace

std::shared_ptr<const TfStructures> TfStructures::build(const Grid& g, const TransferFunction& tf) {
  checkGrid(g);
  auto t0 = Clock::now();
  auto s = std::make_shared<TfStructures>();
  s->tf = tf;
  s->bins.build(tf);
  s->cells = BoundaryCells::build(g, s->bins);
  s->empty = EmptyDistance::build(s->cells);
  s->buildMs = msSince(t0);
  return s;
}

FastRenderer::FastRenderer(std::shared_ptr<const Grid> grid) : grid_(std::move(grid)) {
  checkGrid(*grid_);
  setTransferFunction(TransferFunction());
}

FastRenderer::FastRenderer(std::shared_ptr<const Grid> grid, std::shared_ptr<const TfStructures> tf)
    : grid_(std::move(grid)) {
  checkGrid(*grid_);
  install(std::move(tf));
}

double FastRenderer::setTransferFunction(const TransferFunction& tf) {
  auto s = TfStructures::build(*grid_, tf);
  const double ms = s->buildMs;
  install(std::move(s));
  return ms;
}

void FastRenderer::install(std::shared_ptr<const TfStructures> tf) {
  if (!tf) throw Error("internal: no TF structures to install");
  tfs_ = std::move(tf);
  table_.stepRatio = -1;  // force a rebuild at the next frame
}

FrameStats FastRenderer::render(const Settings& s, const Camera& cam, Image& out) { return render(s, cam, out, depth_); }

FrameStats FastRenderer::render(const Settings& s, const Camera& cam, Image& out, DepthBuffers& buffers) {
  auto t0 = Clock::now();
  const DepthBuffers* depth = nullptr;
  double projectionMs = 0;
  // Cells larger than the image: every pixel is cast instead (the brute path, the same image),
  // so a frame's cost stays bounded by the image, not by the zoom.
  const bool project = cellFootprintPixels(cam, grid_->spacing) <= static_cast<double>(cam.width) * cam.height;
  if (s.mode == RenderMode::Fast && project) {
    auto tp = Clock::now();
    ProjectionTemplate tpl = ProjectionTemplate::build(cam, *grid_);
    buffers.reset(cam.width, cam.height);
    projectBoundaryCells(tfs_->cells, tpl, buffers, resolveThreads(s.threads));
    projectionMs = msSince(tp);
    depth = &buffers;
  }
  FrameStats st = traverse(s, cam, depth, out);
  st.projectionMs = projectionMs;
  if (depth) st.boundaryCells = tfs_->cells.cellCount;
  st.ms = msSince(t0);
  return st;
}

FrameStats FastRenderer::traverse(const Settings& s, const Camera& cam, const DepthBuffers* depth, Image& out) {
  if (depth && (depth->width != cam.width || depth->height != cam.height))
    throw Error("depth buffers of " + std::to_string(depth->width) + "x" + std::to_string(depth->height) +
                " for a camera of " + std::to_string(cam.width) + "x" + std::to_string(cam.height));
  auto t0 = Clock::now();
  FrameStats st;
  st.level = s.level;
  const int threads = resolveThreads(s.threads);
  const Grid& g = *grid_;
  const double L0 = std::min({g.spacing.x, g.spacing.y, g.spacing.z});
  const SampleLattice lattice = chooseLattice(cam, g, s);
  // Opacity correction is relative to the original L0 (an LOD level's L0 is larger).
  const double ratio = lattice.delta / (g.opacityLength > 0 ? g.opacityLength : L0);
  if (table_.stepRatio != ratio) table_.build(tfs_->tf, ratio);

  TraversalParams p;
  p.grid = &g;
  p.simd = s.simd;
  p.table = &table_;
  if (s.preintegrate && s.composite == Composite::Over) {
    preTable_.ensure(tfs_->tf, ratio);
    p.preintegration = &preTable_;
    p.opaqueBins = &tfs_->bins;
  }
  p.camera = cam;
  p.lattice = lattice;
  p.ert = static_cast<float>(s.ert);
  p.shading = s.shading;
  p.adaptiveDepth = s.adaptiveDepth;
  p.densityThreshold = static_cast<float>(s.densityThreshold);
  p.imageRegion = s.mode == RenderMode::Fast ? s.imageRegion : 1;
  p.colorThreshold = static_cast<float>(s.colorThreshold);
  p.schedule = s.schedule;
  p.emptyDistance = s.mode == RenderMode::Fast && s.emptySkip ? &tfs_->empty : nullptr;
  std::copy(s.background, s.background + 3, p.background);
  p.clip = s.clip;
  p.composite = s.composite;
  p.packets = packetsFor(s);

  auto tt = Clock::now();
  TraversalCounts c = traverseImage(p, depth, out, threads);
  st.traversalMs = msSince(tt);
  st.traversalBusyMs = c.busyMs;
  st.samples = c.samples;
  st.samplesNeeded = c.samplesNeeded;
  st.castPixels = c.castPixels;
  st.viablePixels = c.viablePixels;
  st.packetRays = c.packetRays;
  st.ms = msSince(t0);
  return st;
}

FastRenderer::Memory FastRenderer::memory() const {
  Memory m;
  m.voxels = grid_->voxelBytes();
  m.voxelsShared = grid_->sharesVolumeBytes();
  m.bricks = grid_->bricks.bytes();
  m.boundaryCells = tfs_->cells.bytes();
  m.emptyDistance = tfs_->empty.bytes();
  m.tfTable = table_.rgba.capacity() * sizeof(float) + tfs_->bins.prefix.capacity() * sizeof(int) + preTable_.bytes();
  m.depthBuffers = (depth_.zn.capacity() + depth_.zf.capacity()) * sizeof(depth_.zn[0]);
  return m;
}

}  // namespace tcvol
