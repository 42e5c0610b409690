#include "lod/time_critical_controller.h"

#include <algorithm>
#include <cmath>

#include "renderer/error.h"
#include "renderer/metrics.h"

namespace tcvol {

const char* frameKindName(FrameKind k) {
  switch (k) {
    case FrameKind::Interactive: return "interactive";
    case FrameKind::Refine: return "refine";
    case FrameKind::Idle: return "idle";
  }
  return "?";
}

TimeCriticalController::TimeCriticalController(std::vector<LevelInfo> levels, QualityFront front, ControllerOptions opt)
    : levels_(std::move(levels)), front_(std::move(front)), opt_(opt), model_(opt.cost) {
  if (levels_.empty()) throw Error("the controller needs at least one level");
  if (front_.candidates.empty()) front_ = QualityFront::defaultFront(levels_);
  for (const auto& c : front_.candidates)
    if (c.level < 0 || c.level >= static_cast<int>(levels_.size()))
      throw Error("front candidate at level " + std::to_string(c.level) + " but the hierarchy has " +
                  std::to_string(levels_.size()) + " levels");
  levelDensity_.assign(levels_.size(), 1.0);
}

void TimeCriticalController::setLevels(std::vector<LevelInfo> levels) {
  if (levels.size() != levels_.size()) throw Error("setLevels: the level count changed");
  levels_ = std::move(levels);
  invalid_ = true;
  rankedPixelVoxels_ = -1;  // the level contents changed: rank again
}

bool TimeCriticalController::updateReadiness(const std::vector<LevelInfo>& levels) {
  if (levels.size() != levels_.size()) throw Error("updateReadiness: the level count changed");
  bool changed = false, onlyNewlyReady = true;
  for (std::size_t l = 0; l < levels.size(); ++l) {
    changed = changed || levels[l].ready != levels_[l].ready || levels[l].boundaryCells != levels_[l].boundaryCells;
    // A level that was ready and is no longer (or has other structures: a new TF) changes
    // what is shown; a level that only became ready adds a choice.
    if (levels_[l].ready && (!levels[l].ready || levels[l].boundaryCells != levels_[l].boundaryCells)) onlyNewlyReady = false;
  }
  if (!changed) return false;
  if (!onlyNewlyReady) {
    setLevels(levels);  // the image shown may be of structures that are gone: render anew
    return true;
  }
  // A new choice changes only what the next frame is planned at: the image shown and a
  // refinement in progress stay (a refinement waiting for a finer level takes it at the next
  // plan; docs/lod.md, section 1b).
  levels_ = levels;
  rankedPixelVoxels_ = -1;
  return true;
}

void TimeCriticalController::adoptCalibration(const CostModel& model, const MeasuredErrors& errors) {
  model_ = model;
  calibrated_ = true;
  if (errors.valid) front_.errors = errors;
  rankedPixelVoxels_ = -1;
  // New predictions change what the next frame is planned at, never the image shown or a
  // refinement in progress.
}

bool TimeCriticalController::ready(int level) const {
  return level >= 0 && level < static_cast<int>(levels_.size()) && levels_[static_cast<std::size_t>(level)].ready;
}

bool TimeCriticalController::offered(const Candidate& c) const {
  return ready(c.level) && std::isfinite(c.expectedError);
}

CostFeatures TimeCriticalController::features(const Candidate& c, const Settings& base, int rows) const {
  const LevelInfo& li = levels_[static_cast<std::size_t>(c.level)];
  CostFeatures f;
  if (c.downsample > 1) {
    const double w = std::ceil(base.width / c.downsample - 1e-9), h = std::ceil(base.height / c.downsample - 1e-9);
    f.pixels = w * h;
    f.upscaledPixels = static_cast<double>(base.width) * base.height;
  } else {
    f.pixels = static_cast<double>(base.width) * rows;
  }
  f.cells = static_cast<double>(li.boundaryCells);
  const double worldStep = c.step * li.l0;
  const double rho = (density_ > 0 ? density_ : 0.3 * li.diagonal) * levelDensity_[static_cast<std::size_t>(c.level)];
  f.samples = li.boundaryCells > 0 ? rho * f.pixels / worldStep : 0.0;
  return f;
}

double TimeCriticalController::predict(const Candidate& c, const Settings& base) const {
  return model_.predict(features(c, base, base.height));
}

Candidate TimeCriticalController::finalCandidate(const Settings& base) const {
  Candidate c;
  c.level = 0;
  c.step = base.mode == RenderMode::Reference ? Settings().effectiveStep() : base.effectiveStep();
  c.ert = base.ert;
  c.downsample = 1;
  c.imageRegion = base.imageRegion;
  c.colorThreshold = base.colorThreshold;
  c.expectedError = front_.candidates.empty() ? 0 : std::min(0.0, front_.candidates.front().expectedError);
  for (const auto& f : front_.candidates)
    if (f.sameSettings(c)) c.expectedError = f.expectedError;
  return c;
}

double TimeCriticalController::target(const Settings& base) const {
  return base.budgetMs * opt_.safety / (1 + opt_.errorGain * model_.relativeError());
}

// The view moved or the image at a given level and sampling changed (not the level, the
// budget or the thread count, which the controller plans around).
bool TimeCriticalController::viewChanged(const Settings& a, const Settings& b) const {
  return !sameFields(a, b, kRoleGeometry | kRoleShading);
}

double TimeCriticalController::pixelVoxels(const Settings& base) const {
  const LevelInfo& l0 = levels_[0];
  const double zoom = base.camera.zoom > 0 ? base.camera.zoom : 1;
  return l0.diagonal / (zoom * std::min(base.width, base.height)) / l0.l0Original;
}

void TimeCriticalController::calibrate(const Settings& base,
                                       const std::function<FrameStats(const LodFrame&, Image&)>& render) {
  if (!ready(0)) throw Error("internal: calibration needs level 0 ready");
  // A spread of costs: level 0 and the levels nearest spacing ratios 1.5, 2.5 and 4 (those
  // with cells), each at full, 2.5x and 6x coarser image sampling, and level 0 at twice the
  // step. The first is the full-quality frame, the reference of the measured errors.
  const Candidate fin = finalCandidate(base);
  std::vector<int> lv{0};
  for (double want : {1.5, 2.5, 4.0}) {
    int best = -1;
    for (int l = 1; l < static_cast<int>(levels_.size()); ++l)
      if (levels_[static_cast<std::size_t>(l)].ready && levels_[static_cast<std::size_t>(l)].boundaryCells > 0 &&
          (best < 0 || std::abs(levels_[static_cast<std::size_t>(l)].spacingRatio - want) <
                           std::abs(levels_[static_cast<std::size_t>(best)].spacingRatio - want)))
        best = l;
    if (best > 0 && std::find(lv.begin(), lv.end(), best) == lv.end()) lv.push_back(best);
  }
  std::vector<Candidate> cs;
  for (int l : lv)
    for (double ds : {1.0, 2.5, 6.0}) {
      Candidate c = fin;
      c.level = l;
      c.downsample = ds;
      cs.push_back(c);
    }
  Candidate coarseStep = fin;
  coarseStep.step = 2 * fin.step;
  cs.push_back(coarseStep);
  // Each image is compared with the first as soon as it is rendered: two images alive, not
  // one per candidate (13 full-size float images were 55 MB of ch2better's peak at 512^2).
  Image ref, img;
  auto refValid = [&] { return ref.width == base.width && ref.height == base.height && !ref.rgba.empty(); };
  std::vector<double> rmse(cs.size(), -1);  // -1: no image of the reference's size came back
  for (std::size_t i = 0; i < cs.size(); ++i) {
    LodFrame f = cs[i].apply(base);
    Image& target = i == 0 ? ref : img;
    render(f, target);  // warm-up: first-use allocations and caches
    FrameStats st = render(f, target);
    request(cs[i], base, FrameKind::Interactive, nullptr);
    report(st);
    if (i > 0 && refValid() && img.width == ref.width && img.height == ref.height) rmse[i] = compareImages(img, ref).rmse;
  }
  model_.commitPrior();
  invalid_ = true;
  calibrated_ = true;

  // Measured errors, when the images came back.
  if (!refValid()) return;
  MeasuredErrors e;
  e.valid = true;
  e.defaultStep = fin.step;
  e.stepRatio = 2;
  const double p = pixelVoxels(base);
  e.level.push_back({1.0, 0.0});
  e.image.push_back({p, 0.0});
  for (std::size_t i = 1; i < cs.size(); ++i) {
    if (rmse[i] < 0) continue;
    const Candidate& c = cs[i];
    if (c.level > 0 && c.downsample == 1) e.level.push_back({levels_[static_cast<std::size_t>(c.level)].spacingRatio, rmse[i]});
    else if (c.level == 0 && c.downsample > 1) e.image.push_back({c.downsample * p, rmse[i]});
    else if (c.level == 0 && c.step != fin.step) e.stepError = rmse[i];
  }
  // Sorted, and never less error for a coarser setting (noise in one view).
  for (auto* v : {&e.level, &e.image}) {
    std::sort(v->begin(), v->end());
    for (std::size_t i = 1; i < v->size(); ++i) (*v)[i].second = std::max((*v)[i].second, (*v)[i - 1].second);
  }
  front_.errors = e;
  rankedPixelVoxels_ = -1;
}

FrameRequest TimeCriticalController::request(const Candidate& c, const Settings& base, FrameKind kind, const Piece* piece) {
  FrameRequest r;
  r.kind = kind;
  r.frame = c.apply(base);
  pending_.f = features(c, base, base.height);
  if (piece) {
    r.frame.piece = true;
    r.frame.projectBegin = piece->p0;
    r.frame.projectEnd = piece->p1;
    r.frame.rowBegin = piece->y0;
    r.frame.rowEnd = piece->y1;
    const double rowShare = static_cast<double>(piece->y1 - piece->y0) / base.height;
    pending_.f.pixels *= rowShare;
    pending_.f.samples *= rowShare;
    pending_.f.cells *= piece->p1 - piece->p0;
  }
  pending_.valid = true;
  pending_.predicted = model_.predict(pending_.f);
  pending_.worldStep = c.step * levels_[static_cast<std::size_t>(c.level)].l0;
  pending_.partial = piece != nullptr;
  pending_.level = c.level;
  r.predictedMs = pending_.predicted;
  r.expectedError = c.expectedError;
  return r;
}

FrameRequest TimeCriticalController::plan(double nowMs, const Settings& base, bool moving) {
  if (base.width < 1 || base.height < 1) throw Error("plan: empty image");
  // Rank the front for this view's pixel size (in original voxels).
  const double pv = pixelVoxels(base);
  if (rankedPixelVoxels_ < 0 || std::abs(pv / rankedPixelVoxels_ - 1) > 0.05) {
    front_.rank(levels_, pv);
    rankedPixelVoxels_ = pv;
  }
  // A different per-sample cost: forget the fitted history (the coefficients stay as prior).
  if (hasLast_ && (base.threads != last_.threads || base.shading != last_.shading)) model_.commitPrior();

  const bool changed = moving || !hasLast_ || invalid_ || viewChanged(base, last_);
  last_ = base;
  hasLast_ = true;
  invalid_ = false;

  if (base.budgetMs <= 0) {  // no budget: always the full-quality frame
    lastMoving_ = changed;
    refining_ = passActive_ = false;
    if (!changed && shownFinal_) return FrameRequest{FrameKind::Idle, {}, 0, 0, false};
    Candidate fin = finalCandidate(base);
    FrameRequest r = request(fin, base, FrameKind::Interactive, nullptr);
    r.final = true;
    shown_ = fin;
    shownFinal_ = true;
    return r;
  }
  if (changed) {
    refining_ = passActive_ = false;
    shownFinal_ = false;
    lastMoving_ = true;
    stillSince_ = -1;
    return interactive(base);
  }
  if (stillSince_ < 0) stillSince_ = nowMs;
  lastMoving_ = false;
  if (!opt_.refine || shownFinal_) {
    refining_ = false;
    pending_.valid = false;
    FrameRequest idle;
    idle.kind = FrameKind::Idle;
    return idle;
  }
  return refinement(base);
}

FrameRequest TimeCriticalController::interactive(const Settings& base) {
  const int n = static_cast<int>(front_.candidates.size());
  std::vector<double> pred(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) pred[static_cast<std::size_t>(i)] = predict(front_.candidates[static_cast<std::size_t>(i)], base);
  const double T = target(base);
  int best = -1, cheapest = -1, up = -1, cur = -1;
  for (int i = 0; i < n; ++i) {
    const double p = pred[static_cast<std::size_t>(i)];
    if (!offered(front_.candidates[static_cast<std::size_t>(i)])) continue;  // not ready, or shows nothing
    if (cheapest < 0) cheapest = i;
    if (best < 0 && p <= T) best = i;
    if (up < 0 && p <= T * opt_.upMargin) up = i;
    if (p < pred[static_cast<std::size_t>(cheapest)]) cheapest = i;
    if (hasCurrent_ && cur < 0 && front_.candidates[static_cast<std::size_t>(i)].sameSettings(current_)) cur = i;
  }
  if (cheapest < 0) {  // every ready level empty: any ready one will do
    for (int i = 0; i < n && cheapest < 0; ++i)
      if (ready(front_.candidates[static_cast<std::size_t>(i)].level)) cheapest = i;
    if (cheapest < 0) {  // no level ready: nothing can be rendered (the session prevents this)
      FrameRequest idle;
      idle.kind = FrameKind::Idle;
      pending_.valid = false;
      return idle;
    }
  }
  if (best < 0 && !calibrated_) {
    best = cheapest;  // an uncalibrated model (a few frames fitted) cannot tell costs apart: the cheapest
  } else if (best < 0) {
    // Nothing fits: the best of those about as cheap as the cheapest (when a constant cost
    // dominates, the coarsest settings save nothing), never no frame at all.
    const double nearCheapest = pred[static_cast<std::size_t>(cheapest)] * 1.25 + 0.05 * base.budgetMs;
    best = cheapest;
    for (int i = 0; i < n; ++i)
      if (offered(front_.candidates[static_cast<std::size_t>(i)]) && pred[static_cast<std::size_t>(i)] <= nearCheapest) {
        best = i;
        break;
      }
  }
  int choice = cur;
  if (cur < 0 || pred[static_cast<std::size_t>(cur)] > T) {
    choice = best;  // down at once (or a first choice)
    upCount_ = 0;
  } else if (up >= 0 && up < cur) {
    if (++upCount_ >= opt_.upFrames) {  // up only when it has fitted for a few frames
      choice = up;
      upCount_ = 0;
    }
  } else {
    upCount_ = 0;
  }
  current_ = front_.candidates[static_cast<std::size_t>(choice)];
  hasCurrent_ = true;
  FrameRequest r = request(current_, base, FrameKind::Interactive, nullptr);
  shown_ = current_;
  shownFinal_ = current_.sameSettings(finalCandidate(base));
  r.final = shownFinal_;
  return r;
}

FrameRequest TimeCriticalController::refinement(const Settings& base) {
  const double T = target(base);
  const Candidate fin = finalCandidate(base);
  refining_ = true;
  if (!passActive_) {
    // The next pass: the best candidate better than the image shown that costs at most
    // passGrowth times what the shown one costs (and fits in one frame unless it can be cut
    // into row pieces, which needs full image sampling); else the final frame itself.
    const double limit = std::max(T, opt_.passGrowth * predict(shown_, base));
    const double predFinal = predict(fin, base);
    pass_ = fin;
    passFinal_ = true;
    bool found = ready(fin.level);
    if (!found || predFinal > limit) {
      for (const Candidate& c : front_.candidates) {
        if (c.expectedError > opt_.passGain * shown_.expectedError || c.sameSettings(shown_)) break;  // sorted
        if (c.sameSettings(fin) || !offered(c)) continue;
        const double p = predict(c, base);
        if (p <= limit && (p <= T || c.downsample == 1)) {
          pass_ = c;
          passFinal_ = false;
          found = true;
          break;
        }
      }
    }
    if (!found) {  // the better levels are not ready yet: nothing to refine until they are
      refining_ = false;
      pending_.valid = false;
      FrameRequest idle;
      idle.kind = FrameKind::Idle;
      return idle;
    }
    passActive_ = true;
    nextRow_ = 0;
    projected_ = 0;
  }
  const int H = base.height;
  const double full = predict(pass_, base);
  if (full <= T || pass_.downsample != 1) {  // one frame
    FrameRequest r = request(pass_, base, FrameKind::Refine, nullptr);
    passActive_ = false;
    shown_ = pass_;
    shownFinal_ = passFinal_;
    r.final = passFinal_;
    return r;
  }
  // In pieces of about T each: first the projection (in parts if it alone exceeds T), then
  // rows. The model splits a frame's cost into a constant, the projection (per cell) and the
  // rest, per row.
  CostFeatures none, cellsOnly;
  cellsOnly.cells = static_cast<double>(levels_[static_cast<std::size_t>(pass_.level)].boundaryCells);
  const double constant = model_.predict(none);
  const double projection = std::max(0.0, model_.predict(cellsOnly) - constant);
  const double perRow = std::max(1e-9, (full - constant - projection) / H);
  double allowance = std::max(0.0, T - constant);
  const int align = std::max(1, pass_.imageRegion - 1);  // keep adaptive image sampling's region grid
  const int minRows = std::max(align, (H + opt_.maxPieces - 1) / opt_.maxPieces / align * align);
  Piece piece;
  const bool projectionDone = projected_ >= 1;
  if (!projectionDone) {
    piece.p0 = projected_;
    const double share = projection > 0 ? allowance / projection : 1.0;
    piece.p1 = std::min(1.0, projected_ + std::max(share, 1.0 / opt_.maxPieces));
    if (piece.p1 > 1 - 1e-9) piece.p1 = 1;
    allowance -= (piece.p1 - piece.p0) * projection;
    projected_ = piece.p1;
  }
  if (projected_ >= 1) {
    // At most the image's rows (a tiny per-row cost would overflow an int).
    int rows = static_cast<int>(std::min<double>(H, std::floor(std::max(0.0, allowance) / perRow))) / align * align;
    if (projectionDone) rows = std::max(rows, minRows);
    if (rows > 0) {
      piece.y0 = nextRow_;
      piece.y1 = std::min(H, nextRow_ + rows);
    }
  }
  FrameRequest r = request(pass_, base, FrameKind::Refine, &piece);
  if (piece.y1 > piece.y0) nextRow_ = piece.y1;
  if (nextRow_ >= H) {  // the pass is complete once this piece is rendered
    passActive_ = false;
    shown_ = pass_;
    shownFinal_ = passFinal_;
    r.final = passFinal_;
  }
  return r;
}

void TimeCriticalController::observe(const Candidate& c, const Settings& base, FrameStats& st) {
  pending_.f = features(c, base, base.height);
  pending_.valid = true;
  pending_.predicted = model_.predict(pending_.f);
  pending_.worldStep = c.step * levels_[static_cast<std::size_t>(c.level)].l0;
  pending_.partial = false;
  pending_.level = c.level;
  report(st);
}

void TimeCriticalController::report(FrameStats& st) {
  if (!pending_.valid) return;
  pending_.valid = false;
  st.predictedMs = pending_.predicted;
  CostFeatures f = pending_.f;
  f.samples = static_cast<double>(st.samples);
  f.cells = static_cast<double>(st.boundaryCells);
  model_.observe(f, st.ms);
  if (!pending_.partial && f.pixels > 0 && f.cells > 0) {
    // Sampled world length per pixel, for this level and overall.
    const double rho = static_cast<double>(st.samples) * pending_.worldStep / f.pixels;
    double& q = levelDensity_[static_cast<std::size_t>(pending_.level)];
    if (density_ <= 0) density_ = rho / q;
    else density_ += 0.5 * (rho / q - density_);
    if (rho > 0) q += 0.2 * (rho / density_ - q);
    q = std::clamp(q, 0.1, 10.0);
  }
}

}  // namespace tcvol
