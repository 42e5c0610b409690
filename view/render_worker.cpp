#include "view/render_worker.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "view/view_options.h"  // kViewerBudgetMs
#include "view/histogram.h"
#include "view/movie.h"
#include "lod/lod_frames.h"
#include "renderer/clock.h"
#include "renderer/image.h"

namespace tcvol::ui {

namespace {

constexpr int kHistogramBins = 128;

void toRgba8(const Image& img, std::vector<std::uint8_t>& out) {
  out.resize(img.rgba.size());
  for (std::size_t i = 0; i < img.rgba.size(); i += 4) {
    for (int c = 0; c < 3; ++c)
      out[i + c] = static_cast<std::uint8_t>(std::lround(255.f * std::clamp(img.rgba[i + c], 0.f, 1.f)));
    out[i + 3] = 255;
  }
}

// What the panels show of a newly opened volume.
void describeScene(SceneInfo& info, const std::string& spec, const Scene& scene, const Grid& grid) {
  info.spec = spec;
  info.nx = static_cast<int>(scene.volume.nx());
  info.ny = static_cast<int>(scene.volume.ny());
  info.nz = static_cast<int>(scene.volume.nz());
  info.placement = scene.volume.placement();
  info.halfExtent = scene.volume.halfExtent();
  info.windowLo = scene.volume.windowLo();
  info.windowHi = scene.volume.windowHi();
  info.histogram = valueHistogram(grid, kHistogramBins);
  info.defaultTf = scene.tf;
  info.defaultTfName = scene.tfSpec;
}

}  // namespace

bool sameImage(const Settings& a, const Settings& b) {
  if ((a.budgetMs > 0) != (b.budgetMs > 0)) return false;
  return sameFields(a, b, kRoleAll & ~(kRoleBudget | kRoleLevel)) && (a.budgetMs > 0 || a.level == b.level);
}

bool sameRequest(const RenderJob& a, const RenderJob& b) {
  return a.settings == b.settings && a.tfVersion == b.tfVersion && a.volumeVersion == b.volumeVersion &&
         a.interacting == b.interacting;
}

namespace {

}  // namespace

std::vector<Settings> eyeViews(const Settings& s) {
  if (s.stereo == StereoMode::Off) return {s};
  Settings eye = s;
  if (s.stereo == StereoMode::SideBySide) eye.width = std::max(1, s.width / 2);
  eye.budgetMs = s.budgetMs / 2;
  std::vector<Settings> v(2, eye);
  v[0].camera.azimuth -= 0.5 * s.eyeSeparation;
  v[1].camera.azimuth += 0.5 * s.eyeSeparation;
  return v;
}

RenderWorker::RenderWorker(Scene scene, SceneOptions options) : options_(std::move(options)) {
  describeScene(scene_, scene.volumeSpec, scene, normalisedGrid(scene.volume));
  scene_.version = 1;
  scene_.openStage = "waiting for the first frame";
  firstScene_ = std::move(scene);
  thread_ = std::thread([this] { run(); });
}

RenderWorker::~RenderWorker() {
  {
    std::lock_guard lock(m_);
    quit_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

Settings scaleStill(const Settings& view, double scale) {
  Settings s = view;
  s.width = std::max(1, static_cast<int>(std::lround(view.width * scale)));
  s.height = std::max(1, static_cast<int>(std::lround(view.height * scale)));
  s.camera.panX *= static_cast<double>(s.width) / view.width;
  s.camera.panY *= static_cast<double>(s.height) / view.height;
  s.budgetMs = 0;
  s.level = 0;
  return s;
}

void RenderWorker::requestStill(StillRequest r) {
  {
    std::lock_guard lock(m_);
    stills_.push_back(std::move(r));
    settled_ = false;
  }
  cv_.notify_all();
}

void RenderWorker::submit(RenderJob job) {
  {
    std::lock_guard lock(m_);
    pending_ = std::move(job);
    settled_ = false;
  }
  cv_.notify_all();
}

bool RenderWorker::takeFrame(RenderedFrame& out) {
  std::lock_guard lock(m_);
  if (finished_.seq <= out.seq || finished_.rgba8.empty()) return false;
  // A swap: the caller's previous pixels come back here, and their allocation is reused by
  // the next publish (docs/architecture.md, "Memory that stays flat").
  std::swap(out, finished_);
  finished_.rgba8.clear();
  return true;
}

SceneInfo RenderWorker::scene() const {
  std::lock_guard lock(m_);
  return scene_;
}

bool RenderWorker::waitFor(std::uint64_t id, double seconds) {
  std::unique_lock lock(m_);
  return cv_.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return finishedJob_ >= id; });
}

bool RenderWorker::waitSettled(double seconds) {
  std::unique_lock lock(m_);
  return cv_.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return settled_ && !pending_ && stills_.empty(); });
}

