// The time-critical controller against a simulated renderer and clock (deterministic: the
// frame times come from a known cost model with seeded noise, never from the machine):
// it fits the budget, adapts when the cost changes, never starves, does not flicker,
// refines when idle in budget-sized pieces up to the full-quality frame and stops, and any
// motion cancels refinement at once. One test runs the real renderer, checking only what
// does not depend on timing: refinement ends on exactly the full-quality image.
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "io/builtin_datasets.h"
#include "lod/time_critical_controller.h"
#include "tests/test_util.h"

using namespace tcvol;

namespace {

// A renderer whose cost is a known function of what it renders.
struct SimRenderer {
  std::vector<LevelInfo> levels;
  double slow = 1;      // multiplies every cost (another process taking the cores)
  double noise = 0.05;  // relative, uniform
  std::mt19937 rng{12345};

  SimRenderer() {
    for (int l = 0; l < 12; ++l) {
      LevelInfo li;
      li.spacingRatio = std::pow(1.25, l);
      li.l0 = li.spacingRatio;
      li.l0Original = 1;
      li.diagonal = 300;
      li.nx = li.ny = li.nz = static_cast<int>(180 / li.spacingRatio);
      li.boundaryCells = static_cast<std::uint64_t>(5e5 * std::pow(0.64, l));
      levels.push_back(li);
    }
  }
  FrameStats render(const LodFrame& f) {
    const Settings& s = f.settings;
    const LevelInfo& li = levels[static_cast<std::size_t>(s.level)];
    const int rows = f.fullImage() ? s.height : std::max(0, f.rowEnd - f.rowBegin);
    const double cells = static_cast<double>(li.boundaryCells) * (f.piece ? f.projectEnd - f.projectBegin : 1.0);
    double pixels, upscaled = 0;
    if (f.downsample > 1) {
      pixels = std::ceil(s.width / f.downsample) * std::ceil(s.height / f.downsample);
      upscaled = static_cast<double>(s.width) * s.height;
    } else {
      pixels = static_cast<double>(s.width) * rows;
    }
    const double rho = 60 * (1 + 0.3 * std::sin(s.camera.azimuth * 0.0174533)) * std::pow(1.1, s.level);
    const double samples = rho * pixels / (s.effectiveStep() * li.l0);
    std::uniform_real_distribution<double> u(-1, 1);
    FrameStats st;
    st.samples = static_cast<std::uint64_t>(samples);
    st.boundaryCells = static_cast<std::uint64_t>(cells);
    st.level = s.level;
    st.ms = slow * (0.5 + 10e-6 * pixels + 12e-5 * cells + 250e-7 * samples + 3e-6 * upscaled) *
            (1 + noise * u(rng));
    return st;
  }
};

Settings baseSettings(double budget) {
  Settings s;
  s.width = s.height = 512;
  s.budgetMs = budget;
  s.camera.elevation = 20;
  return s;
}

struct Trace {
  std::vector<double> ms;
  std::vector<double> error;
  std::vector<int> level;
  std::vector<FrameRequest> requests;
};

// `frames` frames: the camera turns by `turn` degrees a frame while moving.
void drive(TimeCriticalController& c, SimRenderer& sim, Settings& s, double& now, int frames, bool moving, Trace& run,
           double turn = 1) {
  for (int i = 0; i < frames; ++i) {
    if (moving) s.camera.azimuth += turn;
    FrameRequest r = c.plan(now, s, moving);
    run.requests.push_back(r);
    if (r.kind == FrameKind::Idle) {
      now += 16;
      continue;
    }
    FrameStats st = sim.render(r.frame);
    c.report(st);
    EXPECT_EQ(st.predictedMs, r.predictedMs);
    now += st.ms + 1;
    run.ms.push_back(st.ms);
    run.error.push_back(r.expectedError);
    run.level.push_back(r.frame.settings.level);
  }
}

double fractionWithin(const std::vector<double>& ms, std::size_t from, std::size_t to, double limit) {
  int in = 0;
  for (std::size_t i = from; i < to; ++i) in += ms[i] <= limit;
  return static_cast<double>(in) / static_cast<double>(to - from);
}

TimeCriticalController calibrated(SimRenderer& sim, const Settings& s, ControllerOptions opt = {}) {
  TimeCriticalController c(sim.levels, {}, opt);
  c.calibrate(s, [&](const LodFrame& f, Image&) { return sim.render(f); });
  return c;
}

TEST(TimeCriticalController, FitsTheBudgetAndUsesIt) {
  for (double budget : {10.0, 20.0, 50.0}) {
    SimRenderer sim;
    Settings s = baseSettings(budget);
    TimeCriticalController c = calibrated(sim, s);
    double now = 0;
    Trace run;
    drive(c, sim, s, now, 300, true, run);
    ASSERT_EQ(run.ms.size(), 300u);
    EXPECT_GE(fractionWithin(run.ms, 10, 300, 1.1 * budget), 0.98) << "budget " << budget;
    std::vector<double> sorted(run.ms.begin() + 10, run.ms.end());
    std::sort(sorted.begin(), sorted.end());
    EXPECT_GE(sorted[sorted.size() / 2], 0.5 * budget) << "budget " << budget << ": the budget is wasted";
    for (auto& r : run.requests) EXPECT_EQ(r.kind, FrameKind::Interactive);
  }
}

TEST(TimeCriticalController, AdaptsWhenTheCostChanges) {
  SimRenderer sim;
  Settings s = baseSettings(20);
  TimeCriticalController c = calibrated(sim, s);
  double now = 0;
  Trace a, b, d;
  drive(c, sim, s, now, 100, true, a);
  sim.slow = 2;  // half the machine is gone
  drive(c, sim, s, now, 100, true, b);
  sim.slow = 1;
  drive(c, sim, s, now, 100, true, d);
  EXPECT_GE(fractionWithin(b.ms, 10, 100, 1.1 * 20), 0.95);
  auto mean = [](const std::vector<double>& v, std::size_t from) {
    double m = 0;
    for (std::size_t i = from; i < v.size(); ++i) m += v[i];
    return m / static_cast<double>(v.size() - from);
  };
  EXPECT_GT(mean(b.error, 20), mean(a.error, 20) * 1.05) << "a slower machine must cost quality";
  EXPECT_LT(mean(d.error, 50), mean(a.error, 20) * 1.05) << "quality must come back";
  EXPECT_GE(fractionWithin(d.ms, 10, 100, 1.1 * 20), 0.98);
}

TEST(TimeCriticalController, NeverStarves) {
  SimRenderer sim;
  Settings s = baseSettings(0.05);  // impossible
  TimeCriticalController c = calibrated(sim, s);
  double now = 0;
  Trace tight;
  drive(c, sim, s, now, 30, true, tight);
  ASSERT_EQ(tight.ms.size(), 30u);  // a frame every time, never none
  double cheapest = 1e18;
  for (const Candidate& cand : c.front().candidates) cheapest = std::min(cheapest, c.predict(cand, s));
  EXPECT_LE(tight.requests.back().predictedMs, 1.25 * cheapest + 0.05 * s.budgetMs + 1e-9);  // about the cheapest
  s.budgetMs = 50;
  Trace open;
  drive(c, sim, s, now, 30, true, open);
  EXPECT_LT(open.error.back(), tight.error.back() * 0.8) << "stuck at the bottom";
}

int changes(const std::vector<int>& v) {
  int n = 0;
  for (std::size_t i = 1; i < v.size(); ++i) n += v[i] != v[i - 1];
  return n;
}

TEST(TimeCriticalController, LevelDoesNotFlicker) {
  auto run = [](ControllerOptions opt) {
    SimRenderer sim;
    sim.noise = 0.1;
    Settings s = baseSettings(33);
    TimeCriticalController c = calibrated(sim, s, opt);
    double now = 0;
    Trace r;
    drive(c, sim, s, now, 300, true, r, 0);  // "moving" but the cost stays the same
    std::vector<int> candidate;
    for (auto& q : r.requests) candidate.push_back(static_cast<int>(q.expectedError * 1e6));
    return std::pair{changes(r.level), changes(candidate)};
  };
  auto [levelChanges, candidateChanges] = run({});
  ControllerOptions none;
  none.upFrames = 1;
  none.upMargin = 1;
  none.safety = 1;
  none.errorGain = 0;
  auto [levelChangesNone, candidateChangesNone] = run(none);
  EXPECT_LE(levelChanges, 6);
  EXPECT_LE(candidateChanges, 10);
  EXPECT_LT(candidateChanges, candidateChangesNone);
  (void)levelChangesNone;
}

TEST(TimeCriticalController, RefinesWhenIdleInPiecesThenStops) {
  SimRenderer sim;
  Settings s = baseSettings(20);
  TimeCriticalController c = calibrated(sim, s);
  double now = 0;
  Trace moving;
  drive(c, sim, s, now, 30, true, moving);
  EXPECT_FALSE(c.refining());
  Trace still;
  int frames = 0;
  for (; frames < 400; ++frames) {
    drive(c, sim, s, now, 1, false, still);
    if (still.requests.back().final) break;
  }
  ASSERT_LT(frames, 400) << "refinement never reached the full-quality frame";
  EXPECT_TRUE(c.refining());
  EXPECT_GE(c.stillSinceMs(), 0);
  for (auto& r : still.requests) EXPECT_EQ(r.kind, FrameKind::Refine);
  // The pieces fit the budget (the last one of a pass can be shorter).
  EXPECT_GE(fractionWithin(still.ms, 0, still.ms.size(), 1.1 * 20), 0.9);
  // The final pass: level 0, full image sampling, pieces in order, projecting every cell
  // once and then covering the rows once.
  std::vector<const LodFrame*> last;
  for (auto it = still.requests.rbegin(); it != still.requests.rend(); ++it) {
    const LodFrame& f = it->frame;
    if (f.settings.level != 0 || f.downsample != 1 || !f.piece) break;
    last.insert(last.begin(), &f);
    if (f.projectBegin == 0 && f.projectEnd > 0) break;
  }
  ASSERT_GT(last.size(), 3u);
  double projected = 0;
  int row = 0;
  for (const LodFrame* f : last) {
    if (f->projectEnd > f->projectBegin) {
      EXPECT_EQ(f->projectBegin, projected);
      EXPECT_EQ(row, 0) << "rows before the projection is complete";
      projected = f->projectEnd;
    }
    if (f->rowEnd > f->rowBegin) {
      EXPECT_EQ(projected, 1);
      EXPECT_EQ(f->rowBegin, row);
      row = f->rowEnd;
    }
  }
  EXPECT_EQ(projected, 1);
  EXPECT_EQ(row, s.height);
  EXPECT_GT(still.requests.size(), 5u) << "the final frame costs far more than the budget: it needs pieces";
  // Then nothing more to do.
  Trace after;
  drive(c, sim, s, now, 3, false, after);
  for (auto& r : after.requests) EXPECT_EQ(r.kind, FrameKind::Idle);
  EXPECT_TRUE(c.idle());
}

TEST(TimeCriticalController, MotionCancelsRefinementAtOnce) {
  SimRenderer sim;
  Settings s = baseSettings(20);
  TimeCriticalController c = calibrated(sim, s);
  double now = 0;
  Trace r;
  drive(c, sim, s, now, 10, true, r);
  drive(c, sim, s, now, 4, false, r);
  EXPECT_EQ(r.requests.back().kind, FrameKind::Refine);
  drive(c, sim, s, now, 1, true, r);
  EXPECT_EQ(r.requests.back().kind, FrameKind::Interactive);
  EXPECT_TRUE(r.requests.back().frame.fullImage());
  EXPECT_FALSE(c.refining());
  // A camera change without the moving flag is motion too.
  drive(c, sim, s, now, 2, false, r);
  s.camera.zoom = 1.5;
  drive(c, sim, s, now, 1, false, r);
  EXPECT_EQ(r.requests.back().kind, FrameKind::Interactive);
  // A new still period starts a new refinement from the top.
  drive(c, sim, s, now, 1, false, r);
  EXPECT_EQ(r.requests.back().kind, FrameKind::Refine);
  const LodFrame& f = r.requests.back().frame;
  EXPECT_TRUE(f.fullImage() || f.projectBegin == 0);
  // So does a TF change (invalidate).
  drive(c, sim, s, now, 2, false, r);
  c.invalidate();
  drive(c, sim, s, now, 1, false, r);
  EXPECT_EQ(r.requests.back().kind, FrameKind::Interactive);
}

TEST(TimeCriticalController, NoBudgetMeansTheFullQualityFrame) {
  SimRenderer sim;
  Settings s = baseSettings(0);
  TimeCriticalController c(sim.levels);
  double now = 0;
  Trace r;
  drive(c, sim, s, now, 2, true, r);
  for (auto& q : r.requests) {
    EXPECT_TRUE(q.final);
    EXPECT_EQ(q.frame.settings.level, 0);
    EXPECT_EQ(q.frame.downsample, 1);
  }
  drive(c, sim, s, now, 2, false, r);
  EXPECT_EQ(r.requests.back().kind, FrameKind::Idle);
}

TEST(TimeCriticalController, BadFrontIsAnError) {
  SimRenderer sim;
  QualityFront f;
  Candidate c;
  c.level = 40;
  f.candidates.push_back(c);
  EXPECT_THROW(TimeCriticalController(sim.levels, f), Error);
  EXPECT_THROW(TimeCriticalController({}), Error);
}

// The real renderer: whatever passes the timing picks, the still image ends bitwise equal to
// the full-quality frame rendered directly.
TEST(TimeCriticalController, RefinementEndsOnTheFullQualityImage) {
  Volume vol = makeBuiltin("spheres");
  auto lod = std::make_shared<LodHierarchy>(LodHierarchy::fromVolume(vol));
  LodRenderer r(lod);
  r.setTransferFunction(TransferFunction::fromSpec("spheres"));
  Settings s;
  s.width = 72;
  s.height = 61;
  s.budgetMs = 0.5;  // far below a full frame on any machine: refinement must cut it up
  s.camera = {25, 15, 5, 1.1, 0, 0};
  ControllerOptions opt;
  opt.maxPieces = 8;
  TimeCriticalController c(r.levelInfo(), {}, opt);
  c.calibrate(s, [&](const LodFrame& f, Image& img) { return r.render(f, img); });
  // The calibration images gave measured errors: the full-quality frame ranks first.
  ASSERT_TRUE(c.front().errors.valid);
  EXPECT_GT(c.front().errors.level.size(), 1u);
  EXPECT_GT(c.front().errors.image.size(), 1u);
  EXPECT_GT(c.front().errors.stepError, 0);
  Image shown;
  double now = 0;
  for (int i = 0; i < 5; ++i) {
    s.camera.azimuth += 2;
    FrameRequest q = c.plan(now, s, true);
    FrameStats st = r.render(q.frame, shown);
    c.report(st);
    now += st.ms;
  }
  bool reachedFinal = false;
  int pieces = 0;
  for (int i = 0; i < 300 && !reachedFinal; ++i) {
    FrameRequest q = c.plan(now, s, false);
    ASSERT_NE(q.kind, FrameKind::Idle);
    FrameStats st = r.render(q.frame, shown);
    c.report(st);
    now += st.ms;
    reachedFinal = q.final;
    pieces += !q.frame.fullImage();
  }
  ASSERT_TRUE(reachedFinal);
  EXPECT_GT(pieces, 1);
  EXPECT_EQ(c.plan(now, s, false).kind, FrameKind::Idle);
  LodFrame direct;
  direct.settings = s;
  Image expected;
  r.render(direct, expected);
  EXPECT_TRUE(test::identical(shown, expected));
}

}  // namespace

