#pragma once
// The viewer's render thread. The UI hands it a job (a Settings snapshot, the TF, the
// volume to show) once per frame and never waits for it; the worker renders into its own
// float image, converts the finished frame to RGBA8 and publishes it; the UI uploads only
// finished frames. Opening a volume also happens here, so a slow or bad file never blocks
// the event loop: a bad file leaves an error message and the previous volume.
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/options.h"
#include "app/scene.h"
#include "renderer/fast_renderer.h"
#include "renderer/frame_stats.h"
#include "renderer/settings.h"
#include "renderer/transfer_function.h"

namespace tcvol::ui {

struct RenderJob {
  std::uint64_t id = 0;
  Settings settings;  // width/height: the whole image (side-by-side: both eyes)
  std::shared_ptr<const TransferFunction> tf;
  std::uint64_t tfVersion = 0;
  std::string volumeSpec;  // opened when volumeVersion is new
  std::uint64_t volumeVersion = 0;
};

struct RenderedFrame {
  std::uint64_t id = 0;
  Settings settings;  // as rendered (after the controller)
  FrameStats stats;
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba8;  // round(255 clamp(C)) like writePng, alpha 255
};

// The volume currently shown, and the outcome of the last open request.
struct SceneInfo {
  std::uint64_t version = 0;  // bumped when a volume was opened
  std::string spec;
  int nx = 0, ny = 0, nz = 0;
  std::vector<double> histogram;  // 128 bins of v
  TransferFunction defaultTf;     // the opened volume's preset
  std::string defaultTfName;
  std::uint64_t errorVersion = 0;  // bumped with each failed open or render
  std::string error;
};

class RenderWorker {
 public:
  // Hook for the time-critical controller: the settings to render with, from the ones the
  // user asked for and the last frame's statistics (nullptr before the first frame).
  using Controller = std::function<Settings(const Settings& requested, const FrameStats* last)>;

  RenderWorker(Scene scene, SceneOptions options);
  ~RenderWorker();
  RenderWorker(const RenderWorker&) = delete;
  RenderWorker& operator=(const RenderWorker&) = delete;

  void submit(RenderJob job);  // replaces a job not yet started
  // Moves out the newest finished frame if it is newer than `out`.
  bool takeFrame(RenderedFrame& out);
  SceneInfo scene() const;
  // Waits until job `id` (or a later one) is finished; false on timeout.
  bool waitFor(std::uint64_t id, double seconds);
  void setController(Controller c);

 private:
  void run();
  void process(RenderJob& job);
  void openVolume(const std::string& spec);

  SceneOptions options_;
  // Owned by the worker thread once it runs.
  std::unique_ptr<FastRenderer> renderer_;
  glm::dvec3 halfExtent_{1, 1, 1};
  std::uint64_t tfVersion_ = 0, volumeVersion_ = 0;
  Image image_, eye_[2];
  std::optional<FrameStats> last_;

  mutable std::mutex m_;
  std::condition_variable cv_;
  std::optional<RenderJob> pending_;
  RenderedFrame finished_;
  std::uint64_t finishedId_ = 0;
  SceneInfo scene_;
  Controller controller_;
  bool quit_ = false;
  std::thread thread_;
};

}  // namespace tcvol::ui