double RenderWorker::nowMs() const {
  return msSince(start_);
}

void RenderWorker::run() {
  RenderJob job;
  bool more = false;  // the last job has more to render (refinement) without a new job
  for (;;) {
    bool fresh = false;
    std::optional<StillRequest> still;
    {
      std::unique_lock lock(m_);
      // Settled: nothing to render, no still image asked for and nothing being prepared in
      // the background (a level or the calibration finishing wakes this loop: the image may
      // improve).
      if (!pending_ && !more && stills_.empty() && !preparing_) {
        settled_ = true;
        cv_.notify_all();
      }
      cv_.wait(lock, [&] { return quit_ || pending_.has_value() || more || !stills_.empty() || prepared_; });
      if (quit_) return;
      prepared_ = false;
      // A new job first, then still images, then more refinement.
      if (pending_) {
        job = std::move(*pending_);
        pending_.reset();
        fresh = true;
      } else if (!stills_.empty()) {
        still = std::move(stills_.front());
        stills_.erase(stills_.begin());
      }
    }
    if (still) {
      renderStill(*still);
      cv_.notify_all();
      continue;
    }
    more = process(job, fresh);
    {
      std::lock_guard lock(m_);
      preparing_ = session_ && session_->background() && !session_->prepared();
      scene_.prepared = session_ && !preparing_;
      scene_.readyLevels = session_ ? session_->readyLevels() : 0;
    }
    // A failed background job (out of memory building a level) ends the preparation: said
    // once, the frames go on from the ready levels, and the worker can settle.
    const std::string failed = session_ ? session_->preparationFailure() : std::string();
    if (!failed.empty() && failed != reportedFailure_) setError("preparing the levels stopped: " + failed);
    reportedFailure_ = failed;
    if (fresh) {
      std::lock_guard lock(m_);
      finishedJob_ = job.id;
    }
    cv_.notify_all();
  }
}

void RenderWorker::renderStill(const StillRequest& r) {
  std::string msg;
  try {
    if (!session_) throw Error("no volume to render");
    if (r.tf && r.tf->points() != tf_.points()) {  // the TF the UI shows, not yet sent
      classifyMs_ += session_->setTransferFunction(*r.tf);
      tf_ = *r.tf;
      lastImage_.reset();  // the shown image is of the old TF: render anew for the next job
    }
    LodFrames frames(*session_);
    auto render = [&](Settings s, Image& img) {
      if (s.mode == RenderMode::Reference) s.mode = RenderMode::Fast;
      renderComposed(frames, s, img);  // view/movie.h
    };
    if (r.movie) {
      msg = writeMovie(r.movieFrames, render, r.path, kMovieFps, r.movie.get());
    } else {
      Image img;
      render(r.settings, img);
      writeImageAtomically(img, r.path, false);
      msg = "saved " + r.path + " (" + std::to_string(img.width) + "x" + std::to_string(img.height) + ")";
    }
  } catch (const std::exception& e) {
    msg = (r.movie ? std::string("movie not written: ") : std::string("image not saved: ")) + e.what();
    if (r.movie) r.movie->finish(msg);
  }
  std::lock_guard lock(m_);
  scene_.stillMessage = msg;
  ++scene_.stillVersion;
}