// Levels finish in the background, coarsest first (lod/preparation.h): the controller is told
// of each as it becomes ready (updateReadiness) and must never plan a level that is not,
// moving or refining; once a finer level is ready it is chosen. The states are stepped here
// one by one: no waiting for time or a frame count.
TEST(TimeCriticalController, OffersOnlyReadyLevelsAndTakesTheFinerOnceReady) {
  SimRenderer sim;
  const std::vector<LevelInfo> all = sim.levels;
  auto readyFrom = [&](int first) {  // levels >= first ready, as LodRenderer::levelInfo says it
    std::vector<LevelInfo> v = all;
    for (int l = 0; l < first; ++l) {
      v[static_cast<std::size_t>(l)].ready = false;
      v[static_cast<std::size_t>(l)].boundaryCells = 0;
    }
    return v;
  };
  Settings s = baseSettings(50);
  // Calibrated on every level (the calibration runs once everything is ready), so that the
  // choice with every level ready is known: a fine level.
  int finestWhenAllReady = 99;
  {
    TimeCriticalController c = calibrated(sim, s);
    double now = 0;
    Trace run;
    drive(c, sim, s, now, 40, true, run);
    finestWhenAllReady = *std::min_element(run.level.begin() + 20, run.level.end());
  }
  ASSERT_LT(finestWhenAllReady, 6) << "the test needs the budget to reach the levels made unready below";

  // Calibrated with every level ready, then a TF change makes levels < 8 unready and they come
  // back coarsest first, as the background preparation delivers them.
  sim.levels = all;
  TimeCriticalController c = calibrated(sim, s);
  double now = 0;
  auto checkReady = [&](const Trace& run, const std::vector<LevelInfo>& levels) {
    for (const FrameRequest& r : run.requests) {
      if (r.kind != FrameKind::Idle) {
        ASSERT_TRUE(levels[static_cast<std::size_t>(r.frame.settings.level)].ready)
            << "planned level " << r.frame.settings.level << ", which is not ready";
      }
    }
  };
  int previousFinest = 99;
  for (int first = 8; first >= 0; --first) {  // level `first` becomes ready, then the next finer one ...
    const std::vector<LevelInfo> levels = readyFrom(first);
    sim.levels = levels;
    c.updateReadiness(levels);
    Trace run;
    drive(c, sim, s, now, 25, true, run);
    checkReady(run, levels);
    const int finest = *std::min_element(run.level.begin(), run.level.end());
    EXPECT_GE(finest, first);
    // The finer level is taken once it is ready (while it clearly fits: coarser than the
    // all-ready choice).
    if (first > finestWhenAllReady) {
      EXPECT_EQ(run.level.back(), first) << "level " << first << " ready";
    }
    EXPECT_LE(finest, previousFinest);
    previousFinest = finest;
    // Still: refinement plans only ready levels too; with level 0 not ready it stops short of
    // the full-quality frame and idles.
    Trace still;
    drive(c, sim, s, now, 80, false, still);
    checkReady(still, levels);
    const bool finalShown = std::any_of(still.requests.begin(), still.requests.end(), [](const FrameRequest& r) { return r.final; });
    EXPECT_EQ(finalShown, first == 0) << "level " << first << " ready";
    EXPECT_EQ(still.requests.back().kind, FrameKind::Idle);
  }
}

