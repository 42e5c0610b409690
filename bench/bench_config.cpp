#include "bench/bench_config.h"

#include <cstdio>
#include <filesystem>

#include "io/format_registry.h"

namespace tcvol::bench {

std::vector<DatasetSpec> standardDatasets() {
  return {{"efield", "builtin:efield", ""},
          {"marschner-lobb", "builtin:marschner-lobb", ""},
          {"brainsmall", "/usr/share/doc/libvolpack1-dev/examples/brainsmall.den", ""},
          {"ch2", "/usr/share/mricron/templates/ch2.nii.gz", ""},
          {"ch2better", "/usr/share/mricron/templates/ch2better.nii.gz", ""}};
}

DatasetSpec resolveDataset(const std::string& s) {
  for (auto& d : standardDatasets())
    if (d.name == s) return d;
  std::string name = s.rfind("builtin:", 0) == 0 ? s.substr(8) : std::filesystem::path(s).filename().string();
  name = stripFormatExtension(name);
  return {name.empty() ? "volume" : name, s, ""};
}

std::string tfLabel(const std::string& tfSpec) {
  std::error_code ec;
  if (std::filesystem::is_regular_file(tfSpec, ec)) return std::filesystem::path(tfSpec).stem().string();
  return tfSpec;
}

std::vector<NamedConfig> ladderConfigs() {
  std::vector<NamedConfig> out;
  const Settings defaults;
  Settings s = defaults.withoutAccelerations();  // the default step, plain lattice, scalar
  auto add = [&](const char* name) { out.push_back({name, "ladder", "", 0, s}); };
  s.mode = RenderMode::Brute;
  s.ert = 1.0;
  add("brute");
  s.mode = RenderMode::Fast;
  add("+boundary cells");
  s.ert = defaults.ert;
  add("+ERT");
  s.emptySkip = true;
  add("+empty skipping");
  s.optimalInterpolation = true;
  add("+optimal interpolation");
  s.adaptiveDepth = true;
  s.densityThreshold = defaults.densityThreshold;
  add("+adaptive depth");
  s.imageRegion = kImageRegion;
  s.colorThreshold = defaults.colorThreshold;
  add("+adaptive image");
  s.simd = true;
  add("+SIMD");
  return out;
}

Settings allAccelerations() { return ladderConfigs().back().settings; }

NamedConfig defaultConfig() { return {"defaults", "defaults", "", 0, Settings{}}; }

std::vector<NamedConfig> sweepConfigs(const Settings& base, bool quick) {
  std::vector<NamedConfig> out;
  auto label = [](const char* p, double v) {
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%s %g", p, v);
    return std::string(buf);
  };
  auto sweep = [&](const char* param, std::vector<double> values, auto apply) {
    for (double v : values) {
      Settings s = base;
      apply(s, v);
      out.push_back({label(param, v), "sweep", param, v, s});
    }
  };
  using V = std::vector<double>;
  sweep("colour threshold", quick ? V{0.005, 0.05} : V{0.005, 0.01, 0.05, 0.1}, [](Settings& s, double v) { s.colorThreshold = v; });
  sweep("density threshold", quick ? V{0.005, 0.05} : V{0.005, 0.01, 0.05, 0.1},
        [](Settings& s, double v) { s.densityThreshold = v; });
  sweep("ERT", quick ? V{0.9, 1.0} : V{0.9, 0.95, 0.98, 1.0}, [](Settings& s, double v) { s.ert = v; });
  sweep("step", quick ? V{0.25, 1.0} : V{0.25, 0.75, 1.0, 1.5}, [](Settings& s, double v) { s.step = v; });
  return out;
}

std::vector<NamedConfig> combinedConfigs() {
  // Several parameters at once, towards the fast end of the front: the sweeps move one at a
  // time, but the peers' accuracy (35-40 dB) is reached fastest by coarser steps together with
  // adaptive image sampling. Two samples a layer interval at step 1 (optimal interpolation).
  // Pre-integrated classification at 0.7 and 1 L0 keeps thin TF bands at those steps
  // (docs/renderer.md, "Pre-integrated classification").
  struct Combo {
    const char* name;
    double step, ert;
    int region;
    double colour, density;
    bool pre = false;
  };
  const Combo combos[] = {{"step 1, ERT 0.99", 1.0, 0.99, 1, 0.03, 0.02},
                          {"step 1, I 3, colour 0.05", 1.0, 0.98, 3, 0.05, 0.02},
                          {"step 1, I 3, colour 0.1", 1.0, 0.98, 3, 0.1, 0.02},
                          {"step 1.5, I 3, colour 0.1, density 0.05", 1.5, 0.98, 3, 0.1, 0.05},
                          {"step 1.5, I 5, colour 0.1, ERT 0.95", 1.5, 0.95, 5, 0.1, 0.05},
                          {"pre-integrated, step 0.7", 0.7, 0.99, 1, 0.03, 0.02, true},
                          {"pre-integrated, step 1", 1.0, 0.99, 1, 0.03, 0.02, true}};
  std::vector<NamedConfig> out;
  for (const Combo& c : combos) {
    Settings s = allAccelerations();
    s.step = c.step;
    s.ert = c.ert;
    s.imageRegion = c.region;
    s.colorThreshold = c.colour;
    s.densityThreshold = c.density;
    s.preintegrate = c.pre;
    out.push_back({c.name, "combined", "", 0, s});
  }
  return out;
}

std::string defaultOutDir() { return std::string(TCVOL_BENCH_SOURCE_DIR) + "/results"; }
std::string defaultCacheDir() { return TCVOL_BENCH_CACHE_DIR; }

BenchConfig fullConfig() {
  BenchConfig c;
  c.datasets = standardDatasets();
  c.outDir = defaultOutDir();
  c.cacheDir = defaultCacheDir();
  return c;
}

BenchConfig quickConfig() {
  BenchConfig c = fullConfig();
  c.quick = true;
  c.datasets = {standardDatasets()[0], standardDatasets()[1], standardDatasets()[2]};
  c.sizes = {256};
  c.views = 12;
  c.refViews = 3;
  return c;
}

}  // namespace tcvol::bench
