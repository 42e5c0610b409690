#include "lod/lod_session.h"

#include <string>

#include "renderer/clock.h"
#include "renderer/error.h"

namespace tcvol {

LodSession::LodSession(const Volume& vol, const TransferFunction& tf, const Settings& base,
                       const LodHierarchy::Progress& progress, QualityFront front, ControllerOptions opt, Prepare prepare,
                       std::function<void()> onProgress)
    : volume_(vol), front_(std::move(front)), opt_(opt) {
  if (base.mode == RenderMode::Reference) throw Error("level-of-detail rendering runs the fast or brute path, not the reference");
  LodOptions lo;
  lo.scale = base.lodScale;
  auto t0 = Clock::now();
  if (prepare == Prepare::Before) {
    lod_ = std::make_shared<LodHierarchy>(LodHierarchy::fromVolume(vol, lo, progress));
    prepareBefore(tf, base, t0);
    return;
  }
  lod_ = LodHierarchy::deferred(std::make_shared<Grid>(normalisedGrid(vol)), lo);
  renderer_ = std::make_unique<LodRenderer>(lod_, LodRenderer::Empty);
  const std::uint64_t version = renderer_->newTransferFunction();
  Preparation::Options po;
  po.onProgress = [progress, onProgress](int ready, int count) {
    if (progress) progress(static_cast<double>(ready) / count, ready, count);
    if (onProgress) onProgress();
  };
  calibrationWanted_ = base.budgetMs > 0;
  if (base.budgetMs > 0) po.finally = [this, base](const Preparation& p) { return calibrateInBackground(base, p); };
  prep_ = std::make_unique<Preparation>(lod_, tf, version, std::move(po));
  prep_->waitReady(0);  // the first frame needs one level: level 0's structures come first
  controller_ = std::make_unique<TimeCriticalController>(renderer_->levelInfo(), front_, opt_);
  update();
  buildMs_ = msSince(t0);
}

LodSession::LodSession(const Volume& vol, std::shared_ptr<LodHierarchy> lod, const TransferFunction& tf,
                       const Settings& base, QualityFront front, ControllerOptions opt)
    : volume_(vol), lod_(std::move(lod)), front_(std::move(front)), opt_(opt) {
  if (base.mode == RenderMode::Reference) throw Error("level-of-detail rendering runs the fast or brute path, not the reference");
  prepareBefore(tf, base, Clock::now());
}

void LodSession::prepareBefore(const TransferFunction& tf, const Settings& base, Clock::time_point t0) {
  renderer_ = std::make_unique<LodRenderer>(lod_, LodRenderer::Empty);
  renderer_->setTransferFunction(tf);
  buildMs_ = msSince(t0);
  controller_ = std::make_unique<TimeCriticalController>(renderer_->levelInfo(), front_, opt_);
  t0 = Clock::now();
  if (base.budgetMs > 0)
    controller_->calibrate(base, [&](const LodFrame& f, Image& img) { return renderer_->render(f, img); });
  calibrateMs_ = msSince(t0);
}

LodSession::~LodSession() { prep_.reset(); }  // joins the worker before the renderer goes

bool LodSession::calibrateInBackground(const Settings& base, const Preparation& prep) {
  // A renderer and controller of its own (the frames' renderer belongs to the render thread),
  // sharing the grids and the TF structures the worker built.
  const auto t0 = Clock::now();
  const std::uint64_t version = prep.version();
  LodRenderer r(lod_, LodRenderer::Empty);
  const std::uint64_t v = r.newTransferFunction();
  const auto latest = prep.latest();
  for (int l = 0; l < lod_->levelCount(); ++l)
    if (latest[static_cast<std::size_t>(l)]) r.install(l, latest[static_cast<std::size_t>(l)], v);
  if (!r.ready(0) || prep.superseded(version)) return false;  // a TF change came meanwhile: again later
  TimeCriticalController cal(r.levelInfo(), front_, opt_);
  struct Stopped {};
  try {
    cal.calibrate(base, [&](const LodFrame& f, Image& img) {
      if (prep.superseded(version)) throw Stopped{};  // closing, or a new TF to prepare first: give up
      return r.render(f, img);
    });
  } catch (const Stopped&) {
    return false;
  }
  std::lock_guard lock(calMutex_);
  calModel_ = cal.costModel();
  calErrors_ = cal.front().errors;
  calibrated_ = true;
  calibrateMs_ = msSince(t0);
  return true;
}

bool LodSession::update() {
  if (!prep_) return false;
  bool changed = false;
  for (Preparation::Result& r : prep_->take()) changed = renderer_->install(r.level, std::move(r.structures), r.version) || changed;
  if (changed) controller_->updateReadiness(renderer_->levelInfo());
  std::lock_guard lock(calMutex_);
  if (calibrated_ && !calibrationTaken_) {
    controller_->adoptCalibration(calModel_, calErrors_);
    calibrationTaken_ = true;
    changed = true;
  }
  return changed;
}

void LodSession::waitReady(int level) {
  if (!prep_) return;
  if (!renderer_->ready(level)) prep_->waitReady(level);
  update();
}

void LodSession::waitAll() {
  if (!prep_) return;
  prep_->waitAll();
  update();
}

bool LodSession::prepared() const {
  if (!prep_) return true;
  if (!prep_->failure().empty()) return true;
  if (!allReady()) return false;
  std::lock_guard lock(calMutex_);
  return calibrationTaken_ || !calibrationWanted_;
}

int LodSession::readyLevels() const {
  int n = 0;
  for (int l = 0; l < lod_->levelCount(); ++l) n += renderer_->ready(l);
  return n;
}

double LodSession::setTransferFunction(const TransferFunction& tf) {
  if (!prep_) {
    const double ms = renderer_->setTransferFunction(tf);
    controller_->setLevels(renderer_->levelInfo());
    return ms;
  }
  const std::uint64_t v = renderer_->newTransferFunction();
  prep_->setTransferFunction(tf, v);  // the coarsest level first: ready within a millisecond
  controller_->setLevels(renderer_->levelInfo());
  return 0;  // nothing built on this thread
}

LodSession::Frame LodSession::frame(double nowMs, const Settings& s, bool moving, Image& image) {
  update();
  Frame f;
  f.request = controller_->plan(nowMs, s, moving);
  if (f.request.kind == FrameKind::Idle) return f;
  f.stats = renderer_->render(f.request.frame, image);
  controller_->report(f.stats);
  return f;
}

}  // namespace tcvol
