#pragma once
// What time-critical rendering of one scene needs, put together: the hierarchy (built from
// the volume with Settings.lodScale), the renderer of every level, and the controller,
// calibrated. Used by `tcvol render --budget / --level`, `tcvol bench-budget` and the viewer.
//
// Two ways to prepare (docs/lod.md, "Preparation"):
// - Prepare::Before: every level, its TF structures and the calibration are built in the
//   constructor; setTransferFunction rebuilds every level's structures before it returns
//   (deterministic: the tests and tools that want everything at once).
// - Prepare::Background: the constructor returns once one level is ready (level 0's TF
//   structures; its grid is the volume's); the other levels, their structures and the
//   calibration are built on a worker thread (lod/preparation.h) while frames come from the
//   levels already ready: the controller offers only those. setTransferFunction only hands
//   the TF to the worker, which prepares the built levels coarse to fine (the coarsest within
//   a millisecond); until one is ready, frame() plans nothing (Idle). update(), called before
//   each plan, installs what the worker finished; frame() calls it.
#include <memory>
#include <string>
#include <vector>

#include "lod/preparation.h"
#include "lod/time_critical_controller.h"
#include "renderer/clock.h"

namespace tcvol {

class LodSession {
 public:
  enum class Prepare { Before, Background };
  // Builds the hierarchy (progress reported), sets the TF on every level and calibrates the
  // controller's cost model at `base` (its camera, size, threads, shading) when base.budgetMs
  // > 0, now or in the background.
  LodSession(const Volume& vol, const TransferFunction& tf, const Settings& base, const LodHierarchy::Progress& progress = {},
             QualityFront front = {}, ControllerOptions opt = {}, Prepare prepare = Prepare::Before,
             std::function<void()> onProgress = {});
  // Prepare::Before from levels built already (a rank's part, LodHierarchy::forPart): sets the
  // TF on every level and calibrates at `base` when base.budgetMs > 0.
  LodSession(const Volume& vol, std::shared_ptr<LodHierarchy> lod, const TransferFunction& tf, const Settings& base,
             QualityFront front = {}, ControllerOptions opt = {});
  ~LodSession();

  LodRenderer& renderer() { return *renderer_; }
  const LodRenderer& renderer() const { return *renderer_; }
  // The volume the levels came from (a copy that shares its bytes).
  const Volume& volume() const { return volume_; }
  TimeCriticalController& controller() { return *controller_; }
  const LodHierarchy& hierarchy() const { return *lod_; }
  double buildMs() const { return buildMs_; }
  double calibrateMs() const { return calibrateMs_; }
  bool background() const { return prep_ != nullptr; }

  // A new TF. Before: rebuilds every level's structures, returns the ms. Background: no level
  // is ready for it until the worker delivers (coarsest first); returns 0 (nothing built here).
  double setTransferFunction(const TransferFunction& tf);

  // Background: installs the levels the worker finished, and its calibration once done, and
  // tells the controller; returns whether anything changed. Before: nothing to do (false).
  bool update();
  // Waits until the level is ready (installed); `render` at a fixed level uses this.
  void waitReady(int level);
  // Waits until every level is ready and calibrated (tests, tools).
  void waitAll();
  // Levels ready for the current TF, and whether every level is.
  int readyLevels() const;
  bool allReady() const { return readyLevels() == lod_->levelCount(); }
  // Every level ready and installed, and the calibration (if any) adopted, or the background
  // preparation failed: nothing left that it will do.
  bool prepared() const;
  // Why the background preparation stopped ("" while it did not: lod/preparation.h); the
  // frames go on from the levels that are ready.
  std::string preparationFailure() const { return prep_ ? prep_->failure() : std::string(); }

  struct Frame {
    FrameRequest request;
    FrameStats stats;  // all zero for an Idle request (nothing rendered)
  };
  // One displayed frame: update, plan, render into `image` (kept between frames), report.
  Frame frame(double nowMs, const Settings& s, bool moving, Image& image);

 private:
  void prepareBefore(const TransferFunction& tf, const Settings& base, Clock::time_point t0);
  bool calibrateInBackground(const Settings& base, const Preparation& prep);

  Volume volume_;
  std::shared_ptr<LodHierarchy> lod_;
  std::unique_ptr<LodRenderer> renderer_;
  std::unique_ptr<TimeCriticalController> controller_;
  QualityFront front_;
  ControllerOptions opt_;
  double buildMs_ = 0, calibrateMs_ = 0;
  // Background preparation: the worker, and the calibration it hands over.
  std::unique_ptr<Preparation> prep_;
  mutable std::mutex calMutex_;
  bool calibrationWanted_ = false, calibrated_ = false, calibrationTaken_ = false;
  CostModel calModel_;
  MeasuredErrors calErrors_;
};

}  // namespace tcvol
