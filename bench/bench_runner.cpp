#include "bench/bench_runner.h"

#include <omp.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>

#include "bench/needed_samples.h"
#include "bench/orbit.h"
#include "bench/peers.h"
#include "bench/reference_cache.h"
#include "bench/sample_floor.h"
#include "io/volume_io.h"
#include "renderer/clock.h"
#include "renderer/fast_renderer.h"
#include "renderer/frame_renderer.h"
#include "renderer/metrics.h"
#include "renderer/reference_renderer.h"

namespace tcvol::bench {
namespace {

namespace fs = std::filesystem;

std::string loadAverage() {
  double l[3] = {0, 0, 0};
  if (getloadavg(l, 3) < 1) return "unknown";
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.2f", l[0]);
  return buf;
}

std::string machineName() {
  std::ifstream in("/proc/cpuinfo");
  std::string line, model = "unknown CPU";
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      model = line.substr(line.find(':') + 2);
      break;
    }
  return model + ", " + std::to_string(omp_get_num_procs()) + " cores visible";
}

struct Dataset {
  DatasetSpec spec;
  std::string tfSpec;    // the TF classified now: the preset, then (its leg) the untuned TF
  std::string tfLabel;   // tfLabel(tfSpec)
  bool untuned = false;  // the untuned-TF leg
  Volume vol;
  TransferFunction tf;
  std::shared_ptr<const Grid> grid;
  std::unique_ptr<FastFrames> fast;
  std::unique_ptr<ReferenceFrames> ref;  // built on the first cache miss, with the TF of the leg
  std::uint64_t hash = 0;
  SampleFloor floor[2];  // unshaded, shaded (bench/sample_floor.h)
};

// The reference views of one (size, shading): images and samples needed.
struct ErrorViews {
  std::vector<int> idx;
  std::map<int, Image> ref;
  std::map<int, std::uint64_t> needed;
};

// Error figures pooled over the reference views.
struct ErrorAccum {
  double sse = 0, maxAbs = 0, worst = std::numeric_limits<double>::infinity();
  std::size_t values = 0;
  int views = 0;
  void add(const Image& img, const Image& ref) {
    ImageError e = compareImages(img, ref);
    sse += e.rmse * e.rmse * 3.0 * img.width * img.height;
    values += static_cast<std::size_t>(3) * img.width * img.height;
    maxAbs = std::max(maxAbs, e.maxAbs);
    worst = std::min(worst, e.psnr);
    ++views;
  }
  double rmse() const { return values ? std::sqrt(sse / values) : 0; }
  double psnr() const {
    const double r = rmse();
    return r > 0 ? 20 * std::log10(1 / r) : std::numeric_limits<double>::infinity();
  }
};

// One configuration's orbit, view by view: the view's time (the fastest of its renders), the
// samples taken, and on the reference views the error and the samples needed.
struct OrbitAccum {
  std::vector<double> ms;
  double samples = 0;
  std::uint64_t takenOnRef = 0, neededOnRef = 0;
  double projectionOnRef = std::numeric_limits<double>::infinity();  // the fastest view's: load only adds time
  ErrorAccum err;
  void add(int view, double bestMs, const FrameStats& st, const Image& img, const ErrorViews& ev) {
    ms.push_back(bestMs);
    samples += static_cast<double>(st.samples);
    auto it = ev.ref.find(view);
    if (it != ev.ref.end()) {
      err.add(img, it->second);
      takenOnRef += st.samples;
      neededOnRef += ev.needed.at(view);
      projectionOnRef = std::min(projectionOnRef, st.projectionMs);
    }
  }
};

class Runner {
 public:
  explicit Runner(const BenchConfig& c) : c_(c), cache_(c.cacheDir) {
    res_.config = c;
    res_.machine = machineName();
  }

