#pragma once
// Traversal (docs/renderer.md; docs/rendering-model.md sections 2, 3, 5): cast the ray of each viable pixel from Zn to Zf (clipped
// to the volume's box) on the ray's fixed sample lattice, trilinear (or, with optimal
// interpolation, bilinear on voxel layers), post-classified, opacity-corrected, composited
// front to back with early termination; optionally with adaptive depth sampling, skipping of
// empty cells and adaptive image sampling.
#include <cstdint>

#include "renderer/camera.h"
#include "renderer/clip_region.h"
#include "renderer/empty_distance.h"
#include "renderer/grid.h"
#include "renderer/image.h"
#include "renderer/preintegration.h"
#include "renderer/projection.h"
#include "renderer/settings.h"
#include "renderer/transfer_function.h"

namespace tcvol {

// The sample lattice of a frame: every ray of a parallel projection shares it, up to origin.
// Plain: t = tIn + (n + 1/2) delta. Optimal interpolation: the reference axis is the one whose
// voxel layers the ray crosses fastest (argmax |w_a| / s_a, ties to the lower axis), layers
// are deltaLayer apart along the ray, and `perLayer` samples per layer interval put every
// perLayer-th sample exactly on a layer (perLayer >= 2, delta <= the requested step).
struct SampleLattice {
  bool optimal = false;
  int axis = 2;       // reference axis
  int perLayer = 1;   // samples per layer interval
  double delta = 1;   // world step
  double deltaLayer = 0;
};
SampleLattice chooseLattice(const Camera& cam, const Grid& g, const Settings& s);

// Ray packets (renderer/ray_packet.h; docs/renderer.md, "Ray packets"): Off casts one ray at a
// time; Portable forces the baseline x86-64 build of the packet kernel; Auto takes its AVX2
// build where the CPU has AVX2 and casts one ray at a time elsewhere. Frames the packet path does not take (the plain lattice, MIP
// and MinIP, a clip region, adaptive image sampling) are cast one ray at a time whatever this
// says. Every choice gives the same image, bit for bit.
enum class Packets { Off, Portable, Auto };

struct TraversalParams {
  const Grid* grid = nullptr;
  const EmptyDistance* emptyDistance = nullptr;  // enables empty-space skipping
  const TfTable* table = nullptr;         // opacity-corrected for lattice.delta
  // Pre-integrated classification (null: post-classified): the table for lattice.delta and
  // the TF's opaque entries (renderer/preintegration.h). MIP and MinIP do not use it.
  const PreintegrationTable* preintegration = nullptr;
  const OpacityBins* opaqueBins = nullptr;
  Camera camera;
  SampleLattice lattice;
  float ert = 0.99f;
  bool shading = false;
  bool simd = false;  // vector-extension interpolation of the gradient; same results as scalar
  bool adaptiveDepth = false;
  float densityThreshold = 0;
  int imageRegion = 1;  // adaptive image sampling: region side I (1 = off)
  float colorThreshold = 0;
  Schedule schedule = Schedule::Stealing;
  float background[3] = {0, 0, 0};
  // Samples outside it are dropped (renderer/clip_region.h); the lattice stays the whole box's.
  ClipRegion clip;
  Composite composite = Composite::Over;  // MIP / MinIP: no shading, no early termination
  Packets packets = Packets::Off;
};

struct TraversalCounts {
  std::uint64_t samples = 0;        // samples interpolated (bilinear, trilinear or look-ahead)
  std::uint64_t samplesNeeded = 0;  // lattice samples in non-empty cells before termination
                                    // (with empty-cell skipping off: every sample visited)
  std::uint64_t castPixels = 0;    // rays cast
  std::uint64_t viablePixels = 0;  // pixels with a non-empty [Zn, Zf] (all pixels in the box: brute)
  std::uint64_t packetRays = 0;    // of castPixels, those cast by the packet path
  double busyMs = 0;               // summed over the threads: time inside rows (the rest waited)
};

// Casts every pixel (depth == nullptr: brute force over the whole box) or only the viable
// pixels of `depth`. Each pixel is computed by exactly one thread with a fixed sequence of
// operations, so the image does not depend on the thread count or the schedule.
TraversalCounts traverseImage(const TraversalParams& p, const DepthBuffers* depth, Image& out, int threads);

}  // namespace tcvol
