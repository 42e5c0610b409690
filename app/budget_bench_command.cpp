// tcvol bench-budget: frame budgets over recorded camera paths. Per volume, path, budget and
// policy (the time-critical controller, a fixed level, a VTK-like image sample distance):
// the fraction of frames within 1.1x the budget, median and p99 ms, the levels chosen, the
// mean PSNR against the reference of the same view (every Nth frame, cached as PFM), and the
// time idle refinement takes to the full-quality frame. Writes budget.csv and budget.md.
// Timings are measurements of this machine at this moment, never pass/fail.
#include <sys/resource.h>

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "app/commands.h"
#include "view/scene.h"
#include "bench/bench_config.h"
#include "bench/reference_cache.h"
#include "bench/budget_bench.h"
#include "renderer/frame_renderer.h"
#include "renderer/atomic_file.h"
#include "renderer/reference_renderer.h"

namespace tcvol {
namespace {

namespace fs = std::filesystem;

struct BudgetBenchOptions {
  std::vector<std::string> volumes{"/usr/share/mricron/templates/ch2.nii.gz", "/usr/share/mricron/templates/ch2better.nii.gz"};
  std::string tf;
  std::vector<std::string> paths{"orbit.path", "sixdof.path"};
  std::vector<double> budgets{10, 20, 33, 50, 100};
  std::vector<std::string> policies{"controller", "fixed-level", "vtk-isd"};
  std::string size = "512x512";
  int refEvery = 6;
  int pathStride = 1;
  std::string cache = bench::defaultCacheDir();
  std::string out = bench::defaultOutDir();
  int threads = 0;
  bool quick = false, noReference = false;
  // Given on the command line (then --quick leaves them alone).
  bool hasSize = false, hasBudgets = false, hasStride = false, hasRefEvery = false, hasVolumes = false;
};

// The reference image of a view, through the bench's reference cache (shared with tcvol bench).
Image referenceOf(ReferenceFrames& ref, bench::ReferenceCache& cache, const Scene& scene, std::uint64_t volumeHash,
                  const Settings& s) {
  bench::ReferenceKey key;
  key.dataset = fs::path(scene.volumeSpec).stem().stem().string();
  if (key.dataset.rfind("builtin:", 0) == 0) key.dataset = key.dataset.substr(8);
  key.volumeHash = volumeHash;
  key.tf = scene.tf.points();
  key.view = s.camera;
  key.width = s.width;
  key.height = s.height;
  key.shading = s.shading;
  key.step = 1.0 / 16;
  std::copy(s.background, s.background + 3, key.background);
  return cache.getOrRender(key, [&] {
    Settings r = s;
    r.mode = RenderMode::Reference;
    r.step = key.step;
    Image img;
    ref.render(r, img);
    return img;
  });
}

BudgetPolicy parsePolicy(const std::string& p) {
  for (BudgetPolicy q : {BudgetPolicy::Controller, BudgetPolicy::FixedLevel, BudgetPolicy::ImageSampleDistance})
    if (p == budgetPolicyName(q)) return q;
  throw Error("unknown policy '" + p + "' (expected controller, fixed-level or vtk-isd)");
}

double loadAverage() {
  double l[1] = {0};
  return getloadavg(l, 1) == 1 ? l[0] : -1;
}

std::string fmt(double v, int digits = 1) {
  if (v < 0) return "-";
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}

int runBudgetBench(BudgetBenchOptions o) {
  if (o.quick) {  // smaller defaults; what was given explicitly stays
    if (!o.hasSize) o.size = "256x256";
    if (!o.hasBudgets) o.budgets = {20, 50};
    if (!o.hasStride) o.pathStride = 4;
    if (!o.hasRefEvery) o.refEvery = 5;
    if (!o.hasVolumes && o.volumes.size() > 1) o.volumes.resize(1);
  }
  if (o.refEvery < 1 || o.pathStride < 1) throw Error("--ref-every and --path-stride must be at least 1");
  Settings base;
  std::string mode;
  applySettingsText(base, o.size, mode);
  base.threads = o.threads;
  std::vector<BudgetPolicy> policies;
  for (auto& p : o.policies) policies.push_back(parsePolicy(p));
  fs::create_directories(o.out);
  const char* wait = std::getenv("OMP_WAIT_POLICY");

  std::ostringstream csv, md;
  csv << "volume,path,policy,budget_ms,frames,within_1.1,median_ms,p99_ms,mean_level,levels,mean_downsample,mean_psnr,"
         "psnr_frames,refine_to_final_ms,refine_to_50db_ms,refine_frames,final_psnr,threads,load_avg\n";
  md << "# Frame budgets: the time-critical controller against a fixed level and a VTK-like policy\n\n"
     << "Written by `tcvol bench-budget" << (o.quick ? " --quick" : "") << "`. Image " << base.width << "x" << base.height
     << ", threads " << resolveThreads(base.threads) << ", OMP_WAIT_POLICY " << (wait ? wait : "(unset)")
     << ". Timings are this machine at this moment (load average at the start: " << fmt(loadAverage(), 2)
     << "). PSNR is against the reference renderer at the same view, every " << o.refEvery
     << "th frame of the path (cached PFM). `within` is the share of frames at most 1.1x the budget. Refinement: "
     << "rendering time at the last view until the full-quality frame is shown, and until the shown image is within "
     << "50 dB of it; `final` is that frame's PSNR against the reference.\n\n";

  for (const std::string& vspec : o.volumes) {
    SceneOptions so;
    so.volume = vspec;
    so.tf = o.tf;
    Scene scene = loadScene(so);
    std::printf("== %s (%" PRId64 "x%" PRId64 "x%" PRId64 "), TF %s\n", vspec.c_str(), scene.volume.nx(), scene.volume.ny(),
                scene.volume.nz(), scene.tfSpec.c_str());
    LodOptions lo;
    lo.scale = base.lodScale;
    auto lod = std::make_shared<LodHierarchy>(LodHierarchy::fromVolume(scene.volume, lo, [](double f, int done, int count) {
      std::printf("\rbuilding levels: %3.0f%% (%d of %d)", 100 * f, done, count);
      std::fflush(stdout);
    }));
    std::printf("\n");
    LodRenderer renderer(lod, LodRenderer::Empty);
    const double tfMs = renderer.setTransferFunction(scene.tf);
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    const double level0 = static_cast<double>(lod->grid(0).voxelBytes());
    md << "## " << vspec << "\n\n"
       << "Volume " << scene.volume.nx() << "x" << scene.volume.ny() << "x" << scene.volume.nz() << " "
       << voxelTypeName(scene.volume.type()) << " (" << fmt(scene.volume.byteCount() / 1048576.0, 1) << " MiB raw, "
       << fmt(level0 / 1048576.0, 1) << " MiB of level-0 codes), TF " << scene.tfSpec << ". Hierarchy: "
       << lod->levelCount() << " levels built in " << fmt(lod->buildMs(), 0) << " ms; the levels above 0 add "
       << fmt(lod->addedGridBytes() / level0, 2) << "x level 0; build peak (accounted buffers) "
       << fmt(lod->buildPeakBytes() / level0, 2) << "x level 0 = "
       << fmt(lod->buildPeakBytes() / static_cast<double>(scene.volume.byteCount()), 2)
       << "x the raw volume; all levels with their renderers' cell data " << fmt(renderer.memoryBytes() / 1048576.0, 1)
       << " MiB; boundary cells for the TF " << fmt(tfMs, 0) << " ms; process peak RSS so far "
       << fmt(ru.ru_maxrss / 1024.0, 0) << " MiB.\n\n";
    md << "| path | budget ms | policy | within | median ms | p99 ms | levels (level:frames) | mean ds | mean PSNR | refine to final ms | to 50 dB ms | final PSNR |\n"
       << "|---|---|---|---|---|---|---|---|---|---|---|---|\n";

    std::unique_ptr<ReferenceFrames> ref;
    if (!o.noReference) ref = std::make_unique<ReferenceFrames>(scene.volume, scene.tf);
    const std::uint64_t volumeHash = bench::hashVolume(scene.volume);
    for (const std::string& pspec : o.paths) {
      CameraPath full = CameraPath::fromSpec(pspec);
      CameraPath path;
      for (std::size_t i = 0; i < full.frames.size(); i += static_cast<std::size_t>(o.pathStride)) path.frames.push_back(full.frames[i]);
      // References for every refEvery-th frame and the last one.
      std::map<int, Image> refs;
      bench::ReferenceCache cache(o.cache);
      if (ref) {
        const int n = static_cast<int>(path.frames.size());
        for (int i = 0; i < n; ++i) {
          if (i % o.refEvery != 0 && i != n - 1) continue;
          Settings s = base;
          s.camera = path.frames[static_cast<std::size_t>(i)];
          std::printf("\rreferences for %s: %d of %d", pspec.c_str(), i + 1, n);
          std::fflush(stdout);
          refs[i] = referenceOf(*ref, cache, scene, volumeHash, s);
        }
        std::printf(" (%d rendered, %d cached)\n", cache.misses(), cache.hits());
      }
      auto lookup = [&](int i) -> const Image* {  // the last frame's reference is for refinement only
        auto it = refs.find(i);
        return i % o.refEvery != 0 || it == refs.end() ? nullptr : &it->second;
      };
      const auto last = refs.find(static_cast<int>(path.frames.size()) - 1);
      const Image* lastRef = last == refs.end() ? nullptr : &last->second;
      for (double budget : o.budgets) {
        for (BudgetPolicy p : policies) {
          Settings s = base;
          s.budgetMs = budget;
          const double load = loadAverage();
          BudgetRun run = runBudgetPath(renderer, path, s, p, lookup, lastRef);
          std::printf("%-12s %5.0f ms %-11s within %5.1f%%  median %6.1f  p99 %6.1f  levels %-24s ds %4.2f  PSNR %5s  refine %s ms\n",
                      pspec.c_str(), budget, budgetPolicyName(p), 100 * run.withinFraction(), run.medianMs(),
                      run.percentileMs(99), run.levelHistogram().c_str(), run.meanDownsample(), fmt(run.meanPsnr(), 2).c_str(),
                      fmt(run.refineToFinalMs, 0).c_str());
          csv << vspec << ',' << pspec << ',' << budgetPolicyName(p) << ',' << budget << ',' << run.frames.size() << ','
              << run.withinFraction() << ',' << run.medianMs() << ',' << run.percentileMs(99) << ',' << run.meanLevel() << ",\""
              << run.levelHistogram() << "\"," << run.meanDownsample() << ',' << run.meanPsnr() << ',' << run.psnrFrames() << ','
              << run.refineToFinalMs << ',' << run.refineTo50dBMs << ',' << run.refineFrames << ',' << run.finalPsnr << ','
              << resolveThreads(base.threads) << ',' << load << '\n';
          md << "| " << pspec << " | " << budget << " | " << budgetPolicyName(p) << " | " << fmt(100 * run.withinFraction(), 1)
             << "% | " << fmt(run.medianMs()) << " | " << fmt(run.percentileMs(99)) << " | " << run.levelHistogram() << " | "
             << fmt(run.meanDownsample(), 2) << " | " << fmt(run.meanPsnr(), 2) << " | " << fmt(run.refineToFinalMs, 0) << " | "
             << fmt(run.refineTo50dBMs, 0) << " | " << fmt(run.finalPsnr, 2) << " |\n";
        }
      }
    }
    md << "\n";
  }
  md << "Load average at the end: " << fmt(loadAverage(), 2) << ".\n";
  const fs::path csvPath = fs::path(o.out) / "budget.csv", mdPath = fs::path(o.out) / "budget.md";
  OutputSet outputs;  // both or neither (renderer/atomic_file.h)
  outputs.add(csvPath.string(), csv.str());
  outputs.add(mdPath.string(), md.str());
  outputs.commit();
  std::printf("wrote %s and %s\n", csvPath.string().c_str(), mdPath.string().c_str());
  return 0;
}

}  // namespace

Command addBudgetBenchCommand(CLI::App& app) {
  auto o = std::make_shared<BudgetBenchOptions>();
  auto* sub = app.add_subcommand("bench-budget", "frame budgets over camera paths: the controller against a fixed level and VTK-like image sampling");
  auto* vol = sub->add_option("--volume,-v", o->volumes, "volumes (files or builtin:NAME; default ch2 and ch2better)");
  sub->add_option("--tf", o->tf, "transfer function (default: each dataset's preset)");
  sub->add_option("--paths", o->paths, "camera paths (assets/paths names or files)");
  auto* budgets = sub->add_option("--budgets", o->budgets, "frame budgets, ms")->check(CLI::PositiveNumber);
  sub->add_option("--policies", o->policies, "controller, fixed-level, vtk-isd");
  auto* size = sub->add_option("--size", o->size, "image size WxH")->default_str("512x512");
  auto* refEvery = sub->add_option("--ref-every", o->refEvery, "PSNR against the reference every Nth frame")->default_val(6);
  auto* stride = sub->add_option("--path-stride", o->pathStride, "use every Nth frame of the paths")->default_val(1);
  sub->add_option("--cache", o->cache, "reference image cache (default <build>/bench-cache)");
  sub->add_option("--out", o->out, "folder for budget.csv and budget.md (default <source>/bench/results)");
  sub->add_option("--threads", o->threads, "threads (0: every core)")->check(CLI::Range(0, 1024));
  sub->add_flag("--quick", o->quick, "defaults 256x256, budgets 20 and 50, every 4th path frame, the first volume");
  sub->add_flag("--no-reference", o->noReference, "timings only, no PSNR");
  return {sub, [o, vol, budgets, size, refEvery, stride] {
            o->hasVolumes = vol->count() > 0;
            o->hasBudgets = budgets->count() > 0;
            o->hasSize = size->count() > 0;
            o->hasRefEvery = refEvery->count() > 0;
            o->hasStride = stride->count() > 0;
            return runBudgetBench(*o);
          }};
}

}  // namespace tcvol