  BenchResults run() {
    auto t0 = Clock::now();
    const std::string loadStart = loadAverage();
    const char* wait = std::getenv("OMP_WAIT_POLICY");
    std::printf("tcvol bench: %s; load average %s; OMP_WAIT_POLICY=%s\n", res_.machine.c_str(), loadStart.c_str(),
                wait ? wait : "(unset)");
    if (std::atof(loadStart.c_str()) > 0.5 * omp_get_num_procs())
      std::printf("warning: the machine is busy; times will be noisy (OMP_WAIT_POLICY=passive helps multi-threaded rows)\n");
    if (c_.sizes.empty() || c_.views < 1 || (!c_.flat && !c_.shaded)) throw Error("bench: nothing to run (sizes, views, shading)");
    if (!c_.untunedTf.empty()) TransferFunction::fromSpec(c_.untunedTf);  // a bad spec fails here, not after a dataset
    for (const auto& spec : c_.datasets) runDataset(spec);
    if (res_.rows.empty()) {
      std::string why;
      for (auto& n : res_.notes) why += (why.empty() ? "" : "; ") + n;
      throw Error("bench: nothing was measured (" + (why.empty() ? std::string("no datasets") : why) + ")");
    }
    res_.refHits = cache_.hits();
    res_.refMisses = cache_.misses();
    markParetoFronts(res_.rows);
    res_.wallSeconds = msSince(t0) / 1000;
    if (!c_.untunedTf.empty())
      std::printf("untuned-TF leg (%s): %.1f s of the run's %.1f s, %.1f s of it reference renders\n", tfLabel(c_.untunedTf).c_str(),
                  res_.untunedSeconds, res_.wallSeconds, res_.untunedReferenceSeconds);
    res_.environment = "load average (1 min) " + loadStart + " at the start, " + loadAverage() + " at the end; OMP_WAIT_POLICY=" +
                       (wait ? wait : "unset");
    return std::move(res_);
  }

 private:
  std::vector<bool> shadings() const {
    std::vector<bool> s;
    if (c_.flat) s.push_back(false);
    if (c_.shaded) s.push_back(true);
    return s;
  }

  void note(const std::string& n) {
    std::printf("note: %s\n", n.c_str());
    res_.notes.push_back(n);
  }

  void runDataset(const DatasetSpec& spec) {
    Dataset d;
    d.spec = spec;
    try {
      d.vol = loadVolume(spec.spec);
    } catch (const std::exception& e) {
      note("skipped " + spec.name + " (" + spec.spec + "): " + e.what());
      return;
    }
    d.tfSpec = spec.tf.empty() ? "grey-ramp" : spec.tf;  // `tcvol bench` fills in each dataset's preset
    d.tfLabel = tfLabel(d.tfSpec);
    d.tf = TransferFunction::fromSpec(d.tfSpec);
    d.grid = std::make_shared<Grid>(normalisedGrid(d.vol));
    d.fast = std::make_unique<FastFrames>(d.grid, d.vol.halfExtent());
    const double classifyMs = d.fast->renderer().setTransferFunction(d.tf);
    d.hash = hashVolume(d.vol);
    std::printf("== %s: %lldx%lldx%lld, TF %s, boundary cells %llu (classified in %.1f ms)\n", spec.name.c_str(),
                static_cast<long long>(d.vol.nx()), static_cast<long long>(d.vol.ny()), static_cast<long long>(d.vol.nz()),
                d.tfSpec.c_str(), static_cast<unsigned long long>(d.fast->renderer().boundaryCells().cellCount), classifyMs);
    std::fflush(stdout);
    {
      TfTable table;
      table.build(d.tf, Settings{}.effectiveStep());
      for (bool shading : shadings()) {
        SampleFloor& f = d.floor[shading ? 1 : 0];
        f = measureSampleFloor(*d.grid, table, shading);
        std::printf("  floor %s: %.2f ns a needed sample scalar, %.2f ns SIMD (8 rays)\n", shading ? "shaded" : "unshaded",
                    f.scalarNs, f.simdNs);
        res_.floors.push_back({spec.name, shading, f.scalarNs, f.simdNs});
      }
    }

    const auto orbit = orbitViews(c_.views, c_.elevation);
    for (int size : c_.sizes)
      for (bool shading : shadings()) {
        ErrorViews ev = errorViews(d, orbit, size, size, shading);
        std::vector<NamedConfig> configs = ladderConfigs();
        if (c_.sweeps) {
          for (auto& s : sweepConfigs(allAccelerations(), c_.quick)) configs.push_back(s);
          if (!c_.quick)
            for (auto& s : combinedConfigs()) configs.push_back(s);
        }
        for (auto& cfg : configs) addRow(runConfig(d, cfg, orbit, ev, size, size, shading, c_.threads));
        addRow(runConfig(d, defaultConfig(), orbit, ev, size, size, shading, c_.threads));
        if (c_.threadScaling) runThreadScaling(d, orbit, ev, size, shading);
      }
    if (c_.peers) runPeers(d, orbit);
    if (!c_.untunedTf.empty()) runUntunedLeg(d, orbit);
  }

