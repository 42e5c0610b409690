#pragma once
// The benchmark's results and their outputs: CSV tables, a Markdown report, the Pareto SVG and
// the printed summary. Every time is printed beside the error figures of the same setting.
#include <cstdio>
#include <string>
#include <vector>

#include "bench/bench_config.h"

namespace tcvol::bench {

// One configuration on one (dataset, size, shading): speed over the whole orbit, error on
// the reference views only.
struct Row {
  std::string dataset;
  int width = 0, height = 0;
  bool shading = false;
  std::string group, config, param;
  double value = 0;
  int threads = 0;
  int views = 0, errorViews = 0;
  double medianMs = 0, p90Ms = 0, meanMs = 0;
  double psnr = 0, rmse = 0, maxAbs = 0, worstPsnr = 0;  // pooled MSE over the error views; worst single view
  double samplesPerPixel = 0;  // samples taken / (W H), mean over the orbit
  double takenPerNeeded = 0;   // samples taken / samples needed, on the error views
  bool front = false;          // on the Pareto front of its (dataset, size, shading)
  double floorMs = 0;          // the frame's floor (bench/sample_floor.h) on the error views
  double floorMultiple = 0;    // medianMs / floorMs
  std::string tf;              // tfLabel() of the TF it was rendered with
  bool untunedTf = false;      // the untuned-TF leg (BenchConfig::untunedTf), not the dataset's preset
};

struct ThreadRow {
  std::string dataset, config;
  int width = 0, height = 0;
  bool shading = false;
  // Measured interleaved view by view (1 and 2 threads alternating on each view, the fastest of
  // `repeat` renders of each), so the machine's drift hits both alike.
  double ms1 = 0, ms2 = 0;   // median over the orbit of those per-view times, at 1 and 2 threads
  double efficiency = 0;     // ms1 / (2 ms2)
  double viewEffMin = 0, viewEffMedian = 0, viewEffMax = 0;  // t1 / (2 t2) of each view: the spread
  double psnr1 = 0, psnr2 = 0;
  std::string tf;
};

struct PeerRow {
  std::string peer, dataset;
  int width = 0, height = 0;
  bool shading = false;
  int threads = 0;
  int imageBits = 8;
  double peerMedianMs = 0, peerP90Ms = 0, peerPreprocessMs = 0;
  double peerPsnr = 0, peerRmse = 0, peerMaxAbs = 0;
  std::string oursConfig;
  double oursMedianMs = 0, oursPsnr = 0;
  double timeRatio = 0;  // ours / peer: < 1 means we are faster
  int errorViews = 0;
  std::string tf;          // tfLabel() of the TF both sides rendered with
  bool untunedTf = false;  // the untuned-TF leg
};

// What a needed sample costs at the least (bench/sample_floor.h).
struct FloorRow {
  std::string dataset;
  bool shading = false;
  double scalarNs = 0, simdNs = 0;
};

struct BenchResults {
  BenchConfig config;
  std::vector<Row> rows;
  std::vector<ThreadRow> threadRows;
  std::vector<PeerRow> peerRows;
  std::vector<FloorRow> floors;    // per (dataset, shading)
  std::vector<std::string> notes;  // skipped datasets, peers not run, reference renders
  std::string machine;             // CPU model and core count
  std::string environment;         // load average at start and end, OMP_WAIT_POLICY
  double wallSeconds = 0;
  int refHits = 0, refMisses = 0;
  // The untuned-TF leg's share of wallSeconds, and of that the reference renders (cache misses).
  double untunedSeconds = 0, untunedReferenceSeconds = 0;
};

// PSNR as tables show it: 999 for identical images.
double tablePsnr(double psnr);
// Marks Row::front for every (dataset, size, shading) group.
void markParetoFronts(std::vector<Row>& rows);

void writeRowsCsv(const BenchResults& r, const std::string& path);
void writeThreadsCsv(const BenchResults& r, const std::string& path);
void writePeersCsv(const BenchResults& r, const std::string& path);
void writeMarkdown(const BenchResults& r, const std::string& path);
void writeParetoSvg(const BenchResults& r, const std::string& path);
// rows.csv, threads.csv, peers.csv, bench.md, pareto.svg in r.config.outDir.
void writeReports(const BenchResults& r);
void printSummary(const BenchResults& r, std::FILE* out);

}  // namespace tcvol::bench
