#pragma once
// The viewer's render thread. The UI hands it a job (a Settings snapshot, the TF, the
// volume to show) whenever something changed and never waits for it; the worker renders
// into its own float image, converts each finished frame to RGBA8 and publishes it; the UI
// uploads only finished frames.
//
// Each opened volume gets a LodSession (hierarchy, renderers, time-critical controller),
// built on this thread, so a slow or bad file never blocks the event loop: a bad file
// leaves an error message and the previous volume and session. With a budget
// (Settings.budgetMs > 0) the controller plans every frame; once the camera (or anything
// that changes the image) stops changing, the worker goes on by itself, refining in
// budget-sized pieces up to the full-quality frame, then idles until the next job. Without
// a budget it renders Settings.level, once per change.
#include <chrono>
#include <condition_variable>
#include <functional>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "view/options.h"
#include "view/scene.h"
#include "lod/lod_session.h"
#include "renderer/clock.h"
#include "renderer/frame_stats.h"
#include "renderer/settings.h"
#include "renderer/transfer_function.h"

namespace tcvol {
struct MovieProgress;
}

namespace tcvol::ui {

struct RenderJob {
  std::uint64_t id = 0;
  Settings settings;  // width/height: the whole image (side-by-side: both eyes)
  std::shared_ptr<const TransferFunction> tf;
  std::uint64_t tfVersion = 0;
  std::string volumeSpec;  // opened when volumeVersion is new
  std::uint64_t volumeVersion = 0;
  // The user holds a control that moves the view (a drag in the view or on a panel
  // widget, a camera path playing): the camera counts as moving and nothing is refined.
  bool interacting = false;
};

struct RenderedFrame {
  std::uint64_t seq = 0;    // the worker's frame counter (refinement frames have no job of their own)
  std::uint64_t jobId = 0;  // the job it belongs to
  Settings settings;        // as rendered: the controller's level, step, image region (budgetMs: the job's)
  FrameStats stats;         // stereo: both eyes together
  FrameKind kind = FrameKind::Interactive;
  bool final = false;       // the image is the full-quality frame
  double downsample = 1;    // image sample distance of the frame
  double expectedError = -1;  // the controller's, in its front's units (RMSE once calibrated); -1: none
  // Planned with every level ready and the calibration adopted (LodSession::prepared()): the
  // controller's choice is then the one the final cost model makes.
  bool prepared = false;
  int pieces = 1;  // renders it took: a refinement pass cut into row pieces is shown whole, once done
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba8;  // round(255 clamp(C)) like writePng, alpha 255
};

// An image of the view alone, rendered offscreen at full quality (level 0, no budget) at any
// size and written as PNG; the shown frame and the refinement are left as they were.
struct StillRequest {
  Settings settings;  // the view (stereo included) at the size wanted: scaleStill() of the shown one
  std::shared_ptr<const TransferFunction> tf;  // what the UI shows (the worker's own if null)
  std::string path;
  // A movie instead of one image (view/movie.h): these frames to `path` (a new folder or an
  // MP4), the progress shared with the UI, which may cancel it between frames.
  std::vector<Settings> movieFrames;
  std::shared_ptr<MovieProgress> movie;
};
// The view's settings at `scale` times its size: the same picture (zoom is relative to the
// image size; pan is in pixels, so it scales too).
Settings scaleStill(const Settings& view, double scale);

// The volume currently shown, the outcome of the last open request, and what the worker
// is doing.
struct SceneInfo {
  std::uint64_t version = 0;  // bumped when a volume was opened
  std::string spec;
  int nx = 0, ny = 0, nz = 0;
  double windowLo = 0, windowHi = 1;  // the raw values the TF's 0 and 1 stand for
  Placement placement;                // where the file puts it in patient space
  glm::dvec3 halfExtent{0.5};         // world (mm) half box of the voxel centres
  int levels = 1;                 // of its hierarchy (1 until it is built)
  std::vector<double> histogram;  // 128 bins of v
  TransferFunction defaultTf;     // the opened volume's preset
  std::string defaultTfName;
  std::uint64_t errorVersion = 0;  // bumped with each failed open or render
  std::string error;
  // Opening, in phases (docs/viewer.md, "Data"): the stage ("" when nothing is being opened)
  // and its fraction; -1 where the phase reports none (reading a file: the readers do not
  // say how far they are). openPhases: the phases of the last open so far, in order
  // ("reading", "preparing"); the levels are built after it, in the background:
  // readyLevels of levels are ready for the current TF.
  std::string openStage;
  double openProgress = 0;
  std::vector<std::string> openPhases;
  int readyLevels = 0;
  // Bumped with each open cancelled (cancelOpen): the volume shown stayed; the message says so.
  std::uint64_t cancelVersion = 0;
  std::string cancelMessage;
  bool idle = false;  // the full-quality image (or the fixed level) is shown: nothing to do
  // The session's background preparation is done: every level and its TF structures are
  // ready and the calibration adopted (lod/lod_session.h prepared()).
  bool prepared = false;
  // A refinement pass in row pieces under way (shown once complete): the share of its rows
  // done; 0 when none is.
  double refineProgress = 0;
  // The outcome of the last still image: "saved PATH (WxH)" or the error.
  std::uint64_t stillVersion = 0;
  std::string stillMessage;
};

class RenderWorker {
 public:
  // `scene`: the first volume; its session is built on the worker thread with the first job.
  RenderWorker(Scene scene, SceneOptions options);
  ~RenderWorker();
  RenderWorker(const RenderWorker&) = delete;
  RenderWorker& operator=(const RenderWorker&) = delete;

