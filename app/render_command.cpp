// tcvol render: one image or an orbit of frames, PNG / PFM / stats JSON.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "app/render_ranks.h"
#include "io/settings_json.h"
#include "view/scene.h"
#include "lod/lod_frames.h"
#include "renderer/atomic_file.h"
#include "renderer/clock.h"
#include "renderer/frame_renderer.h"
#include "renderer/memory_budget.h"
#include "renderer/process_memory.h"
#include "renderer/quantile.h"
#if TCVOL_HAVE_MPI
#include "parallel/ranks.h"
#endif

namespace tcvol {

nlohmann::json memoryJson(const MemoryReport& m) {
  nlohmann::json j;
  for (const auto& e : m.entries) j["structures"][e.name] = e.bytes;
  j["total_bytes"] = m.total();
  j["bytes_per_voxel"] = m.perVoxel();
  j["level0_shares_volume"] = m.level0Shared;
  j["rss_bytes"] = residentBytes();
  j["peak_rss_bytes"] = peakResidentBytes();
  return j;
}

nlohmann::json renderStatsJson(const Scene& scene, const Settings& s, int frames, double orbitDeg, double medianMs,
                               double readMs, double firstImageMs, const MemoryReport& memory) {
  nlohmann::json j;
  j["volume"] = scene.volumeSpec;
  j["tf"] = scene.tfSpec;
  j["dims"] = {scene.volume.nx(), scene.volume.ny(), scene.volume.nz()};
  j["settings"] = settingsJson(s);
  j["settings"]["frames"] = frames;
  j["settings"]["orbit_deg"] = orbitDeg;
  j["median_ms"] = medianMs;
  j["read_ms"] = readMs;
  j["first_image_ms"] = firstImageMs;
  j["memory"] = memoryJson(memory);
  j["frames"] = nlohmann::json::array();
  return j;
}

// A file name that is not UTF-8 is written with U+FFFD in its place.
std::string dumpStatsJson(const nlohmann::json& j) {
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + '\n';
}

std::unique_ptr<FrameRenderer> makeFrameRenderer(const Scene& scene, const Settings& s,
                                                 std::unique_ptr<LodSession>& session) {
  if (s.level > 0 || s.budgetMs > 0) {
    // Prepared in the background (lod/lod_session.h): a budget's frames come from the levels
    // ready so far, a fixed level waits for its own.
    session = std::make_unique<LodSession>(scene.volume, scene.tf, s, LodHierarchy::Progress{}, QualityFront{},
                                           ControllerOptions{}, LodSession::Prepare::Background);
    if (s.budgetMs <= 0 && s.level >= session->hierarchy().levelCount())
      throw Error("--level " + std::to_string(s.level) + ": this volume has levels 0.." +
                  std::to_string(session->hierarchy().levelCount() - 1));
    return std::make_unique<LodFrames>(*session);
  }
  if (s.mode == RenderMode::Reference) return std::make_unique<ReferenceFrames>(scene.volume, scene.tf);
  return std::make_unique<FastFrames>(scene.volume, scene.tf);
}

namespace {

int runRender(const SceneOptions& opt, Settings s, int frames, double orbitDeg, const std::string& png,
              const std::string& pfm, const std::string& statsPath) {
#if TCVOL_HAVE_MPI
  if (Ranks* ranks = Ranks::active()) return runRenderOnRanks(*ranks, opt, s, frames, orbitDeg, png, pfm, statsPath);
#endif
  if (frames < 1) throw Error("--frames must be at least 1");
  const auto tStart = Clock::now();
  if (!std::isfinite(orbitDeg) || std::abs(orbitDeg) > 360) throw Error("--orbit must be a finite number of degrees within +-360");
  for (const std::string* p : {&png, &pfm, &statsPath})  // before the work, not after it
    if (!p->empty()) checkWritable(*p);
  const int threads = resolveThreads(s.threads);
  requireMemory(plannedFrameBytes(s.width, s.height, threads),
                "a " + std::to_string(s.width) + "x" + std::to_string(s.height) + " frame on " + std::to_string(threads) + " threads");
  // On a terminal, one line per phase on stderr (reading, preparing, the first frame), so an
  // open that takes seconds says what it is doing; never when stderr is a file or a pipe.
  const bool tty = ::isatty(2) == 1;
  auto phase = [&](const char* what) {
    if (tty) std::fprintf(stderr, "%s (%.1f s)\n", what, msSince(tStart) / 1000);
  };
  phase(("reading " + opt.volume).c_str());
  Scene scene = loadScene(opt);
  const double readMs = msSince(tStart);
  phase("preparing");
  double firstImageMs = 0;
  // --level L > 0 or --budget MS > 0: through the levels of detail, at the fixed level or
  // planned by the controller (lod/lod_frames.h); else the fast renderer or the reference.
  std::unique_ptr<LodSession> session;
  std::unique_ptr<FrameRenderer> renderer = makeFrameRenderer(scene, s, session);
  std::vector<FrameStats> stats;
  Image first, img;
  for (int f = 0; f < frames; ++f) {
    Settings fs = s;
    fs.camera = orbitView(s.camera, orbitDeg, f, 1);
    if (f == 0) phase("rendering");
    stats.push_back(renderer->render(fs, img));
    if (f == 0) {
      first = img;
      firstImageMs = msSince(tStart);
    }
  }
  // The frames never waited for the background preparation; the outputs do, so that the
  // memory report (and the process's peak) covers every level and structure whatever the
  // frame count.
  if (session) session->waitAll();
  std::vector<double> ms;
  for (auto& st : stats) ms.push_back(st.ms);
  const double median = tcvol::median(ms);

  // All outputs or none (renderer/atomic_file.h): each is written to its temporary, then
  // they are renamed together.
  OutputSet out;
  if (!png.empty()) out.add(png, encodePng(first));
  if (!pfm.empty()) out.add(pfm, encodePfm(first));
  if (!statsPath.empty()) {
    nlohmann::json j = renderStatsJson(scene, s, frames, orbitDeg, median, readMs, firstImageMs, renderer->memory());
    for (auto& st : stats) j["frames"].push_back(frameJson(st));
    out.add(statsPath, dumpStatsJson(j));
  }
  out.commit();
  std::printf("rendered %d frame(s) of %s at %dx%d (%s): median %.2f ms\n", frames, scene.volumeSpec.c_str(), s.width,
              s.height, renderModeName(s.mode), median);
  if (!png.empty()) std::printf("image: %s\n", png.c_str());
  if (!pfm.empty()) std::printf("float image: %s\n", pfm.c_str());
  if (!statsPath.empty()) std::printf("stats: %s\n", statsPath.c_str());
  return 0;
}

}  // namespace

Command addRenderCommand(CLI::App& app) {
  struct State {
    SceneOptions scene;
    Settings settings;
    std::string size, mode, png, pfm, stats;
    ClipText clip;
    int frames = 1;
    double orbit = 10;
  };
  auto st = std::make_shared<State>();
  auto* render = app.add_subcommand("render", "render images to PNG / PFM with frame statistics");
  addSceneOptions(*render, st->scene, true);
  addSettingsOptions(*render, st->settings, st->size, st->mode);
  addClipOptions(*render, st->clip);
  render->add_option("--frames", st->frames, "number of frames (azimuth advances by --orbit per frame)")->check(CLI::Range(1, 100000));
  render->add_option("--orbit", st->orbit, "azimuth step per frame, degrees")->default_val(10);
  render->add_option("--out", st->png, "PNG of the first frame");
  render->add_option("--pfm", st->pfm, "float PFM of the first frame");
  render->add_option("--stats", st->stats, "frame statistics as JSON");
  return {render, [st] {
            applySettingsText(st->settings, st->size, st->mode);
            applyClipText(st->settings, st->clip);
            return runRender(st->scene, st->settings, st->frames, st->orbit, st->png, st->pfm, st->stats);
          }};
}

}  // namespace tcvol