  // The same dataset under the untuned TF: the defaults at every size and shading and, with
  // --peers, the peers; no ladder, sweeps or thread scaling (their cost). Skipped, with a note,
  // when the preset has the untuned TF's control points.
  void runUntunedLeg(Dataset& d, const std::vector<CameraParams>& orbit) {
    const TransferFunction untuned = TransferFunction::fromSpec(c_.untunedTf);
    if (untuned.points() == d.tf.points()) {
      note(d.spec.name + ": its preset TF " + d.tfLabel + " is the untuned TF " + tfLabel(c_.untunedTf) +
           "; no separate untuned leg");
      return;
    }
    auto t0 = Clock::now();
    const double refBefore = referenceSeconds_;
    d.tfSpec = c_.untunedTf;
    d.tfLabel = tfLabel(d.tfSpec);
    d.untuned = true;
    d.tf = untuned;
    d.ref.reset();  // the reference renderer holds the preset
    const double classifyMs = d.fast->renderer().setTransferFunction(d.tf);
    std::printf("== %s, untuned TF %s (classified in %.1f ms): defaults%s\n", d.spec.name.c_str(), d.tfLabel.c_str(), classifyMs,
                c_.peers ? " and peers" : "");
    std::fflush(stdout);
    for (int size : c_.sizes)
      for (bool shading : shadings()) {
        ErrorViews ev = errorViews(d, orbit, size, size, shading);
        addRow(runConfig(d, defaultConfig(), orbit, ev, size, size, shading, c_.threads));
      }
    if (c_.peers) runPeers(d, orbit);
    const double s = msSince(t0) / 1000, refs = referenceSeconds_ - refBefore;
    res_.untunedSeconds += s;
    res_.untunedReferenceSeconds += refs;
    std::printf("  untuned leg of %s: %.1f s (%.1f s of it reference renders)\n", d.spec.name.c_str(), s, refs);
  }

  Settings settingsFor(const NamedConfig& cfg, int W, int H, bool shading, int threads) const {
    Settings s = cfg.settings;
    s.width = W;
    s.height = H;
    s.shading = shading;
    s.threads = threads;
    s.level = 0;
    s.budgetMs = 0;
    return s;
  }