// A level finished in the background, or a calibration adopted, while the image refines:
// only the next plan changes. The pass in progress goes on where it was (no interactive frame,
// no second pass from the top) and the full-quality frame is shown once.
TEST(TimeCriticalController, ALevelOrCalibrationLandingMidRefinementKeepsThePass) {
  SimRenderer sim;
  const std::vector<LevelInfo> all = sim.levels;
  Settings s = baseSettings(5);  // small: the full-quality frame refines in many row pieces
  for (int variant = 0; variant < 2; ++variant) {
    sim.levels = all;
    sim.levels[3].ready = false;  // one level still being prepared
    sim.levels[3].boundaryCells = 0;
    TimeCriticalController c = calibrated(sim, s);
    TimeCriticalController other = calibrated(sim, s);  // a calibration made elsewhere
    c.updateReadiness(sim.levels);
    double now = 0;
    Trace moving;
    drive(c, sim, s, now, 20, true, moving);
    // Still: refine until a pass in row pieces is under way.
    Trace still;
    int guard = 0;
    bool inPieces = false;
    while (!inPieces && guard++ < 200) {
      drive(c, sim, s, now, 1, false, still);
      const FrameRequest& r = still.requests.back();
      inPieces = r.kind == FrameKind::Refine && r.frame.piece && r.frame.rowEnd > r.frame.rowBegin &&
                 r.frame.rowEnd < s.height;
      ASSERT_NE(r.kind, FrameKind::Idle) << "idle before a pass in pieces began";
    }
    ASSERT_TRUE(inPieces) << "the test needs a pass cut into row pieces";
    const int row = still.requests.back().frame.rowEnd;
    const int level = still.requests.back().frame.settings.level;
    if (variant == 0) {
      sim.levels = all;
      EXPECT_TRUE(c.updateReadiness(sim.levels));
    } else {
      c.adoptCalibration(other.costModel(), other.front().errors);
    }
    Trace after;
    drive(c, sim, s, now, 1, false, after);
    const FrameRequest& next = after.requests.back();
    EXPECT_EQ(next.kind, FrameKind::Refine) << "variant " << variant;
    EXPECT_TRUE(next.frame.piece) << "variant " << variant;
    EXPECT_EQ(next.frame.rowBegin, row) << "variant " << variant << ": the pass restarted";
    EXPECT_EQ(next.frame.settings.level, level) << "variant " << variant;
    drive(c, sim, s, now, 400, false, after);
    int finals = 0;
    for (const FrameRequest& r : after.requests) finals += r.final;
    EXPECT_EQ(finals, 1) << "variant " << variant;
    EXPECT_EQ(after.requests.back().kind, FrameKind::Idle) << "variant " << variant;
  }
}

