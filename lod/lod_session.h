#pragma once
// What time-critical rendering of one scene needs, put together: the hierarchy (built from
// the volume with Settings.lodScale), the renderer of every level, and the controller,
// calibrated at load. Used by `tcvol render --budget / --level` and `tcvol bench-budget`;
// the viewer may use it or the parts.
#include <memory>
#include <vector>

#include "lod/time_critical_controller.h"

namespace tcvol {

class LodSession {
 public:
  // Builds the hierarchy (progress reported), sets the TF on every level and calibrates the
  // controller's cost model at `base` (its camera, size, threads, shading).
  LodSession(const Volume& vol, const TransferFunction& tf, const Settings& base, const LodHierarchy::Progress& progress = {},
             QualityFront front = {}, ControllerOptions opt = {});

  LodRenderer& renderer() { return *renderer_; }
  TimeCriticalController& controller() { return *controller_; }
  const LodHierarchy& hierarchy() const { return *lod_; }
  double buildMs() const { return buildMs_; }
  double calibrateMs() const { return calibrateMs_; }

  // A new TF: rebuilds every level's boundary cells and tells the controller. Returns ms.
  double setTransferFunction(const TransferFunction& tf);

  struct Frame {
    FrameRequest request;
    FrameStats stats;  // all zero for an Idle request (nothing rendered)
  };
  // One displayed frame: plan, render into `image` (kept between frames), report.
  Frame frame(double nowMs, const Settings& s, bool moving, Image& image);

 private:
  std::shared_ptr<LodHierarchy> lod_;
  std::unique_ptr<LodRenderer> renderer_;
  std::unique_ptr<TimeCriticalController> controller_;
  double buildMs_ = 0, calibrateMs_ = 0;
};

}  // namespace tcvol