  // Thread scaling of the defaults: 1 and 2 threads interleaved on every view (1t, 2t, 1t, 2t,
  // ... `repeat` times each; odd views start with 2t, so neither count always runs second on a
  // view's warm caches), each view's time at each count the fastest of its renders. The slow
  // drift of a shared machine's speed then hits both counts alike, which one orbit at 1 thread
  // and then one at 2 threads does not.
  void runThreadScaling(Dataset& d, const std::vector<CameraParams>& orbit, const ErrorViews& ev, int size, bool shading) {
    NamedConfig all = defaultConfig();
    all.group = "threads";
    ran_[all.group + "/" + all.name] = all;
    Settings s[2] = {settingsFor(all, size, size, shading, 1), settingsFor(all, size, size, shading, 2)};
    Image img[2];
    for (int w = 0; w < c_.warmup; ++w)
      for (int k = 0; k < 2; ++k) {
        s[k].camera = orbit[0];
        d.fast->render(s[k], img[k]);
      }
    OrbitAccum acc[2];
    std::vector<double> viewEff;
    for (std::size_t i = 0; i < orbit.size(); ++i) {
      double best[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
      FrameStats st[2];
      for (int rep = 0; rep < std::max(1, c_.repeat); ++rep)
        for (int j = 0; j < 2; ++j) {
          const int k = (i % 2 == 0) ? j : 1 - j;
          s[k].camera = orbit[i];
          auto t0 = Clock::now();
          st[k] = d.fast->render(s[k], img[k]);
          best[k] = std::min(best[k], msSince(t0));
        }
      for (int k = 0; k < 2; ++k) acc[k].add(static_cast<int>(i), best[k], st[k], img[k], ev);
      if (best[1] > 0) viewEff.push_back(best[0] / (2 * best[1]));
    }
    const Row r1 = makeRow(d, all, size, size, shading, 1, acc[0]);
    const Row r2 = makeRow(d, all, size, size, shading, 2, acc[1]);
    addRow(r1);
    addRow(r2);
    ThreadRow t;
    t.dataset = d.spec.name;
    t.config = all.name;
    t.width = t.height = size;
    t.shading = shading;
    t.ms1 = r1.medianMs;
    t.ms2 = r2.medianMs;
    t.efficiency = r2.medianMs > 0 ? r1.medianMs / (2 * r2.medianMs) : 0;
    if (!viewEff.empty()) {
      t.viewEffMin = *std::min_element(viewEff.begin(), viewEff.end());
      t.viewEffMax = *std::max_element(viewEff.begin(), viewEff.end());
      t.viewEffMedian = median(viewEff);
    }
    t.psnr1 = r1.psnr;
    t.psnr2 = r2.psnr;
    t.tf = d.tfLabel;
    res_.threadRows.push_back(t);
    std::printf("  thread scaling (interleaved per view): 1t %.2f ms, 2t %.2f ms, efficiency %.2f (views %.2f..%.2f, median %.2f)\n",
                t.ms1, t.ms2, t.efficiency, t.viewEffMin, t.viewEffMax, t.viewEffMedian);
  }

  ReferenceKey keyFor(const Dataset& d, const CameraParams& view, int W, int H, bool shading) const {
    ReferenceKey k;
    k.dataset = d.spec.name;
    k.volumeHash = d.hash;
    k.tf = d.tf.points();
    k.view = view;
    k.width = W;
    k.height = H;
    k.shading = shading;
    k.step = 1.0 / 16;
    return k;
  }

  ErrorViews errorViews(Dataset& d, const std::vector<CameraParams>& orbit, int W, int H, bool shading) {
    ErrorViews ev;
    ev.idx = referenceViewIndices(c_.views, c_.refViews);
    for (int i : ev.idx) {
      ev.ref[i] = cache_.getOrRender(keyFor(d, orbit[i], W, H, shading), [&] {
        if (!d.ref) d.ref = std::make_unique<ReferenceFrames>(d.vol, d.tf);
        Settings s;
        s.mode = RenderMode::Reference;
        s.width = W;
        s.height = H;
        s.camera = orbit[i];
        s.shading = shading;
        s.threads = c_.refThreads;
        Image img;
        auto t0 = Clock::now();
        d.ref->render(s, img);
        const double sec = msSince(t0) / 1000;
        referenceSeconds_ += sec;
        std::printf("  reference %s %dx%d %s TF %s az %g: %.1f s\n", d.spec.name.c_str(), W, H, shading ? "shaded" : "unshaded",
                    d.tfLabel.c_str(), orbit[i].azimuth, sec);
        std::fflush(stdout);
        return img;
      });
      const Camera cam = Camera::make(orbit[i], d.vol.halfExtent(), W, H);
      ev.needed[i] = countNeededSamples(*d.grid, d.tf, cam, Settings{}.effectiveStep(), Settings{}.ert, c_.threads).needed;
    }
    return ev;
  }

  Row runConfig(Dataset& d, const NamedConfig& cfg, const std::vector<CameraParams>& orbit, const ErrorViews& ev, int W, int H,
                bool shading, int threads) {
    ran_[cfg.group + "/" + cfg.name] = cfg;
    Settings s = settingsFor(cfg, W, H, shading, threads);
    Image img;
    for (int w = 0; w < c_.warmup; ++w) {
      s.camera = orbit[0];
      d.fast->render(s, img);
    }
    OrbitAccum acc;
    for (std::size_t i = 0; i < orbit.size(); ++i) {
      s.camera = orbit[i];
      // Each view's time is the fastest of `repeat` renders: preemption on a shared machine
      // only ever adds time.
      double best = std::numeric_limits<double>::infinity();
      FrameStats st;
      for (int rep = 0; rep < std::max(1, c_.repeat); ++rep) {
        auto t0 = Clock::now();
        st = d.fast->render(s, img);
        best = std::min(best, msSince(t0));
      }
      acc.add(static_cast<int>(i), best, st, img, ev);
    }
    return makeRow(d, cfg, W, H, shading, threads, acc);
  }

  Row makeRow(const Dataset& d, const NamedConfig& cfg, int W, int H, bool shading, int threads, const OrbitAccum& a) const {
    Row r;
    r.dataset = d.spec.name;
    r.width = W;
    r.height = H;
    r.shading = shading;
    r.group = cfg.group;
    r.config = cfg.name;
    r.param = cfg.param;
    r.value = cfg.value;
    r.threads = threads;
    r.tf = d.tfLabel;
    r.untunedTf = d.untuned;
    r.views = static_cast<int>(a.ms.size());
    r.medianMs = median(a.ms);
    r.p90Ms = quantile(a.ms, 0.9);
    double sum = 0;
    for (double m : a.ms) sum += m;
    r.meanMs = a.ms.empty() ? 0 : sum / a.ms.size();
    const ErrorAccum& err = a.err;
    r.errorViews = err.views;
    r.psnr = err.psnr();
    r.rmse = err.rmse();
    r.maxAbs = err.maxAbs;
    r.worstPsnr = err.worst;
    r.samplesPerPixel = a.ms.empty() ? 0 : a.samples / (static_cast<double>(W) * H * a.ms.size());
    r.takenPerNeeded = a.neededOnRef ? static_cast<double>(a.takenOnRef) / a.neededOnRef : 0;
    if (err.views > 0) {
      // The frame's floor on the reference views: their mean needed samples at the SIMD cost,
      // plus the least projection time among them. The floor's per-sample cost is measured
      // with the preset's table and serves both legs: every timed sample does the same work.
      r.floorMs = frameFloorMs(static_cast<double>(a.neededOnRef) / err.views, d.floor[shading ? 1 : 0].simdNs, threads,
                               a.projectionOnRef);
      r.floorMultiple = r.floorMs > 0 ? r.medianMs / r.floorMs : 0;
    }
    return r;
  }

  void addRow(const Row& r) {
    const std::string config = r.untunedTf ? r.config + " [TF " + r.tf + "]" : r.config;
    std::printf("  %-14s %4dx%-4d %-8s %-26s %dt %8.2f ms (p90 %7.2f)  PSNR %7.2f dB  max %.3f  spp %6.2f  taken/needed %6.2f  floor %6.2f ms (x%.1f)\n",
                r.dataset.c_str(), r.width, r.height, r.shading ? "shaded" : "unshaded", config.c_str(), r.threads, r.medianMs,
                r.p90Ms, tablePsnr(r.psnr), r.maxAbs, r.samplesPerPixel, r.takenPerNeeded, r.floorMs, r.floorMultiple);
    std::fflush(stdout);
    res_.rows.push_back(r);
  }

  // Our time with the default settings at (size, shading, threads): a row already measured
  // (the thread-scaling runs), or a new run.
  Row oursFor(Dataset& d, const std::vector<CameraParams>& orbit, const ErrorViews& ev, int size, bool shading, int threads) {
    const NamedConfig def = defaultConfig();
    for (auto& r : res_.rows)
      if (r.dataset == d.spec.name && r.tf == d.tfLabel && r.width == size && r.shading == shading && r.config == def.name &&
          r.threads == threads)
        return r;
    return runConfig(d, def, orbit, ev, size, size, shading, threads);
  }

  PeerRow addPeerRow(const std::string& peer, Dataset& d, const PeerOutput& po, const ErrorViews& ev, const Row& ours, int size,
                     bool shading) {
    PeerRow p;
    p.peer = peer;
    p.dataset = d.spec.name;
    p.width = p.height = size;
    p.shading = shading;
    p.threads = po.threads;
    p.imageBits = po.imageBits;
    p.peerMedianMs = po.medianMs;
    p.peerP90Ms = po.p90Ms;
    p.peerPreprocessMs = po.preprocessMs;
    ErrorAccum err;
    for (int i : ev.idx) {
      auto it = po.images.find(i);
      if (it != po.images.end()) err.add(it->second, ev.ref.at(i));
    }
    p.errorViews = err.views;
    p.peerPsnr = err.psnr();
    p.peerRmse = err.rmse();
    p.peerMaxAbs = err.maxAbs;
    p.oursConfig = ours.config;
    p.oursMedianMs = ours.medianMs;
    p.oursPsnr = ours.psnr;
    p.timeRatio = po.medianMs > 0 ? ours.medianMs / po.medianMs : 0;
    p.tf = d.tfLabel;
    p.untunedTf = d.untuned;
    std::printf("  peer %-8s %s %dx%d %s %dt TF %s%s: %.2f ms, PSNR %.2f dB | ours %.2f ms, %.2f dB | ratio %.2f\n", peer.c_str(),
                p.dataset.c_str(), size, size, shading ? "shaded" : "unshaded", p.threads, p.tf.c_str(),
                p.untunedTf ? " (untuned)" : "", p.peerMedianMs, tablePsnr(p.peerPsnr),
                p.oursMedianMs, tablePsnr(p.oursPsnr), p.timeRatio);
    std::fflush(stdout);
    res_.peerRows.push_back(p);
    return p;
  }

  // Beside the defaults: our fastest measured setting (any group) at this dataset, size and
  // shading whose PSNR is at least the peer's and at least floorDb, timed again at the peer's
  // thread count if it was measured at another. Nothing when no setting is that accurate.
  void addMatchedPeerRow(const std::string& peer, Dataset& d, const PeerOutput& po, const ErrorViews& ev,
                         const std::vector<CameraParams>& orbit, const PeerRow& vsDefaults, int size, bool shading, double floorDb) {
    const double need = std::max(vsDefaults.peerPsnr, floorDb);
    const Row* best = nullptr;
    for (auto& r : res_.rows)
      if (r.dataset == d.spec.name && r.tf == d.tfLabel && r.width == size && r.shading == shading && r.psnr >= need &&
          (!best || r.medianMs < best->medianMs))
        best = &r;
    if (!best) {
      char msg[200];
      std::snprintf(msg, sizeof msg, "%s on %s %d^2 %s: no setting measured at this size reaches %.1f dB", peer.c_str(),
                    d.spec.name.c_str(), size, shading ? "shaded" : "unshaded", need);
      note(msg);
      return;
    }
    Row ours = *best;
    if (ours.threads != po.threads) {
      const NamedConfig cfg = ran_.at(ours.group + "/" + ours.config);  // every row comes from runConfig
      ours = runConfig(d, cfg, orbit, ev, size, size, shading, po.threads);
    }
    char label[160];
    std::snprintf(label, sizeof label, "fastest >= %.1f dB: %s", need, ours.config.c_str());
    ours.config = label;
    addPeerRow(peer, d, po, ev, ours, size, shading);
  }

  // A peer's work folder: <dataset>-<size>-<flat|shaded>, with "-tf-<label>" on the untuned leg.
  static std::string peerDirName(const Dataset& d, int size, bool shading) {
    std::string tf;
    if (d.untuned)
      for (char ch : "-tf-" + d.tfLabel) tf += std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' ? ch : '_';
    return d.spec.name + tf + "-" + std::to_string(size) + (shading ? "-shaded" : "-flat");
  }

  void runPeers(Dataset& d, const std::vector<CameraParams>& orbit) {
    const Settings def = defaultConfig().settings;
    const std::string work = (fs::path(c_.cacheDir) / "peers").string();
    // VolPack: one thread, its image size.
    const std::string vp = findVolpackPeer(c_.volpackPeer);
    if (vp.empty()) {
      if (!volpackNoted_) note("VolPack peer not run: tcvol-peer-volpack not built (libvolpack1-dev missing?)");
      volpackNoted_ = true;
    } else {
      const int size = c_.peerVolpackSize;
      for (bool shading : shadings()) {
        ErrorViews ev = errorViews(d, orbit, size, size, shading);
        const std::string dir = (fs::path(work) / ("volpack-" + peerDirName(d, size, shading))).string();
        PeerOutput po = runVolpackPeer(vp, d.spec.spec, d.tfSpec, size, size, c_.elevation, c_.views, ev.idx, shading, def.ert, dir);
        if (!po.ran) {
          note("VolPack on " + d.spec.name + ": " + po.note);
          continue;
        }
        const PeerRow p = addPeerRow("volpack", d, po, ev, oursFor(d, orbit, ev, size, shading, 1), size, shading);
        // The target: no slower at >= 40 dB. The untuned leg has only the defaults to offer.
        if (!d.untuned) addMatchedPeerRow("volpack", d, po, ev, orbit, p, size, shading, 40.0);
      }
    }
    // VTK: two threads, 512^2.
    const std::string py = findVtkPython(c_.python);
    if (py.empty()) {
      if (!vtkNoted_) note("VTK peer not run: no python3 that imports vtk (install python3-vtk9, or set TCVOL_PYTHON)");
      vtkNoted_ = true;
      return;
    }
    const int size = c_.peerVtkSize;
    for (bool shading : shadings()) {
      ErrorViews ev = errorViews(d, orbit, size, size, shading);
      const std::string dir = (fs::path(work) / ("vtk-" + peerDirName(d, size, shading))).string();
      PeerOutput po = runVtkPeer(py, *d.grid, d.tf, size, size, orbit, ev.idx, shading, def.effectiveStep(), c_.peerVtkThreads, dir);
      if (!po.ran) {
        note("VTK on " + d.spec.name + ": " + po.note);
        continue;
      }
      const PeerRow p = addPeerRow("vtk", d, po, ev, oursFor(d, orbit, ev, size, shading, c_.peerVtkThreads), size, shading);
      if (!d.untuned) addMatchedPeerRow("vtk", d, po, ev, orbit, p, size, shading, 0.0);  // the target: at a PSNR no worse than VTK's
    }
  }

  BenchConfig c_;
  BenchResults res_;
  std::map<std::string, NamedConfig> ran_;  // "group/name" -> the configuration, of every row
  ReferenceCache cache_;
  bool volpackNoted_ = false, vtkNoted_ = false;
  double referenceSeconds_ = 0;  // reference renders (cache misses) so far
};

}  // namespace

BenchResults runBench(const BenchConfig& config) { return Runner(config).run(); }

}  // namespace tcvol::bench