// No level ready at all (cannot happen in a session, which readies one before the first
// frame): the controller plans nothing rather than an unready level.
TEST(TimeCriticalController, NoReadyLevelPlansNothing) {
  SimRenderer sim;
  for (auto& l : sim.levels) {
    l.ready = false;
    l.boundaryCells = 0;
  }
  TimeCriticalController c(sim.levels);
  EXPECT_EQ(c.plan(0, baseSettings(33), true).kind, FrameKind::Idle);
}

// Frames planned elsewhere (the MPI ranks' agreed plan, docs/parallel-ranks.md): observe()
// refits the cost model as report() does, so the predictions follow the frames measured.
TEST(TimeCriticalController, ObservedFramesOfAnOuterPlanRefitTheModel) {
  SimRenderer sim;
  Settings s = baseSettings(20);
  TimeCriticalController c = calibrated(sim, s);
  ASSERT_GE(c.front().candidates.size(), 3u);
  const Candidate cand = c.front().candidates[2];
  sim.slow = 3;  // the frames now cost three times what the calibration saw
  sim.noise = 0;
  const double actual = sim.render(cand.apply(s)).ms;
  const double before = c.predict(cand, s);
  EXPECT_LT(before, 0.5 * actual);
  for (int i = 0; i < 40; ++i) {
    FrameStats st = sim.render(cand.apply(s));
    c.observe(cand, s, st);
    EXPECT_GT(st.predictedMs, 0);
  }
  EXPECT_EQ(c.costModel().observations(), 40);
  EXPECT_NEAR(c.predict(cand, s), actual, 0.15 * actual) << "predicted " << before << " ms before the frames";
}
