#include "renderer/projection.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include <glm/mat3x3.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include <omp.h>

#include "renderer/parallel_guard.h"

namespace tcvol {
namespace {

// A plane n . x = c in the cell's unit coordinates (alpha, beta, gamma).
struct Plane {
  glm::dvec3 n;
  double c;
};

// Min and max of t over {x in [0,1]^3 : X(x) in [x0, x1], Y(x) in [y0, y1]} by enumerating
// the vertices of that polytope (triples of active planes). False if the polytope is empty.
bool crossingRange(const glm::dvec3& X, const glm::dvec3& Y, const glm::dvec3& T, double x0, double x1, double y0,
                   double y1, double& tmin, double& tmax) {
  Plane planes[10] = {{{1, 0, 0}, 0}, {{1, 0, 0}, 1}, {{0, 1, 0}, 0}, {{0, 1, 0}, 1}, {{0, 0, 1}, 0},
                      {{0, 0, 1}, 1}, {X, x0},        {X, x1},        {Y, y0},        {Y, y1}};
  constexpr double kTol = 1e-7;  // feasibility slack: err on the side of including
  bool any = false;
  tmin = std::numeric_limits<double>::infinity();
  tmax = -tmin;
  for (int p = 0; p < 10; ++p)
    for (int q = p + 1; q < 10; ++q)
      for (int r = q + 1; r < 10; ++r) {
        glm::dmat3 m(planes[p].n, planes[q].n, planes[r].n);  // columns; we need rows
        glm::dmat3 mt = glm::transpose(m);
        double det = glm::determinant(mt);
        if (std::abs(det) < 1e-12) continue;
        glm::dvec3 x = glm::inverse(mt) * glm::dvec3(planes[p].c, planes[q].c, planes[r].c);
        if (x.x < -kTol || x.x > 1 + kTol || x.y < -kTol || x.y > 1 + kTol || x.z < -kTol || x.z > 1 + kTol) continue;
        double sx = glm::dot(X, x), sy = glm::dot(Y, x);
        double sTol = kTol * (1 + std::abs(x0) + std::abs(y0) + std::abs(x1) + std::abs(y1));
        if (sx < x0 - sTol || sx > x1 + sTol || sy < y0 - sTol || sy > y1 + sTol) continue;
        double t = glm::dot(T, x);
        tmin = std::min(tmin, t);
        tmax = std::max(tmax, t);
        any = true;
      }
  return any;
}

}  // namespace

ProjectionTemplate ProjectionTemplate::build(const Camera& cam, const Grid& g) {
  ProjectionTemplate tpl;
  glm::dvec3 o = g.origin();
  tpl.p0 = cam.project(o);
  glm::dvec3 px = cam.project(o + glm::dvec3(g.spacing.x, 0, 0)) - tpl.p0;
  glm::dvec3 py = cam.project(o + glm::dvec3(0, g.spacing.y, 0)) - tpl.p0;
  glm::dvec3 pz = cam.project(o + glm::dvec3(0, 0, g.spacing.z)) - tpl.p0;
  tpl.a = px;
  tpl.b = py;
  tpl.c = pz;
  // Screen x, y and t of the cell point (alpha, beta, gamma) relative to the origin corner.
  glm::dvec3 X(px.x, py.x, pz.x), Y(px.y, py.y, pz.y), T(px.z, py.z, pz.z);
  double xmin = 0, xmax = 0, ymin = 0, ymax = 0;
  for (int c = 0; c < 8; ++c) {
    glm::dvec3 q(c & 1, (c >> 1) & 1, c >> 2);
    xmin = std::min(xmin, glm::dot(X, q));
    xmax = std::max(xmax, glm::dot(X, q));
    ymin = std::min(ymin, glm::dot(Y, q));
    ymax = std::max(ymax, glm::dot(Y, q));
  }
  // Pixel (ix + dx) sees the cell at screen offset dx - phase, phase in [0, 1].
  const double pad = 1e-3 * std::min({g.spacing.x, g.spacing.y, g.spacing.z});
  for (int dy = static_cast<int>(std::floor(ymin)) - 1; dy <= static_cast<int>(std::ceil(ymax)) + 1; ++dy)
    for (int dx = static_cast<int>(std::floor(xmin)) - 1; dx <= static_cast<int>(std::ceil(xmax)) + 1; ++dx) {
      double tmin, tmax;
      if (crossingRange(X, Y, T, dx - 1.0, dx, dy - 1.0, dy, tmin, tmax))
        tpl.entries.push_back({dx, dy, static_cast<float>(tmin - pad), static_cast<float>(tmax + pad)});
    }
  return tpl;
}

double cellFootprintPixels(const Camera& cam, const glm::dvec3& spacing) {
  const double side = glm::length(spacing) / cam.scale + 3;
  return side * side;
}

void DepthBuffers::reset(int w, int h) {
  width = w;
  height = h;
  zn.assign(static_cast<std::size_t>(w) * h, std::numeric_limits<float>::infinity());
  zf.assign(static_cast<std::size_t>(w) * h, -std::numeric_limits<float>::infinity());
}

namespace {

void projectRange(const BoundaryCells& cells, std::size_t first, std::size_t last, const ProjectionTemplate& tpl,
                  float* zn, float* zf, int W, int H) {
  const int ne = static_cast<int>(tpl.entries.size());
  const TemplateEntry* e = tpl.entries.data();
  for (std::size_t r = first; r < last; ++r) {
    const CellRun& run = cells.runs[r];
    // Start of the run by multiply-adds, then additions along x.
    glm::dvec3 p = tpl.p0 + tpl.a * static_cast<double>(run.i0) + tpl.b * static_cast<double>(run.j) +
                   tpl.c * static_cast<double>(run.k);
    for (int n = 0; n < run.count; ++n, p += tpl.a) {
      const int ix = static_cast<int>(std::floor(p.x)), iy = static_cast<int>(std::floor(p.y));
      const float t = static_cast<float>(p.z);
      for (int q = 0; q < ne; ++q) {
        const int x = ix + e[q].dx, y = iy + e[q].dy;
        if (static_cast<unsigned>(x) >= static_cast<unsigned>(W) || static_cast<unsigned>(y) >= static_cast<unsigned>(H))
          continue;
        const std::size_t i = static_cast<std::size_t>(y) * W + x;
        zn[i] = std::min(zn[i], t + e[q].tNear);
        zf[i] = std::max(zf[i], t + e[q].tFar);
      }
    }
  }
}

}  // namespace

namespace {

// The partial buffers of one calling thread, kept from frame to frame (docs/architecture.md,
// "Memory that stays flat"). `clean` means every entry holds the empty value: the merge
// leaves them so, and only a resize or a failed frame makes them be reset again.
struct PartialDepth {
  std::vector<DepthBuffers> buffers;
  bool clean = false;
};

}  // namespace

void projectBoundaryCells(const BoundaryCells& cells, const ProjectionTemplate& tpl, DepthBuffers& depth, int threads) {
  const int W = depth.width, H = depth.height;
  const std::size_t nRuns = cells.runs.size();
  if (threads <= 1 || nRuns < 64) {
    projectRange(cells, 0, nRuns, tpl, depth.zn.data(), depth.zf.data(), W, H);
    return;
  }
  // Object partition in chunks: contiguous run ranges of equal run count, several per thread,
  // taken in order by whichever thread is free. Fixed halves of equal cell count left one
  // thread waiting for about a third of the other's time (the runs' lengths, the footprints
  // clipped at the image border, the cache: equal counts are not equal work); with chunks the
  // wait is one chunk at most, and cutting them by runs needs no serial pass over the runs.
  // Each thread writes into its own buffers: thread 0 into `depth`.
  const int chunks = threads * kProjectionChunksPerThread;
  auto chunkBegin = [&](int c) { return nRuns * static_cast<std::size_t>(c) / static_cast<std::size_t>(chunks); };
  // (A reference, so that the region's threads all use the calling thread's buffers.)
  thread_local PartialDepth kept;
  PartialDepth& partial = kept;
  if (partial.buffers.size() != static_cast<std::size_t>(threads - 1)) {
    partial.buffers.resize(static_cast<std::size_t>(threads - 1));
    partial.clean = false;
  }
  for (const auto& pb : partial.buffers)
    if (pb.width != W || pb.height != H) partial.clean = false;
  const bool resetFirst = !partial.clean;
  partial.clean = false;  // until the merge below has emptied them again
  std::atomic<int> next{0};
  int team = threads;
  ParallelGuard guard("projection");  // a failed allocation of a partial buffer: an Error after the region
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    if (t == 0) team = omp_get_num_threads();
    // A team smaller than asked for leaves some buffers untouched (and empty); every chunk
    // is still taken by some thread.
    guard.run([&] {
      float *zn = depth.zn.data(), *zf = depth.zf.data();
      if (t > 0) {
        DepthBuffers& pb = partial.buffers[static_cast<std::size_t>(t - 1)];
        if (resetFirst) pb.reset(W, H);
        zn = pb.zn.data();
        zf = pb.zf.data();
      }
      for (int c = next.fetch_add(1, std::memory_order_relaxed); c < chunks; c = next.fetch_add(1, std::memory_order_relaxed))
        projectRange(cells, chunkBegin(c), chunkBegin(c + 1), tpl, zn, zf, W, H);
    });
  }
  guard.rethrow();
  if (resetFirst)  // the buffers of threads the team did not have are reset here
    for (std::size_t k = static_cast<std::size_t>(std::max(0, team - 1)); k < partial.buffers.size(); ++k)
      partial.buffers[k].reset(W, H);
  // Merge once, by min / max, in bands of pixels; each partial entry is emptied as it is read,
  // so the next frame of this size needs no reset.
  const std::int64_t total = static_cast<std::int64_t>(W) * H;
  constexpr std::int64_t kBand = 4096;
  const std::int64_t bands = (total + kBand - 1) / kBand;
  const float inf = std::numeric_limits<float>::infinity();
  ParallelGuard merge("projection.merge");
#pragma omp parallel for num_threads(threads) schedule(static)
  for (std::int64_t b = 0; b < bands; ++b) merge.run([&] {
    const std::int64_t i0 = b * kBand, i1 = std::min(total, i0 + kBand);
    float* zn = depth.zn.data();
    float* zf = depth.zf.data();
    for (auto& pb : partial.buffers) {
      float* pn = pb.zn.data();
      float* pf = pb.zf.data();
      for (std::int64_t i = i0; i < i1; ++i) {
        zn[i] = std::min(zn[i], pn[i]);
        zf[i] = std::max(zf[i], pf[i]);
        pn[i] = inf;
        pf[i] = -inf;
      }
    }
  });
  merge.rethrow();
  partial.clean = true;
}

}  // namespace tcvol
