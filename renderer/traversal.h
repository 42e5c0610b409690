#pragma once
// Traversal (seed 2.1): cast the ray of each viable pixel from Zn to Zf (clipped to the
// volume's box), sampling on the ray's fixed lattice t = tIn + (n + 1/2) delta, trilinear,
// post-classified, opacity-corrected, composited front to back with early termination.
#include <cstdint>

#include "renderer/camera.h"
#include "renderer/grid.h"
#include "renderer/image.h"
#include "renderer/projection.h"
#include "renderer/transfer_function.h"

namespace tcvol {

struct TraversalParams {
  const Grid* grid = nullptr;
  const float* gradient = nullptr;  // xyz per voxel; required when shading
  const TfTable* table = nullptr;   // opacity-corrected for `delta`
  Camera camera;
  double delta = 1;  // world step
  float ert = 0.98f;
  bool shading = false;
  float background[3] = {0, 0, 0};
};

struct TraversalCounts {
  std::uint64_t samples = 0, castPixels = 0, viablePixels = 0;
};

// Casts every pixel (depth == nullptr: brute force over the whole box) or only the viable
// pixels of `depth`, over image rows in parallel. Each pixel is computed by one thread with
// a fixed sequence of operations, so the image does not depend on the thread count.
TraversalCounts traverseImage(const TraversalParams& p, const DepthBuffers* depth, Image& out, int threads);

}  // namespace tcvol
