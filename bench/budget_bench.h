#pragma once
// The budget benchmark's runs (tcvol bench-budget): a camera path rendered under a frame
// budget by one policy, each frame's time, level and image sampling, and the PSNR against
// the reference where one is given. Measurements, never pass/fail.
#include <functional>
#include <string>
#include <vector>

#include "io/camera_path.h"
#include "lod/time_critical_controller.h"

namespace tcvol {

enum class BudgetPolicy {
  Controller,           // the time-critical controller (levels, steps, image sampling, refinement)
  FixedLevel,           // one level for the whole path: the best the calibrated model fits at frame 0
  ImageSampleDistance,  // VTK-like: level 0, image sample distance *= sqrt(last ms / budget), in [1, 10]
};
const char* budgetPolicyName(BudgetPolicy p);

struct BudgetFrame {
  double ms = 0, predictedMs = 0;
  int level = 0;
  double downsample = 1;
  double psnr = -1;  // -1: no reference for this frame
};

struct BudgetRun {
  BudgetPolicy policy = BudgetPolicy::Controller;
  double budgetMs = 0;
  std::vector<BudgetFrame> frames;
  // Idle refinement at the last view (controller only; -1 when not measured or not reached).
  double refineToFinalMs = -1;  // rendering time until the full-quality frame is shown
  double refineTo50dBMs = -1;   // ... until the shown image is within 50 dB of that frame
  int refineFrames = 0;
  double finalPsnr = -1;        // the full-quality frame against the reference

  double withinFraction(double factor = 1.1) const;  // frames with ms <= factor * budget
  double medianMs() const;
  double percentileMs(double p) const;  // nearest rank, p in [0, 100]
  double meanLevel() const;
  double meanDownsample() const;
  double meanPsnr() const;  // over frames with a reference (PSNR capped at 99); -1 if none
  int psnrFrames() const;
  std::string levelHistogram() const;  // "level:count ..." in level order
};

// The reference of path frame i, or nullptr when that frame has none.
using ReferenceLookup = std::function<const Image*(int frame)>;

// Renders `path` under `policy` at base (size, threads, shading; base.budgetMs the budget).
// The controller and the fixed level are calibrated at the first frame first. For the
// controller, then refines at the last view (moving = false) until the full-quality frame or
// `refineCapMs` of rendering, comparing the shown image with that frame (rendered directly)
// and, if given, `lastReference`.
BudgetRun runBudgetPath(LodRenderer& r, const CameraPath& path, const Settings& base, BudgetPolicy policy,
                        const ReferenceLookup& refs, const Image* lastReference, double refineCapMs = 60000);

}  // namespace tcvol
