// tcvol render on MPI ranks: sort-last, composited by IceT (docs/parallel-ranks.md).
#include "app/render_ranks.h"

#if TCVOL_HAVE_MPI

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "io/settings_json.h"
#include "io/volume_part.h"
#include "lod/lod_frames.h"
#include "lod/lod_part.h"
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

// The voxels a rank reads for its part (parallel/kd_split.h, partVoxels).
VoxelBox voxelsOfPart(const KdPart& part, const Dims& whole) {
  const PartVoxels v = partVoxels(part, {static_cast<int>(whole[0]), static_cast<int>(whole[1]), static_cast<int>(whole[2])});
  VoxelBox b;
  for (int a = 0; a < 3; ++a) {
    b.lo[a] = v.lo[a];
    b.hi[a] = v.hi[a];
  }
  return b;
}

LevelDims levelDims(const Dims& d) { return {static_cast<int>(d[0]), static_cast<int>(d[1]), static_cast<int>(d[2])}; }

// Half the box of the whole volume's voxel centres, as Volume::halfExtent has it.
glm::dvec3 wholeHalfExtent(const VolumePart& w) {
  return {(w.whole[0] - 1) * 0.5 * w.spacing.x, (w.whole[1] - 1) * 0.5 * w.spacing.y, (w.whole[2] - 1) * 0.5 * w.spacing.z};
}

// Fast and brute frames of one rank's part: the part's grid at its offset in the whole grid,
// the camera of the whole volume's box (renderer/frame_renderer.h's FastFrames, for a part).
class PartFrames final : public FrameRenderer {
 public:
  PartFrames(const Volume& part, const VolumePart& where, const TransferFunction& tf)
      : vol_(part), fast_(partRenderer(part, where, tf)), halfExtent_(wholeHalfExtent(where)) {}
  FrameStats render(const Settings& s, Image& out) override {
    FrameStats st = fast_.render(s, Camera::make(s.camera, halfExtent_, s.width, s.height), out);
    st.boundaryCells = fast_.boundaryCells().cellCount;
    return st;
  }
  MemoryReport memory() const override { return memoryReport(vol_, fast_); }

 private:
  static FastRenderer partRenderer(const Volume& part, const VolumePart& where, const TransferFunction& tf) {
    auto g = std::make_shared<Grid>(normalisedGrid(part));
    for (int a = 0; a < 3; ++a) {
      g->offset[a] = static_cast<int>(where.box.lo[a]);
      g->whole[a] = static_cast<int>(where.whole[a]);
    }
    auto structures = TfStructures::build(*g, tf);
    return FastRenderer(std::move(g), std::move(structures));
  }
  const Volume& vol_;
  FastRenderer fast_;
  glm::dvec3 halfExtent_;
};

// The time budget across ranks (docs/parallel-ranks.md, "The time budget on ranks"): one plan
// a frame for every rank. Rank 0's quality front (best first, without adaptive image
// sampling, which ranks refuse) is every rank's list of candidates; each rank predicts each
// with its own controller's cost model, calibrated on its part's frames; the ranks take the
// maximum (the slowest rank's prediction) and add the last frame's compositing time; the best
// candidate whose sum fits the budget, else the cheapest, is every rank's. So every rank
// renders the same level, step and early termination.
class RankBudget {
 public:
  // ctl: rank 0's (the others' is not read; null on a rank without voxels).
  RankBudget(const Ranks& R, const TimeCriticalController* ctl) {
    std::vector<double> flat;
    if (R.rank() == 0 && !ctl) throw Error("internal: rank 0 has no part to plan from");
    if (R.rank() == 0)
      for (const Candidate& c : ctl->front().candidates)
        if (c.imageRegion == 1)
          flat.insert(flat.end(), {double(c.level), c.step, c.ert, c.downsample, c.colorThreshold, c.expectedError});
    R.broadcast(flat);
    for (std::size_t i = 0; i + 6 <= flat.size(); i += 6) {
      Candidate c;
      c.level = static_cast<int>(flat[i]);
      c.step = flat[i + 1];
      c.ert = flat[i + 2];
      c.downsample = flat[i + 3];
      c.colorThreshold = flat[i + 4];
      c.expectedError = flat[i + 5];
      candidates_.push_back(c);
    }
    if (candidates_.empty()) throw Error("internal: no candidate for the budget on ranks");
  }
  struct Plan {
    Candidate candidate;
    double predictedMs = 0;  // the slowest rank's prediction plus the compositing
  };
  // ctl: null on a rank without samples (it predicts nothing). Collective.
  Plan plan(const Ranks& R, const TimeCriticalController* ctl, const Settings& base, double compositeMs) const {
    std::vector<double> mine(candidates_.size(), 0.0);
    if (ctl)
      for (std::size_t i = 0; i < candidates_.size(); ++i) mine[i] = ctl->predict(candidates_[i], base);
    const std::vector<double> slowest = R.max(mine);
    std::size_t pick = 0;
    bool fits = false;
    for (std::size_t i = 0; i < candidates_.size() && !fits; ++i)
      if (slowest[i] + compositeMs <= base.budgetMs) {
        pick = i;
        fits = true;
      }
    if (!fits)
      for (std::size_t i = 1; i < candidates_.size(); ++i)
        if (slowest[i] < slowest[pick]) pick = i;
    return {candidates_[pick], slowest[pick] + compositeMs};
  }

