#pragma once
// `tcvol bench`: for each dataset, image size and shading, every configuration is rendered
// over the orbit (timed, after a warm-up) and compared with the reference on the reference
// views (cached); then thread scaling and, with --peers, VolPack and VTK on the same views.
#include "bench/bench_config.h"
#include "bench/report.h"

namespace tcvol::bench {

// Runs the benchmark, printing progress to stdout. Datasets that cannot be loaded are
// skipped with a note. Throws Error on bad configuration.
BenchResults runBench(const BenchConfig& config);

}  // namespace tcvol::bench
