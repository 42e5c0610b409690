#pragma once
// What `tcvol bench` measures: the datasets, the image sizes, the orbit, and the named
// configurations (the acceleration ladder, the threshold sweeps, the thread-scaling pair).
#include <string>
#include <vector>

#include "renderer/settings.h"

namespace tcvol::bench {

struct DatasetSpec {
  std::string name;  // short name used in tables, file names and --datasets
  std::string spec;  // what loadVolume() reads
  std::string tf;    // TF spec; empty: grey-ramp (`tcvol bench` fills in the dataset's preset)
};

// The untuned TF's default: a linear ramp of colour and opacity, what a user gets before tuning.
inline const char* const kUntunedTf = "grey-ramp";
// A TF spec as tables show it: a file's stem, else the spec (a preset name).
std::string tfLabel(const std::string& tfSpec);

// efield, marschner-lobb (built in), brainsmall (VolPack's example), ch2, ch2better (MRIcron).
std::vector<DatasetSpec> standardDatasets();
// A short name from the table above, or any volume spec (its name is the file stem).
DatasetSpec resolveDataset(const std::string& nameOrSpec);

struct NamedConfig {
  std::string name;   // "brute", "+boundary cells", ..., "ERT 0.95"
  std::string group;  // "ladder", "sweep", "combined", "threads"
  std::string param;  // the swept parameter ("colour threshold", ...); empty on the ladder
  double value = 0;   // its value
  Settings settings;  // size, camera, shading and (unless group "threads") threads are set per run
};

// Region side of the "+adaptive image" row (Wan et al.'s I = 3; off in the project defaults).
constexpr int kImageRegion = 3;

// brute -> +boundary cells -> +ERT -> +empty skipping -> +optimal interpolation ->
// +adaptive depth -> +adaptive image -> +SIMD: each row adds one acceleration to the previous,
// from Settings{}.withoutAccelerations() (the default step); thresholds are Settings' defaults.
std::vector<NamedConfig> ladderConfigs();
// The ladder's last row: every acceleration on. The threshold sweeps start from it.
Settings allAccelerations();
// Settings{} as the viewer and `tcvol render` use it: the thread-scaling runs and the peers'
// "ours" rows.
NamedConfig defaultConfig();
// One parameter varied at a time from `base`: colour threshold, density threshold, ERT, step.
std::vector<NamedConfig> sweepConfigs(const Settings& base, bool quick);
// Fast settings that change several parameters together (group "combined"; full runs only).
std::vector<NamedConfig> combinedConfigs();

struct BenchConfig {
  std::vector<DatasetSpec> datasets;
  std::vector<int> sizes{256, 512};  // square images
  int views = 36;                    // orbit: azimuth 0, 10, ..., 350
  int refViews = 6;                  // views with a reference image: every 6th
  double elevation = 20;
  bool flat = true, shaded = true;   // shading off / on
  bool sweeps = true, threadScaling = true, peers = false;
  // The untuned-TF leg: beside each dataset's preset, its "defaults" rows (and, with peers, the
  // peer rows) again under this TF; the ladder, sweeps and thread scaling stay on the preset.
  // Empty: no untuned leg. Skipped for a dataset whose preset has the same control points.
  std::string untunedTf = kUntunedTf;
  bool quick = false;
  int threads = 2;                   // the bench's thread count (the machine's 2 cores)
  int refThreads = 2;                // threads of the reference renderer
  int warmup = 1;                    // untimed frames before each configuration's orbit
  int repeat = 1;                    // renders per view; the view's time is the fastest
  std::string outDir;                // CSV, Markdown, SVG
  std::string cacheDir;              // reference PFMs, peer work folders
  std::string volpackPeer;           // tcvol-peer-volpack path (empty: the built one, if any)
  std::string python;                // python3 with VTK (empty: look for one)
  int peerVolpackSize = 256, peerVtkSize = 512, peerVtkThreads = 2;
};

// The full run (every dataset, 256^2 and 512^2, 36 views, 6 with references) and the quick
// one (builtins + brainsmall at 256^2, 12 views, 3 references, short sweeps: under 2 minutes).
BenchConfig fullConfig();
BenchConfig quickConfig();
std::string defaultOutDir();    // <source>/bench/results
std::string defaultCacheDir();  // <build>/bench-cache

}  // namespace tcvol::bench
