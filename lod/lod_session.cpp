#include "lod/lod_session.h"

#include <chrono>
#include <string>

#include "renderer/error.h"

namespace tcvol {
namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }
}  // namespace

LodSession::LodSession(const Volume& vol, const TransferFunction& tf, const Settings& base,
                       const LodHierarchy::Progress& progress, QualityFront front, ControllerOptions opt) {
  if (base.mode == RenderMode::Reference) throw Error("level-of-detail rendering runs the fast or brute path, not the reference");
  LodOptions lo;
  lo.scale = base.lodScale;
  auto t0 = Clock::now();
  lod_ = std::make_shared<LodHierarchy>(LodHierarchy::fromVolume(vol, lo, progress));
  renderer_ = std::make_unique<LodRenderer>(lod_);
  renderer_->setTransferFunction(tf);
  buildMs_ = msSince(t0);
  controller_ = std::make_unique<TimeCriticalController>(renderer_->levelInfo(), std::move(front), opt);
  t0 = Clock::now();
  if (base.budgetMs > 0) {
    controller_->calibrate(base, [&](const LodFrame& f, Image& img) { return renderer_->render(f, img); });
  }
  calibrateMs_ = msSince(t0);
}

double LodSession::setTransferFunction(const TransferFunction& tf) {
  const double ms = renderer_->setTransferFunction(tf);
  controller_->setLevels(renderer_->levelInfo());
  return ms;
}

LodSession::Frame LodSession::frame(double nowMs, const Settings& s, bool moving, Image& image) {
  Frame f;
  f.request = controller_->plan(nowMs, s, moving);
  if (f.request.kind == FrameKind::Idle) return f;
  f.stats = renderer_->render(f.request.frame, image);
  controller_->report(f.stats);
  return f;
}

}  // namespace tcvol
