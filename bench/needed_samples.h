#pragma once
// "Samples needed" for one view: the benchmark's yardstick of sampling efficiency.
//
// Definition: on the brute-force lattice of each pixel's ray (t = tIn + (n + 1/2) step, the
// lattice every renderer in tcvol samples, at the fast default step 0.5 L0), the number of
// samples whose classified (opacity-corrected) alpha is > 0, counted from the entry into the
// box up to and including the sample at which the accumulated opacity first reaches the
// default ERT (0.98). That is what an oracle that skipped every empty sample and stopped at
// the default ERT would take. A row's "taken / needed" is its samples over this count, on
// the same views: 1 would be perfect skipping; brute force is far above it.
//
// Counted here by a separate walk of the lattice (float trilinear, the fast path's TF table),
// which matches the traversal's own samples up to float rounding at alpha ~ 0. The exact
// figure would come from a counter in the traversal (see bench/README.md, "hook").
#include <cstdint>

#include "renderer/camera.h"
#include "renderer/grid.h"
#include "renderer/transfer_function.h"

namespace tcvol::bench {

struct SampleCount {
  std::uint64_t needed = 0;   // non-empty samples before termination (the definition above)
  std::uint64_t lattice = 0;  // every lattice sample inside the box (what brute force takes with ERT off)
};

SampleCount countNeededSamples(const Grid& g, const TransferFunction& tf, const Camera& cam, double stepL0 = 0.5,
                               double ert = 0.98, int threads = 1);

}  // namespace tcvol::bench