  // Called on the worker thread with every frame it publishes (before the UI can take it):
  // tests see every frame, a movie writer every finished one. Set before the first submit.
  void setFrameObserver(std::function<void(const RenderedFrame&)> f) { observer_ = std::move(f); }

  void submit(RenderJob job);  // replaces a job not yet started
  void requestStill(StillRequest r);  // rendered between jobs, in order
  // Cancels the open of every volumeVersion up to `version` (RenderJob), sent or not: the
  // worker checks between phases (a file being read is read to its end, then dropped) and
  // keeps the volume, session and image it had.
  void cancelOpen(std::uint64_t version);
  // Moves out the newest finished frame if it is newer than `out`.
  bool takeFrame(RenderedFrame& out);
  SceneInfo scene() const;
  // Waits until job `id` (or a later one) is finished; false on timeout.
  bool waitFor(std::uint64_t id, double seconds);
  // Waits until the worker has nothing left to do for the jobs it was given (refinement
  // done, or the job is an interaction); false on timeout.
  bool waitSettled(double seconds);

 private:
  void run();
  // One step for `job`: fresh = the job was just taken (else: go on refining it).
  // Returns whether another step would render more without a new job.
  bool process(const RenderJob& job, bool fresh);
  bool prepare(const RenderJob& job, const Settings& s);
  void openVolume(const std::string& spec, const Settings& base, std::uint64_t version);
  bool openCancelled(std::uint64_t version, const std::string& spec);  // and says so
  std::unique_ptr<LodSession> buildSession(const Volume& vol, const TransferFunction& tf, const Settings& base);
  bool renderTimeCritical(const RenderJob& job, const Settings& s, bool moving);
  void renderFixedLevel(const RenderJob& job, const Settings& s, bool changed);
  // aside: into passEye_ (the pieces of a pass not shown yet), else into eye_.
  FrameStats renderViews(const LodFrame& f, const std::vector<Settings>& views, const Image*& shown, bool aside = false);
  const Image* composeViews(const std::vector<Settings>& views);
  void publish(const RenderJob& job, const Settings& s, FrameStats stats, const LodFrame& f, const Image& img,
               FrameKind kind, bool final, double expectedError = -1, int pieces = 1);
  void renderStill(const StillRequest& r);
  void setError(const std::string& e);
  void setStage(const std::string& stage, double fraction);
  double nowMs() const;

  SceneOptions options_;
  std::function<void(const RenderedFrame&)> observer_;
  // Owned by the worker thread once it runs.
  std::optional<Scene> firstScene_;  // until the first job builds its session
  std::unique_ptr<LodSession> session_;
  TransferFunction tf_;     // the session's
  double classifyMs_ = 0;   // of a TF change, reported with the next frame
  std::uint64_t tfVersion_ = 0, volumeVersion_ = 0;
  std::optional<Settings> lastImage_;  // the previous job's settings (sameImage)
  bool fixedShown_ = false;  // the fixed-level image of lastImage_ is shown
  Image image_, eye_[2];
  Image passEye_[2];   // a refinement pass in row pieces, shown when its last piece is done
  double passMs_ = 0, passPredictedMs_ = 0;  // of the pieces of that pass so far
  int passPieces_ = 0;
  std::uint64_t seq_ = 0;
  std::vector<std::uint8_t> spare_;  // pixels for the next published frame (their allocation)
  Clock::time_point start_ = Clock::now();

  mutable std::mutex m_;
  std::condition_variable cv_;
  std::optional<RenderJob> pending_;
  std::vector<StillRequest> stills_;
  RenderedFrame finished_;
  std::uint64_t finishedJob_ = 0;
  bool settled_ = false;
  bool planPrepared_ = false;  // the session was prepared when the current frame was planned
  bool prepared_ = false;   // the session's background preparation finished a job
  bool preparing_ = false;  // ... and has more to do
  std::string reportedFailure_;  // the preparation failure last shown (worker thread only)
  SceneInfo scene_;
  bool quit_ = false;
  std::uint64_t cancelUpTo_ = 0;  // cancelOpen
  std::thread thread_;
};

// The change signal (docs/architecture.md): the viewer sends a job whenever it is not the
// same request as the last one sent, i.e. any field of Settings (Settings::operator==), the
// TF's or the volume's version or the interaction state differs.
bool sameRequest(const RenderJob& a, const RenderJob& b);
// The worker renders anew for a job unless its image is the previous job's: every field
// but the budget equal, and the fixed level too when there is no budget (with one, the
// controller picks the level).
bool sameImage(const Settings& a, const Settings& b);

// The views a frame renders: one, or the two eyes of a stereo mode (azimuth -+ e/2;
// side-by-side: each half the width), each with budgetMs shared out.
std::vector<Settings> eyeViews(const Settings& s);

}  // namespace tcvol::ui
