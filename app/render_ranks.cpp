// tcvol render on MPI ranks: sort-last, composited by IceT (docs/parallel-ranks.md).
#include "app/render_ranks.h"

#if TCVOL_HAVE_MPI

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "io/settings_json.h"
#include "lod/lod_frames.h"
#include "parallel/icet_compositor.h"
#include "parallel/kd_split.h"
#include "parallel/ranks.h"
#include "renderer/atomic_file.h"
#include "renderer/clock.h"
#include "renderer/frame_renderer.h"
#include "renderer/grid.h"
#include "renderer/memory_budget.h"
#include "renderer/process_memory.h"
#include "renderer/quantile.h"
#include "view/scene.h"

namespace tcvol {

namespace {

nlohmann::json partJson(const KdPart& p) { return {{"lo", p.lo}, {"hi", p.hi}}; }

// The samples of this rank: the crop box of its part (cells [lo, hi) as fractions lo / cells,
// hi / cells of the box of voxel centres, renderer/clip_region.h), intersected with the
// user's crop box. Neighbouring parts name their shared face by the same number, so each
// sample of the lattice is taken by one rank (docs/parallel-ranks.md). False: this rank has
// no sample (an empty part, or one outside the user's box).
bool restrictToPart(Settings& s, const KdSplit& split, const KdPart& part) {
  if (part.empty()) return false;
  for (int a = 0; a < 3; ++a) {
    const double n = split.cells[a];
    s.clip.lo[a] = std::max(s.clip.lo[a], part.lo[a] / n);
    s.clip.hi[a] = std::min(s.clip.hi[a], part.hi[a] / n);
    if (!(s.clip.lo[a] < s.clip.hi[a])) return false;
  }
  return true;
}

// Early ray termination across parts (docs/parallel-ranks.md, "Accuracy"): where this
// rank's ray stopped (A >= ert), one process would have stopped at the same sample whenever
// this part is the first the ray meets, so the parts behind add nothing: opacity 1 makes
// "over" drop them exactly. (Only the background term changes, by at most (1 - ert) bg.)
void markTerminated(Image& partial, double ert) {
  if (!(ert < 1)) return;  // off: A >= 1 is opaque already
  const float e = static_cast<float>(ert);
  for (std::size_t i = 3; i < partial.rgba.size(); i += 4)
    if (partial.rgba[i] >= e) partial.rgba[i] = 1.f;
}

}  // namespace

int runRenderOnRanks(Ranks& R, const SceneOptions& opt, Settings s, int frames, double orbitDeg, const std::string& png,
                     const std::string& pfm, const std::string& statsPath) {
  const bool root = R.rank() == 0;
  const auto tStart = Clock::now();
  // Every check of the single-process render, on every rank, so that a bad flag stops all.
  R.step([&] {
    if (frames < 1) throw Error("--frames must be at least 1");
    if (!std::isfinite(orbitDeg) || std::abs(orbitDeg) > 360)
      throw Error("--orbit must be a finite number of degrees within +-360");
    if (s.budgetMs > 0) throw Error("--budget does not run on several processes yet (docs/parallel-ranks.md)");
    // Adaptive image sampling interpolates a pixel from its region's corners when they are
    // alike: each rank would decide that from its own part, not from the composited image.
    if (s.imageRegion > 1 && R.size() > 1) throw Error("--image-region > 1 does not run on several processes (docs/parallel-ranks.md)");
    if (root)
      for (const std::string* p : {&png, &pfm, &statsPath})
        if (!p->empty()) checkWritable(*p);
    const int threads = resolveThreads(s.threads);
    requireMemory(plannedFrameBytes(s.width, s.height, threads), "a " + std::to_string(s.width) + "x" +
                                                                     std::to_string(s.height) + " frame on " +
                                                                     std::to_string(threads) + " threads");
  });
  Scene scene;
  R.step([&] { scene = loadScene(opt); });
  const double readMs = R.max(msSince(tStart));

  KdSplit split;
  bool hasSamples = true;
  std::unique_ptr<LodSession> session;
  std::unique_ptr<FrameRenderer> renderer;
  R.step([&] {
    const auto& v = scene.volume;
    auto cells = [](std::int64_t n) { return static_cast<int>(n > 1 ? n - 1 : 0); };
    split = splitCells({cells(v.nx()), cells(v.ny()), cells(v.nz())}, R.size(), BrickRanges::kBrickCells);
    hasSamples = restrictToPart(s, split, split.parts[static_cast<std::size_t>(R.rank())]);
    renderer = makeFrameRenderer(scene, s, session);
  });

  IceTCompositor compositor(CompositeFormat::Float);
  const glm::dvec3 halfExtent = scene.volume.halfExtent();
  struct Frame {
    FrameStats stats;  // rank 0's, with ms the composited frame's
    std::vector<double> rankMs;
    double compositeMs = 0;
    double samples = 0;
  };
  std::vector<Frame> out;
  Image first, partial, img;
  double firstImageMs = 0;
  for (int f = 0; f < frames; ++f) {
    Settings fs = s;
    fs.camera = orbitView(s.camera, orbitDeg, f, 1);
    for (float& c : fs.background) c = 0;  // premultiplied partials; rank 0 adds the background
    R.barrier();  // the frame starts together on every rank
    const auto t0 = Clock::now();
    Frame fr;
    R.step([&] {
      if (hasSamples) fr.stats = renderer->render(fs, partial);
      else partial = Image(fs.width, fs.height);  // nothing of the volume here: transparent
      if (fs.mode != RenderMode::Reference) markTerminated(partial, fs.ert);  // the reference never stops early
    });
    const double rankMs = msSince(t0);
    const Camera cam = Camera::make(fs.camera, halfExtent, fs.width, fs.height);
    const std::vector<int> order = visibilityOrder(split, cam.w);
    const auto tc = Clock::now();
    R.step([&] { compositor.composite(partial, order, s.background, img); });
    fr.compositeMs = R.max(msSince(tc));
    fr.rankMs = R.gather(rankMs);
    fr.samples = R.sum(static_cast<double>(fr.stats.samples));
    fr.stats.ms = R.max(msSince(t0));
    if (f == 0) {
      first = img;
      firstImageMs = msSince(tStart);
    }
    out.push_back(std::move(fr));
  }
  if (session) session->waitAll();
  const std::vector<double> peakRss = R.gather(static_cast<double>(peakResidentBytes()));
  std::vector<double> ms;
  for (auto& fr : out) ms.push_back(fr.stats.ms);
  const double median = tcvol::median(ms);

  R.step([&] {
    if (!root) return;
    OutputSet files;
    if (!png.empty()) files.add(png, encodePng(first));
    if (!pfm.empty()) files.add(pfm, encodePfm(first));
    if (!statsPath.empty()) {
      // Rank 0's memory; every rank's peak RSS under "parts".
      nlohmann::json j = renderStatsJson(scene, s, frames, orbitDeg, median, readMs, firstImageMs, renderer->memory());
      j["ranks"] = R.size();
      j["composite"] = {{"library", "IceT"}, {"strategy", compositor.strategyName()}, {"format", "rgba-float"}};
      j["parts"] = nlohmann::json::array();
      for (std::size_t r = 0; r < split.parts.size(); ++r) {
        auto p = partJson(split.parts[r]);
        p["peak_rss_bytes"] = peakRss[r];
        j["parts"].push_back(p);
      }
      for (auto& fr : out) {
        auto fj = frameJson(fr.stats);
        fj["samples"] = static_cast<std::uint64_t>(fr.samples);  // every rank's
        fj["rank_ms"] = fr.rankMs;
        fj["composite_ms"] = fr.compositeMs;
        j["frames"].push_back(fj);
      }
      files.add(statsPath, dumpStatsJson(j));
    }
    files.commit();
  });
  if (root) {
    std::printf("rendered %d frame(s) of %s at %dx%d (%s) on %d rank(s): median %.2f ms\n", frames,
                scene.volumeSpec.c_str(), s.width, s.height, renderModeName(s.mode), R.size(), median);
    if (!png.empty()) std::printf("image: %s\n", png.c_str());
    if (!pfm.empty()) std::printf("float image: %s\n", pfm.c_str());
    if (!statsPath.empty()) std::printf("stats: %s\n", statsPath.c_str());
  }
  return 0;
}

}  // namespace tcvol

#endif  // TCVOL_HAVE_MPI
