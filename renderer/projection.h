#pragma once
// Projection of boundary cells into the depth buffers Zn / Zf with a projection template
// (docs/renderer.md, "Projection template"). In parallel projection every cell has the same footprint: the template lists,
// relative to floor() of the cell origin's projected position, every pixel whose ray can
// cross the cell for any sub-pixel phase, with the near/far ray parameters of that crossing
// (minimum / maximum over the phase square), so Zn / Zf always cover the crossing.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "renderer/boundary_cells.h"
#include "renderer/camera.h"
#include "renderer/grid.h"

namespace tcvol {

struct TemplateEntry {
  int dx, dy;
  float tNear, tFar;  // offsets from the cell origin's ray parameter
};

struct ProjectionTemplate {
  // Projected position (x, y, t) of the cell origin (i, j, k) = p0 + i a + j b + k c.
  glm::dvec3 p0, a, b, c;
  std::vector<TemplateEntry> entries;
  static ProjectionTemplate build(const Camera& cam, const Grid& g);
};

struct DepthBuffers {
  int width = 0, height = 0;
  std::vector<float> zn, zf;  // ray parameter t; zn > zf marks a pixel with nothing to cast
  void reset(int w, int h);
  bool viable(int x, int y) const {
    std::size_t i = static_cast<std::size_t>(y) * width + x;
    return zn[i] <= zf[i];
  }
};

// About how many pixels one cell's footprint covers (its template's size, an upper bound).
// At a high zoom on a small volume this exceeds the image: projecting the cells would then
// cost more than casting every pixel, and grows with the zoom instead of the image.
double cellFootprintPixels(const Camera& cam, const glm::dvec3& spacing);

// Projects every boundary cell into `depth` (accumulating: min into Zn, max into Zf).
// `threads` > 1 cuts the runs of cells into contiguous chunks of equal run count,
// kProjectionChunksPerThread per thread, taken dynamically; each thread projects into its own
// buffers, merged once by min / max (order-free, so the result is identical for any thread
// count and any order the chunks are taken in).
inline constexpr int kProjectionChunksPerThread = 16;
void projectBoundaryCells(const BoundaryCells& cells, const ProjectionTemplate& tpl, DepthBuffers& depth, int threads);

}  // namespace tcvol
