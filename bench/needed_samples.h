#pragma once
// "Samples needed" for one view: the benchmark's yardstick of sampling efficiency.
//
// Definition: on the plain sample lattice of each pixel's ray (t = tIn + (n + 1/2) step, with
// the project's default step, Settings{}.effectiveStep() = 0.4 L0 today), the number of samples
// whose classified (opacity-corrected) alpha is > 0, counted from the entry into the box up to
// and including the sample at which the accumulated opacity first reaches the default ERT
// (Settings{}.ert, 0.99). That is what an oracle that skipped every empty sample and stopped at the default
// ERT would take. A row's "taken / needed" is its samples over this count, on the same views:
// 1 would be perfect skipping at the default step; brute force is far above it; a coarser
// step or lower ERT can go below 1.
//
// Counted here by a separate walk of the lattice (trilinear in double, the fast path's TF
// table), which matches the traversal's own samples up to float rounding at alpha ~ 0. The
// exact figure would come from a counter in the traversal (see bench/README.md, "hook").
#include <cstdint>

#include "renderer/camera.h"
#include "renderer/grid.h"
#include "renderer/transfer_function.h"

namespace tcvol::bench {

struct SampleCount {
  std::uint64_t needed = 0;   // non-empty samples before termination (the definition above)
  std::uint64_t lattice = 0;  // every lattice sample inside the box (what brute force takes with ERT off)
};

SampleCount countNeededSamples(const Grid& g, const TransferFunction& tf, const Camera& cam, double stepL0, double ert,
                               int threads);

}  // namespace tcvol::bench
