#pragma once
// The floor of a frame (bench/README.md, "Floor"): what one needed sample costs on this CPU at
// the least, for the compact storage (renderer/grid.h), and what a frame would then cost.
//
// A needed sample (bench/needed_samples.h) is interpolated (trilinear on the voxel codes),
// classified (the fast path's TF table, linear between entries), shaded (with --shading: the
// gradient interpolated trilinearly from its 8 corners' central differences, normalised, the
// contract's head-light) and composited. The floor kernels do exactly that on straight rays
// inside an interior block of the grid, with nothing else: no clamps, no empty space, no early
// termination test that ends a ray, and the corner differences already computed (a perfect
// cache: in the traversal they are shared by the samples of a cell and by neighbouring rays).
// Scalar: one ray at a time. SIMD: 8 rays in the lanes of a vector, with AVX2 gathers where
// the CPU has AVX2 (chosen at run time; the build stays baseline x86-64), else a portable
// kernel on GCC vector extensions. All three do the same IEEE operations per sample, so they
// give the same colours (tested).
//
// A frame's floor: samples needed x SIMD cost / threads + the frame's projection time.
#include <cstdint>
#include <vector>

#include "renderer/grid.h"
#include "renderer/transfer_function.h"

namespace tcvol::bench {

struct SampleFloor {
  double scalarNs = 0;  // ns a sample, one ray at a time
  double simdNs = 0;    // ns a sample, 8 rays at a time
  std::uint64_t samples = 0;  // samples per pass of either kernel
};

// The floor rays: `rays` rays of `length` samples, 0.4 voxels apart, inside an interior block
// of g (with a one-voxel apron for the central differences). Needs every dimension >= 8.
struct FloorScene;

class SampleFloorKernels {
 public:
  SampleFloorKernels(const Grid& g, const TfTable& table, bool shading);
  ~SampleFloorKernels();
  SampleFloorKernels(const SampleFloorKernels&) = delete;
  SampleFloorKernels& operator=(const SampleFloorKernels&) = delete;
  int rays() const;
  int length() const;
  // Ray r's first sample and its step, in grid voxel coordinates (sample n: o + n step).
  void ray(int r, float o[3], float step[3]) const;
  const float* light() const;  // the head-light direction the kernels shade with
  // Composites every ray; out: rgba per ray (the last segment since its last reset: a ray's
  // accumulators restart once A >= 0.99, so every sample costs the same).
  void runScalar(std::vector<float>& out) const;
  // SIMD: with AVX2 gathers where the CPU has AVX2 and allowAvx2, else the portable kernel.
  void runSimd(std::vector<float>& out, bool allowAvx2 = true) const;
  static bool hasAvx2();

 private:
  FloorScene* s_;
};

// Times both kernels (best of `repeats` passes of at least minMs each); a grid too small for
// the block gives zeros.
SampleFloor measureSampleFloor(const Grid& g, const TfTable& table, bool shading, double minMs = 20, int repeats = 3);

// samples x nsPerSample / threads + projectionMs, in ms.
double frameFloorMs(double samples, double nsPerSample, int threads, double projectionMs);

}  // namespace tcvol::bench