void RenderWorker::setError(const std::string& e) {
  std::lock_guard lock(m_);
  scene_.error = e;
  ++scene_.errorVersion;
}

void RenderWorker::setStage(const std::string& stage, double fraction) {
  std::lock_guard lock(m_);
  scene_.openStage = stage;
  scene_.openProgress = fraction;
  const std::string phase = stage.substr(0, stage.find(' '));  // "reading FILE" -> "reading"
  if (!phase.empty() && (scene_.openPhases.empty() || scene_.openPhases.back() != phase)) scene_.openPhases.push_back(phase);
}

std::unique_ptr<LodSession> RenderWorker::buildSession(const Volume& vol, const TransferFunction& tf, const Settings& base) {
  // Calibrated at one view's size, with a budget even when there is none now: the user may
  // switch time-critical rendering on later.
  Settings cal = eyeViews(base)[0];
  cal.camera = base.camera;
  if (cal.budgetMs <= 0) cal.budgetMs = kViewerBudgetMs;
  setStage("preparing the grid and level 0's TF structures", -1);  // one step, no fraction inside it
  // Prepared in the background (lod/lod_session.h): the first frame comes once level 0's TF
  // structures exist; each level finished later wakes this thread (frames never wait for one).
  auto wake = [this] {
    {
      std::lock_guard lock(m_);
      prepared_ = true;
    }
    cv_.notify_all();
  };
  // (The progress bar covers the open only: what follows in the background is not waited on.)
  auto session = std::make_unique<LodSession>(vol, tf, cal, LodHierarchy::Progress{}, QualityFront{}, ControllerOptions{},
                                              LodSession::Prepare::Background, wake);
  lastImage_.reset();
  fixedShown_ = false;
  return session;
}

void RenderWorker::cancelOpen(std::uint64_t version) {
  std::lock_guard lock(m_);
  cancelUpTo_ = std::max(cancelUpTo_, version);
}

bool RenderWorker::openCancelled(std::uint64_t version, const std::string& spec) {
  std::lock_guard lock(m_);
  if (cancelUpTo_ < version) return false;
  scene_.cancelMessage = "opening " + spec + " cancelled; the volume shown stays";
  ++scene_.cancelVersion;
  return true;
}

void RenderWorker::openVolume(const std::string& spec, const Settings& base, std::uint64_t version) {
  SceneOptions opt = options_;
  opt.volume = spec;
  opt.tf.clear();  // the new volume's own preset
  opt.window.clear();
  {
    std::lock_guard lock(m_);
    scene_.openPhases.clear();
  }
  try {
    if (openCancelled(version, spec)) return setStage("", 0);
    setStage("reading " + spec, -1);  // the readers report no progress
    Scene scene = loadScene(opt);
    if (openCancelled(version, spec)) return setStage("", 0);  // read to its end, then dropped
    auto session = buildSession(scene.volume, scene.tf, base);  // the old one stays if this throws
    if (openCancelled(version, spec)) return setStage("", 0);
    session_ = std::move(session);
    tf_ = scene.tf;
    std::lock_guard lock(m_);
    describeScene(scene_, spec, scene, session_->hierarchy().grid(0));
    scene_.levels = session_->hierarchy().levelCount();
    scene_.error.clear();
    ++scene_.version;
  } catch (const std::exception& e) {
    setError(e.what());
  }
  setStage("", 0);
}

