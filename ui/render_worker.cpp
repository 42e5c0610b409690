#include "ui/render_worker.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "app/histogram.h"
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
  info.histogram = valueHistogram(grid.v, kHistogramBins);
  info.defaultTf = scene.tf;
  info.defaultTfName = scene.tfSpec;
}

}  // namespace

RenderWorker::RenderWorker(Scene scene, SceneOptions options) : options_(std::move(options)) {
  auto grid = std::make_shared<Grid>(normalisedGrid(scene.volume));
  halfExtent_ = scene.volume.halfExtent();
  describeScene(scene_, scene.volumeSpec, scene, *grid);
  scene_.version = 1;
  renderer_ = std::make_unique<FastRenderer>(grid);
  renderer_->setTransferFunction(scene.tf);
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

void RenderWorker::submit(RenderJob job) {
  {
    std::lock_guard lock(m_);
    pending_ = std::move(job);
  }
  cv_.notify_all();
}

bool RenderWorker::takeFrame(RenderedFrame& out) {
  std::lock_guard lock(m_);
  if (finishedId_ == 0 || finished_.id <= out.id || finished_.rgba8.empty()) return false;
  out = std::move(finished_);
  finished_.rgba8.clear();
  return true;
}

SceneInfo RenderWorker::scene() const {
  std::lock_guard lock(m_);
  return scene_;
}

bool RenderWorker::waitFor(std::uint64_t id, double seconds) {
  std::unique_lock lock(m_);
  return cv_.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return finishedId_ >= id; });
}

void RenderWorker::setController(Controller c) {
  std::lock_guard lock(m_);
  controller_ = std::move(c);
}

void RenderWorker::run() {
  for (;;) {
    RenderJob job;
    {
      std::unique_lock lock(m_);
      cv_.wait(lock, [&] { return quit_ || pending_.has_value(); });
      if (quit_) return;
      job = std::move(*pending_);
      pending_.reset();
    }
    process(job);
  }
}

void RenderWorker::openVolume(const std::string& spec) {
  SceneOptions opt = options_;
  opt.volume = spec;
  opt.tf.clear();  // the new volume's own preset
  opt.window.clear();
  try {
    Scene scene = loadScene(opt);
    auto grid = std::make_shared<Grid>(normalisedGrid(scene.volume));
    auto renderer = std::make_unique<FastRenderer>(grid);
    renderer->setTransferFunction(scene.tf);
    renderer_ = std::move(renderer);
    halfExtent_ = scene.volume.halfExtent();
    last_.reset();
    std::lock_guard lock(m_);
    describeScene(scene_, spec, scene, *grid);
    scene_.error.clear();
    ++scene_.version;
  } catch (const std::exception& e) {
    std::lock_guard lock(m_);
    scene_.error = e.what();
    ++scene_.errorVersion;
  }
}

void RenderWorker::process(RenderJob& job) {
  if (job.volumeVersion > volumeVersion_) {
    volumeVersion_ = job.volumeVersion;
    const std::uint64_t before = scene().version;
    openVolume(job.volumeSpec);
    // The new volume shows with its preset until the UI sends a newer TF.
    if (scene().version != before) tfVersion_ = job.tfVersion;
  }
  FrameStats stats;
  double classifyMs = 0;
  if (job.tf && job.tfVersion > tfVersion_) {
    classifyMs = renderer_->setTransferFunction(*job.tf);
    tfVersion_ = job.tfVersion;
  }
  Controller controller;
  {
    std::lock_guard lock(m_);
    controller = controller_;
  }
  Settings s = controller ? controller(job.settings, last_ ? &*last_ : nullptr) : job.settings;
  if (s.mode == RenderMode::Reference) s.mode = RenderMode::Fast;  // far too slow to be interactive
  try {
    const auto t0 = std::chrono::steady_clock::now();
    if (s.level > 0) throw Error("level > 0 needs the level-of-detail hierarchy, not built in this version");
    if (s.stereo == StereoMode::Off) {
      Camera cam = Camera::make(s.camera, halfExtent_, s.width, s.height);
      stats = renderer_->render(s, cam, image_);
    } else {
      Settings eye = s;
      if (s.stereo == StereoMode::SideBySide) eye.width = std::max(1, s.width / 2);
      for (int e = 0; e < 2; ++e) {
        eye.camera.azimuth = s.camera.azimuth + (e == 0 ? -0.5 : 0.5) * s.eyeSeparation;
        Camera cam = Camera::make(eye.camera, halfExtent_, eye.width, eye.height);
        FrameStats st = renderer_->render(eye, cam, eye_[e]);
        stats.samples += st.samples;
        stats.viablePixels += st.viablePixels;
        stats.castPixels += st.castPixels;
        stats.projectionMs += st.projectionMs;
        stats.traversalMs += st.traversalMs;
        stats.predictedMs += st.predictedMs;
        stats.level = st.level;
      }
      image_ = s.stereo == StereoMode::Anaglyph ? anaglyph(eye_[0], eye_[1]) : sideBySide(eye_[0], eye_[1]);
    }
    stats.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    stats.classifyMs += classifyMs;
    stats.boundaryCells = renderer_->boundaryCells().cellCount;
    last_ = stats;
    RenderedFrame frame;
    frame.id = job.id;
    frame.settings = s;
    frame.stats = stats;
    frame.width = image_.width;
    frame.height = image_.height;
    toRgba8(image_, frame.rgba8);
    std::lock_guard lock(m_);
    finished_ = std::move(frame);
    finishedId_ = job.id;
  } catch (const std::exception& e) {
    std::lock_guard lock(m_);
    scene_.error = e.what();
    ++scene_.errorVersion;
    finishedId_ = job.id;  // nothing new to show, but the job is done
  }
  cv_.notify_all();
}

}  // namespace tcvol::ui
