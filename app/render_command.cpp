// tcvol render: one image or an orbit of frames, PNG / PFM / stats JSON.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>

#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "io/settings_json.h"
#include "view/scene.h"
#include "lod/lod_session.h"
#include "renderer/atomic_file.h"
#include "renderer/memory_budget.h"
#include "renderer/fast_renderer.h"
#include "renderer/reference_renderer.h"

namespace tcvol {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// `tcvol render` with --level L > 0 or --budget MS > 0: `frames` frames, the azimuth advancing
// by orbitDeg a frame, at the fixed level (no budget) or through the controller (the camera
// counts as moving every frame). Returns each frame's stats (level and predicted_ms filled
// in) and leaves the first frame's image in `first`. Throws Error for the reference mode or
// a level the hierarchy does not have.
std::vector<FrameStats> renderLodFrames(const Volume& vol, const TransferFunction& tf, const Settings& s, int frames,
                                        double orbitDeg, Image& first) {
  if (frames < 1) throw Error("--frames must be at least 1");
  LodSession session(vol, tf, s);
  if (s.budgetMs <= 0 && s.level >= session.hierarchy().levelCount())
    throw Error("--level " + std::to_string(s.level) + ": this volume has levels 0.." +
                std::to_string(session.hierarchy().levelCount() - 1));
  std::vector<FrameStats> stats;
  Image img;
  const auto t0 = Clock::now();
  for (int f = 0; f < frames; ++f) {
    Settings fs = s;
    fs.camera.azimuth = s.camera.azimuth + f * orbitDeg;
    FrameStats st;
    if (s.budgetMs > 0) {
      st = session.frame(msSince(t0), fs, true, img).stats;
    } else {
      LodFrame lf;
      lf.settings = fs;
      st = session.renderer().render(lf, img);
    }
    stats.push_back(st);
    if (f == 0) first = img;
  }
  return stats;
}

int runRender(const SceneOptions& opt, Settings s, int frames, double orbitDeg, const std::string& png,
              const std::string& pfm, const std::string& statsPath) {
  if (frames < 1) throw Error("--frames must be at least 1");
  if (!std::isfinite(orbitDeg) || std::abs(orbitDeg) > 360) throw Error("--orbit must be a finite number of degrees within +-360");
  for (const std::string* p : {&png, &pfm, &statsPath})  // before the work, not after it
    if (!p->empty()) checkWritable(*p);
  const int threads = resolveThreads(s.threads);
  requireMemory(plannedFrameBytes(s.width, s.height, threads),
                "a " + std::to_string(s.width) + "x" + std::to_string(s.height) + " frame on " + std::to_string(threads) + " threads");
  Scene scene = loadScene(opt);
  std::unique_ptr<FastRenderer> fast;
  std::unique_ptr<ReferenceRenderer> ref;
  std::vector<FrameStats> stats;
  Image first, img;
  const bool lod = s.level > 0 || s.budgetMs > 0;  // through the LOD hierarchy (lod/lod_session.h)
  if (lod) stats = renderLodFrames(scene.volume, scene.tf, s, frames, orbitDeg, first);
  else if (s.mode == RenderMode::Reference) ref = std::make_unique<ReferenceRenderer>(scene.volume);
  else {
    fast = std::make_unique<FastRenderer>(std::make_shared<Grid>(normalisedGrid(scene.volume)));
    fast->setTransferFunction(scene.tf);
  }
  for (int f = 0; f < frames && !lod; ++f) {
    Settings fs = s;
    fs.camera.azimuth = s.camera.azimuth + f * orbitDeg;
    Camera cam = Camera::make(fs.camera, scene.volume.halfExtent(), fs.width, fs.height);
    FrameStats st = ref ? ref->render(fs, cam, scene.tf, img) : fast->render(fs, cam, img);
    if (fast) st.boundaryCells = fast->boundaryCells().cellCount;
    stats.push_back(st);
    if (f == 0) first = img;
  }
  std::vector<double> ms;
  for (auto& st : stats) ms.push_back(st.ms);
  std::sort(ms.begin(), ms.end());
  const double median = ms.size() % 2 ? ms[ms.size() / 2] : 0.5 * (ms[ms.size() / 2 - 1] + ms[ms.size() / 2]);

  // All outputs or none (renderer/atomic_file.h): each is written to its temporary, then
  // they are renamed together.
  OutputSet out;
  if (!png.empty()) out.add(png, encodePng(first));
  if (!pfm.empty()) out.add(pfm, encodePfm(first));
  if (!statsPath.empty()) {
    nlohmann::json j;
    j["volume"] = scene.volumeSpec;
    j["tf"] = scene.tfSpec;
    j["dims"] = {scene.volume.nx(), scene.volume.ny(), scene.volume.nz()};
    j["settings"] = settingsJson(s);
    j["settings"]["frames"] = frames;
    j["settings"]["orbit_deg"] = orbitDeg;
    j["median_ms"] = median;
    j["frames"] = nlohmann::json::array();
    for (auto& st : stats) j["frames"].push_back(frameJson(st));
    // A file name that is not UTF-8 is written with U+FFFD in its place.
    out.add(statsPath, j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + '\n');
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
    int frames = 1;
    double orbit = 10;
  };
  auto st = std::make_shared<State>();
  auto* render = app.add_subcommand("render", "render images to PNG / PFM with frame statistics");
  addSceneOptions(*render, st->scene, true);
  addSettingsOptions(*render, st->settings, st->size, st->mode);
  render->add_option("--frames", st->frames, "number of frames (azimuth advances by --orbit per frame)")->check(CLI::Range(1, 100000));
  render->add_option("--orbit", st->orbit, "azimuth step per frame, degrees")->default_val(10);
  render->add_option("--out", st->png, "PNG of the first frame");
  render->add_option("--pfm", st->pfm, "float PFM of the first frame");
  render->add_option("--stats", st->stats, "frame statistics as JSON");
  return {render, [st] {
            applySettingsText(st->settings, st->size, st->mode);
            return runRender(st->scene, st->settings, st->frames, st->orbit, st->png, st->pfm, st->stats);
          }};
}

}  // namespace tcvol