// Opens what the job asks for and applies its TF; true when the image changed by either.
bool RenderWorker::prepare(const RenderJob& job, const Settings& s) {
  if (firstScene_) {  // the first volume, with the TF the UI shows
    try {
      tf_ = job.tf ? *job.tf : firstScene_->tf;
      session_ = buildSession(firstScene_->volume, tf_, s);
      tfVersion_ = job.tfVersion;
      std::lock_guard lock(m_);
      scene_.levels = session_->hierarchy().levelCount();
    } catch (const std::exception& e) {
      setError(e.what());
    }
    firstScene_.reset();
    setStage("", 0);
    return true;
  }
  bool changed = false;
  if (job.volumeVersion > volumeVersion_) {
    volumeVersion_ = job.volumeVersion;
    const std::uint64_t before = scene().version;
    openVolume(job.volumeSpec, s, job.volumeVersion);
    // The new volume shows with its preset until the UI sends a newer TF.
    if (scene().version != before) {
      tfVersion_ = job.tfVersion;
      changed = true;
    }
  }
  if (session_ && job.tf && job.tfVersion > tfVersion_) {
    tfVersion_ = job.tfVersion;
    if (job.tf->points() != tf_.points()) {  // the UI echoes a new volume's preset back: nothing to redo
      classifyMs_ += session_->setTransferFunction(*job.tf);
      tf_ = *job.tf;
      changed = true;
    }
  }
  return changed;
}

bool RenderWorker::process(const RenderJob& job, bool fresh) {
  Settings s = job.settings;
  if (s.mode == RenderMode::Reference) s.mode = RenderMode::Fast;  // far too slow to be interactive
  try {
    const bool tfOrVolume = fresh && prepare(job, s);
    if (!session_) return false;
    session_->update();  // levels finished in the background since the last frame
    planPrepared_ = session_->prepared();
    const bool changed = tfOrVolume || !lastImage_ || !sameImage(s, *lastImage_);
    lastImage_ = s;
    if (s.budgetMs > 0) {
      fixedShown_ = false;
      // A new job that changes the image, or one the user is still interacting with, is a
      // moving frame; otherwise the controller goes on refining what it showed last.
      return renderTimeCritical(job, s, fresh && (changed || job.interacting)) && !job.interacting;
    }
    renderFixedLevel(job, s, changed);
  } catch (const std::exception& e) {
    setError(e.what());
  }
  return false;
}

// Renders `f` for every view (the view's camera replaces f's) and shows the result.
FrameStats RenderWorker::renderViews(const LodFrame& f, const std::vector<Settings>& views, const Image*& shown,
                                     bool aside) {
  FrameStats sum;
  for (std::size_t e = 0; e < views.size(); ++e) {
    LodFrame v = f;
    v.settings.camera = views[e].camera;
    sum += session_->renderer().render(v, aside ? passEye_[e] : eye_[e], static_cast<int>(e));
  }
  shown = composeViews(views);
  return sum;
}

// The image shown of the views just rendered into eye_: one view, or the stereo pair.
const Image* RenderWorker::composeViews(const std::vector<Settings>& views) {
  if (views.size() != 2) return &eye_[0];
  if (views[0].stereo == StereoMode::Anaglyph) anaglyph(eye_[0], eye_[1], image_);
  else sideBySide(eye_[0], eye_[1], image_);
  return &image_;
}