 private:
  std::vector<Candidate> candidates_;
};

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
    // Adaptive image sampling interpolates a pixel from its region's corners when they are
    // alike: each rank would decide that from its own part, not from the composited image.
    if (s.imageRegion > 1 && R.size() > 1) throw Error("--image-region > 1 does not run on several processes (docs/parallel-ranks.md)");
    // IceT blends the partials front to back; a MIP / MinIP pixel is the extreme over the
    // whole ray, which blending the parts' extremes does not give.
    if (s.composite != Composite::Over && R.size() > 1)
      throw Error(std::string("--composite ") + compositeName(s.composite) +
                  " does not run on several processes (docs/parallel-ranks.md)");
    if (root)
      for (const std::string* p : {&png, &pfm, &statsPath})
        if (!p->empty()) checkWritable(*p);
    const int threads = resolveThreads(s.threads);
    requireMemory(plannedFrameBytes(s.width, s.height, threads), "a " + std::to_string(s.width) + "x" +
                                                                     std::to_string(s.height) + " frame on " +
                                                                     std::to_string(threads) + " threads");
  });
  // Each rank reads only its part of the volume for fast and brute frames, and for levels of
  // detail the level-0 voxels its levels' low-pass filters reach (docs/parallel-ranks.md, "What
  // each rank holds"); the reference renderer takes the whole.
  const bool lodFrames = s.level > 0 || s.budgetMs > 0;
  const bool byParts = s.mode != RenderMode::Reference && !opt.rightHanded;
  LodOptions lodOpt;
  lodOpt.scale = s.lodScale;
  // A fixed level needs no coarser one (the finer levels' dims do not depend on the count):
  // its part reads only what the filters of levels 0 .. L reach.
  if (s.budgetMs <= 0 && s.level > 0) lodOpt.maxLevels = std::min(lodOpt.maxLevels, s.level + 1);
  const std::size_t me = static_cast<std::size_t>(R.rank());
  auto splitOf = [&](const Dims& d) {
    auto cells = [](std::int64_t n) { return static_cast<int>(n > 1 ? n - 1 : 0); };
    return splitCells({cells(d[0]), cells(d[1]), cells(d[2])}, R.size(), BrickRanges::kBrickCells);
  };
  Scene scene;
  KdSplit split;
  VolumePart where;
  R.step([&] {
    if (!byParts) {
      scene = loadScene(opt);
      split = splitOf(scene.volume.dims());
      return;
    }
    where = readVolumePart(opt.volume, opt.raw(), [&](const Dims& whole) {
      split = splitOf(whole);
      const KdPart& part = split.parts[me];
      if (!lodFrames || part.empty()) return voxelsOfPart(part, whole);
      const LodPartBox src = lodPartSource(levelDims(whole), lodOpt, {part.lo, part.hi});
      VoxelBox b;
      for (int a = 0; a < 3; ++a) {
        b.lo[a] = src.lo[a];
        b.hi[a] = src.hi[a];
      }
      return b;
    });
    scene.volumeSpec = opt.volume;
    scene.volume = std::move(where.volume);
    scene.tfSpec = opt.tf.empty() ? defaultTransferFunction(opt.volume) : opt.tf;
    scene.tf = TransferFunction::fromSpec(scene.tfSpec);
  });
  if (byParts) {
    // The window is the whole volume's: its data range is the range over the parts (they
    // cover it): the default window of i16 and f32 volumes (renderer/volume.h), and the data
    // window of SceneOptions.dataWindow.
    const Volume& v = scene.volume;
    const bool finite = v.voxelCount() > v.nonFiniteCount();
    const double inf = std::numeric_limits<double>::infinity();
    const double lo = -R.max(finite ? -v.dataMin() : inf), hi = R.max(finite ? v.dataMax() : -inf);
    const double nonFinite = R.max(static_cast<double>(v.nonFiniteCount()));
    R.step([&] {
      applyWindowOptions(scene.volume, opt, lo, hi);
      const bool typeWindow = v.type() == VoxelType::U8 || v.type() == VoxelType::U16;
      if (opt.window.empty() && !opt.dataWindow && !typeWindow && hi > lo) scene.volume.setWindow(lo, hi);
    });
    if (root && nonFinite > 0)
      std::fprintf(stderr, "tcvol: warning: non-finite voxels (NaN/Inf) in '%s' are treated as 0\n", opt.volume.c_str());
  }
  const double readMs = R.max(msSince(tStart));

  bool hasSamples = true;
  std::unique_ptr<LodSession> session;
  std::unique_ptr<FrameRenderer> renderer;
  R.step([&] {
    hasSamples = restrictToPart(s, split, split.parts[me]);
    if (lodFrames && byParts) {
      // The part's own levels (lod/lod_part.h): parts of the whole volume's levels, all built,
      // and the calibration, before the first frame, so that every rank plans from the same
      // levels (docs/parallel-ranks.md, "Levels of detail on ranks").
      const KdPart& part = split.parts[me];
      if (part.empty()) return;  // no voxel here: transparent frames, no plan of its own
      auto level0 = std::make_shared<Grid>(normalisedGrid(scene.volume));
      for (int a = 0; a < 3; ++a) {
        level0->offset[a] = static_cast<int>(where.box.lo[a]);
        level0->whole[a] = static_cast<int>(where.whole[a]);
      }
      auto lod = std::make_shared<LodHierarchy>(LodHierarchy::forPart(std::move(level0), {part.lo, part.hi}, lodOpt));
      if (s.budgetMs <= 0 && s.level >= lod->levelCount())
        throw Error("--level " + std::to_string(s.level) + ": this volume has levels 0.." +
                    std::to_string(lod->levelCount() - 1));
      session = std::make_unique<LodSession>(scene.volume, std::move(lod), scene.tf, s);
      renderer = std::make_unique<LodFrames>(*session);
    } else if (s.budgetMs > 0) {
      // Every level and the calibration before the first frame, so that every rank plans from
      // the same levels (lod/lod_session.h, Prepare::Before).
      session = std::make_unique<LodSession>(scene.volume, scene.tf, s, LodHierarchy::Progress{}, QualityFront{},
                                             ControllerOptions{}, LodSession::Prepare::Before);
      renderer = std::make_unique<LodFrames>(*session);
    } else if (!byParts) renderer = makeFrameRenderer(scene, s, session);
    else if (!split.parts[me].empty()) renderer = std::make_unique<PartFrames>(scene.volume, where, scene.tf);
  });
  std::unique_ptr<RankBudget> budget;
  if (s.budgetMs > 0) R.step([&] { budget = std::make_unique<RankBudget>(R, session ? &session->controller() : nullptr); });
  IceTCompositor compositor(CompositeFormat::Float);
  const glm::dvec3 halfExtent = byParts ? wholeHalfExtent(where) : scene.volume.halfExtent();
  struct Frame {
    FrameStats stats;  // rank 0's, with ms the composited frame's
    std::vector<double> rankMs;
    double compositeMs = 0;
    double samples = 0;
    std::vector<double> rankLevel;      // the level each rank rendered (budget)
    std::vector<double> rankPredicted;  // each rank's prediction of its render (budget)
    double planMs = 0;                  // the agreed plan's prediction (budget)
  };
  double lastCompositeMs = 0;
  std::vector<double> overheads;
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
    LodFrame planned;
    RankBudget::Plan p;
    TimeCriticalController* ctl = budget && hasSamples && session ? &session->controller() : nullptr;
    if (budget) {
      R.step([&] { p = budget->plan(R, ctl, fs, lastCompositeMs); });
      planned = p.candidate.apply(fs);
      fr.planMs = p.predictedMs;
    }
    double rankMs = 0;  // this rank's own render, before the collective check waits for the others
    R.step([&] {
      const auto tr = Clock::now();
      if (!hasSamples || !renderer) partial = Image(fs.width, fs.height);  // nothing of the volume here: transparent
      else if (budget) fr.stats = session->renderer().render(planned, partial);
      else fr.stats = renderer->render(fs, partial);
      const Settings& used = budget ? planned.settings : fs;
      if (used.mode != RenderMode::Reference) markTerminated(partial, used.ert);  // the reference never stops early
      rankMs = msSince(tr);
      // The rank's cost model learns its own render of the agreed plan (the single process's
      // controller learns each frame it planned, report()): the next plan's predictions follow
      // the frames measured (docs/parallel-ranks.md, "The time budget on ranks").
      if (ctl) ctl->observe(p.candidate, fs, fr.stats);
    });
    if (budget) {
      fr.rankLevel = R.gather(static_cast<double>(planned.settings.level));
      fr.rankPredicted = R.gather(fr.stats.predictedMs);
    }
    const Camera cam = Camera::make(fs.camera, halfExtent, fs.width, fs.height);
    const std::vector<int> order = visibilityOrder(split, cam.w);
    const auto tc = Clock::now();
    R.step([&] { compositor.composite(partial, order, s.background, img); });
    fr.compositeMs = R.max(msSince(tc));
    fr.rankMs = R.gather(rankMs);
    fr.samples = R.sum(static_cast<double>(fr.stats.samples));
    fr.stats.ms = R.max(msSince(t0));
    // What the composited frame cost beyond the slowest rank's render: the plan, the
    // compositing, the waits and the collectives; the next plan adds the median of the last 5
    // frames' to the slowest rank's prediction (one frame descheduled on busy cores does not
    // move it; the slowest rank's compositing time alone would count the other ranks' waits
    // for it twice). Every rank computes it from the same reduced numbers: one plan.
    overheads.push_back(std::max(0.0, fr.stats.ms - R.max(rankMs)));
    if (overheads.size() > 5) overheads.erase(overheads.begin());
    lastCompositeMs = tcvol::median(overheads);
    if (f == 0) {
      first = img;
      firstImageMs = msSince(tStart);
    }
    out.push_back(std::move(fr));
  }
  if (session) session->waitAll();
  const std::vector<double> peakRss = R.gather(static_cast<double>(peakResidentBytes()));
  // What each rank read: its voxel box and how (at offsets, or the whole volume cropped).
  std::vector<std::vector<double>> boxes;
  for (int a = 0; a < 3; ++a) boxes.push_back(R.gather(static_cast<double>(where.box.lo[a])));
  for (int a = 0; a < 3; ++a) boxes.push_back(R.gather(static_cast<double>(where.box.hi[a])));
  const std::vector<double> atOffsets = R.gather(where.atOffsets ? 1 : 0);
  // The frames each rank's cost model learnt from since its calibration (-1: no model here).
  const std::vector<double> observed =
      R.gather(budget && session ? static_cast<double>(session->controller().costModel().observations()) : -1.0);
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
      nlohmann::json j = renderStatsJson(scene, s, frames, orbitDeg, median, readMs, firstImageMs,
                                         renderer ? renderer->memory() : MemoryReport{});
      j["ranks"] = R.size();
      if (byParts) j["dims"] = where.whole;
      j["composite"] = {{"library", "IceT"}, {"strategy", compositor.strategyName()}, {"format", "rgba-float"}};
      j["parts"] = nlohmann::json::array();
      for (std::size_t r = 0; r < split.parts.size(); ++r) {
        auto p = partJson(split.parts[r]);
        p["peak_rss_bytes"] = peakRss[r];
        if (budget) p["model_observations"] = static_cast<int>(observed[r]);
        if (byParts) {
          auto at = [&](int k) { return static_cast<std::int64_t>(boxes[static_cast<std::size_t>(k)][r]); };
          p["voxels_lo"] = {at(0), at(1), at(2)};
          p["voxels_hi"] = {at(3), at(4), at(5)};
          p["read"] = atOffsets[r] > 0 ? "offsets" : "whole, cropped";
        } else {
          p["read"] = "whole";
        }
        j["parts"].push_back(p);
      }
      for (auto& fr : out) {
        auto fj = frameJson(fr.stats);
        fj["samples"] = static_cast<std::uint64_t>(fr.samples);  // every rank's
        fj["rank_ms"] = fr.rankMs;
        fj["composite_ms"] = fr.compositeMs;
        if (budget) {
          fj["rank_level"] = nlohmann::json::array();
          for (double l : fr.rankLevel) fj["rank_level"].push_back(static_cast<int>(l));
          fj["plan_ms"] = fr.planMs;
          fj["rank_predicted_ms"] = fr.rankPredicted;
          fj["level"] = static_cast<int>(fr.rankLevel.empty() ? 0 : fr.rankLevel[0]);
        }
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
