#pragma once
// The time-critical controller (docs/lod.md): each frame it chooses the level and sampling
// settings with the lowest expected error whose predicted time fits the budget, from a
// speed-against-error front and a cost model fitted to every frame it is told about. When
// the camera stops it refines progressively, in pieces that fit the budget, up to the
// full-quality frame, then idles; any motion cancels refinement at once.
//
// The viewer's loop, once per displayed frame:
//   FrameRequest r = controller.plan(nowMs, settings, moving);
//   if (r.kind != FrameKind::Idle) { FrameStats st = lod.render(r.frame, image); controller.report(st); }
// `image` persists between frames: refinement pieces overwrite only their rows.
#include <functional>
#include <vector>

#include "lod/cost_model.h"
#include "lod/lod_renderer.h"
#include "lod/quality_front.h"

namespace tcvol {

struct ControllerOptions {
  double safety = 0.9;      // aim at safety * budget / (1 + errorGain * model error) ...
  double errorGain = 1.5;   // ... so that a noisy cost model leaves more headroom
  double upMargin = 0.85;   // a better candidate must fit in upMargin * target ...
  int upFrames = 3;         // ... for this many frames in a row before it is taken (hysteresis)
  double passGrowth = 4;    // refinement: a pass may cost up to this times the previous one ...
  double passGain = 0.85;   // ... and must have at most this times its expected error
  int maxPieces = 64;       // refinement: about the most pieces one pass is cut into
  bool refine = true;
  CostModelOptions cost;
};

enum class FrameKind { Interactive, Refine, Idle };
const char* frameKindName(FrameKind k);

struct FrameRequest {
  FrameKind kind = FrameKind::Interactive;
  LodFrame frame;            // what to render (nothing for Idle)
  double predictedMs = 0;
  double expectedError = 0;  // of the candidate (the front's units)
  bool final = false;        // once rendered, the image is the full-quality frame
};

class TimeCriticalController {
 public:
  // An empty front means QualityFront::defaultFront(levels).
  explicit TimeCriticalController(std::vector<LevelInfo> levels, QualityFront front = {}, ControllerOptions opt = {});

  // New boundary-cell counts (after a TF change) or readiness; restarts refinement.
  void setLevels(std::vector<LevelInfo> levels);
  // setLevels when a level's readiness or boundary-cell count differs from the controller's
  // (a level finished in the background): returns whether it did. Only ready levels
  // (LevelInfo::ready) are ever planned; with none ready, plan() returns Idle.
  bool updateReadiness(const std::vector<LevelInfo>& levels);
  // A cost model and measured errors from a calibration run elsewhere (the background
  // preparation calibrates a controller of its own): they replace this one's.
  void adoptCalibration(const CostModel& model, const MeasuredErrors& errors);
  // The image must be redone (TF or settings changed outside plan's view): restarts refinement.
  void invalidate() { invalid_ = true; }

  // Renders a spread of settings (each twice, the second one timed) through `render` and
  // fits the cost model to them; the fit becomes the model's prior. If `render` fills the
  // images, their RMSE against the full-quality frame becomes the front's measured errors.
  void calibrate(const Settings& base, const std::function<FrameStats(const LodFrame&, Image&)>& render);

  // The next frame for `base` (camera, size, threads, shading, budgetMs; its level, step and
  // ERT are the controller's to choose). base.budgetMs <= 0: the full-quality frame.
  FrameRequest plan(double nowMs, const Settings& base, bool moving);
  // The stats of the frame plan() last asked for (FrameStats.predictedMs is filled in).
  void report(FrameStats& st);

  // A frame of `c` at `base` rendered without plan() (the ranks' agreed plan,
  // docs/parallel-ranks.md): its stats (samples, boundary cells, ms) refit the cost model and
  // the sampling densities as report() does for a planned frame; st.predictedMs is filled in.
  void observe(const Candidate& c, const Settings& base, FrameStats& st);

  const CostModel& costModel() const { return model_; }
  const QualityFront& front() const { return front_; }
  const std::vector<LevelInfo>& levels() const { return levels_; }
  bool refining() const { return refining_; }
  bool idle() const { return shownFinal_ && !lastMoving_; }
  // When the current still period began (plan's clock), and the level now shown.
  double stillSinceMs() const { return stillSince_; }
  int shownLevel() const { return shown_.level; }
  // Predicted ms of `c` for `base` now (full frame).
  double predict(const Candidate& c, const Settings& base) const;

 private:
  CostFeatures features(const Candidate& c, const Settings& base, int rows) const;
  bool ready(int level) const;
  bool offered(const Candidate& c) const;  // its level is ready and it shows something
  double pixelVoxels(const Settings& base) const;
  Candidate finalCandidate(const Settings& base) const;
  double target(const Settings& base) const;
  bool viewChanged(const Settings& a, const Settings& b) const;
  FrameRequest interactive(const Settings& base);
  FrameRequest refinement(const Settings& base);
  struct Piece {
    double p0 = 0, p1 = 0;
    int y0 = 0, y1 = 0;
  };
  FrameRequest request(const Candidate& c, const Settings& base, FrameKind kind, const Piece* piece);

  std::vector<LevelInfo> levels_;
  QualityFront front_;
  ControllerOptions opt_;
  CostModel model_;
  bool calibrated_ = false;  // calibrate() or adoptCalibration() ran
  double rankedPixelVoxels_ = -1;

  // Sampled world length per pixel (samples * world step / pixels), and per-level factors.
  double density_ = -1;
  std::vector<double> levelDensity_;

  Settings last_;
  bool hasLast_ = false, invalid_ = false, lastMoving_ = true;
  Candidate current_;  // interactive choice
  bool hasCurrent_ = false;
  int upCount_ = 0;

  // What the image now shows, and the refinement in progress.
  Candidate shown_;
  bool shownFinal_ = false;
  bool refining_ = false, passActive_ = false;
  Candidate pass_;
  bool passFinal_ = false;
  double projected_ = 0;  // of the pass in pieces
  int nextRow_ = 0;
  double stillSince_ = -1;

  // The request report() will match.
  struct Pending {
    bool valid = false;
    CostFeatures f;
    double predicted = 0, worldStep = 1;
    bool partial = false;
    int level = 0;
  } pending_;
};

}  // namespace tcvol