bool RenderWorker::renderTimeCritical(const RenderJob& job, const Settings& s, bool moving) {
  const std::vector<Settings> views = eyeViews(s);
  const int n = static_cast<int>(views.size());
  // One plan for all views, on the centre camera: stereo renders both eyes alike, each with
  // its share of the budget.
  Settings base = views[0];
  base.camera = s.camera;
  TimeCriticalController& ctl = session_->controller();
  const FrameRequest r = ctl.plan(nowMs(), base, moving);
  if (r.kind == FrameKind::Idle) {
    std::lock_guard lock(m_);
    scene_.idle = true;
    return false;
  }
  const auto t0 = Clock::now();
  const Image* shown = nullptr;
  // A pass cut into row pieces is rendered aside and shown only once complete, so the
  // picture sharpens as a whole instead of a sharp band sweeping down a coarse one.
  const bool piece = r.frame.piece;
  const bool complete = !piece || r.frame.rowEnd >= views[0].height;
  FrameStats sum = renderViews(r.frame, views, shown, piece);
  FrameStats one = sum.share(n);  // what the controller planned each view for
  ctl.report(one);
  sum.predictedMs = one.predictedMs * n;
  sum.ms = msSince(t0);
  if (piece && r.frame.projectBegin == 0 && r.frame.projectEnd > 0) {  // a pass begins
    passMs_ = passPredictedMs_ = 0;
    passPieces_ = 0;
  }
  if (piece) ++passPieces_;
  if (!complete) {
    passMs_ += sum.ms;
    passPredictedMs_ += sum.predictedMs;
    std::lock_guard lock(m_);
    scene_.idle = false;
    scene_.refineProgress = static_cast<double>(r.frame.rowEnd) / views[0].height;
    return true;
  }
  if (piece) {
    for (int e = 0; e < n; ++e) std::swap(eye_[e], passEye_[e]);
    shown = composeViews(views);
    sum.ms += passMs_;  // the whole pass
    sum.predictedMs += passPredictedMs_;
  }
  publish(job, s, sum, r.frame, *shown, r.kind, r.final, r.expectedError, piece ? passPieces_ : 1);
  passMs_ = passPredictedMs_ = 0;
  passPieces_ = 0;
  return true;
}

void RenderWorker::renderFixedLevel(const RenderJob& job, const Settings& s, bool changed) {
  if (!changed && fixedShown_) return;
  session_->controller().invalidate();  // the image changes behind the controller's back
  LodFrame f;
  f.settings = eyeViews(s)[0];
  f.settings.level = std::clamp(s.level, 0, session_->hierarchy().levelCount() - 1);
  const auto t0 = Clock::now();
  // Whole frames of one level: through the renderer interface, one frame per view.
  const std::vector<Settings> views = eyeViews(s);
  LodFrames frames(*session_);
  FrameStats sum;
  for (std::size_t e = 0; e < views.size(); ++e) {
    Settings v = f.settings;
    v.camera = views[e].camera;
    sum += frames.render(v, eye_[e]);
  }
  const Image* shown = composeViews(views);
  sum.ms = msSince(t0);
  fixedShown_ = true;
  publish(job, s, sum, f, *shown, FrameKind::Interactive, f.settings.level == 0);
  std::lock_guard lock(m_);
  scene_.idle = true;  // nothing more to do until something changes
}

void RenderWorker::publish(const RenderJob& job, const Settings& s, FrameStats stats, const LodFrame& f,
                           const Image& img, FrameKind kind, bool final, double expectedError, int pieces) {
  stats.classifyMs += classifyMs_;
  classifyMs_ = 0;
  RenderedFrame frame;
  frame.seq = ++seq_;
  frame.jobId = job.id;
  frame.settings = f.settings;  // the level and sampling rendered; the rest as asked
  frame.settings.camera = s.camera;
  frame.settings.width = s.width;
  frame.settings.budgetMs = s.budgetMs;
  frame.stats = stats;
  frame.kind = kind;
  frame.final = final;
  frame.downsample = f.downsample;
  frame.expectedError = expectedError;
  frame.prepared = planPrepared_;
  frame.pieces = pieces;
  frame.width = img.width;
  frame.height = img.height;
  frame.rgba8.swap(spare_);
  toRgba8(img, frame.rgba8);
  if (observer_) observer_(frame);
  {
    std::lock_guard lock(m_);
    std::swap(finished_, frame);
    scene_.idle = false;
    scene_.refineProgress = 0;
  }
  spare_.swap(frame.rgba8);  // the frame not taken, or the pixels the caller gave back
}

}  // namespace tcvol::ui
