#include "bench/budget_bench.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>

#include "renderer/error.h"
#include "renderer/metrics.h"

namespace tcvol {
namespace {
using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }
double cappedPsnr(const Image& a, const Image& b) { return std::min(99.0, compareImages(a, b).psnr); }
}  // namespace

const char* budgetPolicyName(BudgetPolicy p) {
  switch (p) {
    case BudgetPolicy::Controller: return "controller";
    case BudgetPolicy::FixedLevel: return "fixed-level";
    case BudgetPolicy::ImageSampleDistance: return "vtk-isd";
  }
  return "?";
}

double BudgetRun::withinFraction(double factor) const {
  if (frames.empty()) return 0;
  int n = 0;
  for (const auto& f : frames) n += f.ms <= factor * budgetMs;
  return static_cast<double>(n) / static_cast<double>(frames.size());
}

double BudgetRun::percentileMs(double p) const {
  if (frames.empty()) return 0;
  std::vector<double> ms;
  for (const auto& f : frames) ms.push_back(f.ms);
  std::sort(ms.begin(), ms.end());
  const auto rank = static_cast<std::size_t>(std::ceil(p / 100 * static_cast<double>(ms.size())));
  return ms[std::min(ms.size() - 1, rank > 0 ? rank - 1 : 0)];
}

double BudgetRun::medianMs() const {
  if (frames.empty()) return 0;
  std::vector<double> ms;
  for (const auto& f : frames) ms.push_back(f.ms);
  std::sort(ms.begin(), ms.end());
  const std::size_t n = ms.size();
  return n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
}

double BudgetRun::meanLevel() const {
  double s = 0;
  for (const auto& f : frames) s += f.level;
  return frames.empty() ? 0 : s / static_cast<double>(frames.size());
}

double BudgetRun::meanDownsample() const {
  double s = 0;
  for (const auto& f : frames) s += f.downsample;
  return frames.empty() ? 0 : s / static_cast<double>(frames.size());
}

int BudgetRun::psnrFrames() const {
  int n = 0;
  for (const auto& f : frames) n += f.psnr >= 0;
  return n;
}

double BudgetRun::meanPsnr() const {
  double s = 0;
  int n = 0;
  for (const auto& f : frames)
    if (f.psnr >= 0) {
      s += f.psnr;
      ++n;
    }
  return n ? s / n : -1;
}

std::string BudgetRun::levelHistogram() const {
  std::map<int, int> h;
  for (const auto& f : frames) ++h[f.level];
  std::ostringstream out;
  for (auto [l, n] : h) out << (out.tellp() > 0 ? " " : "") << l << ':' << n;
  return out.str();
}

BudgetRun runBudgetPath(LodRenderer& r, const CameraPath& path, const Settings& base, BudgetPolicy policy,
                        const ReferenceLookup& refs, const Image* lastReference, double refineCapMs) {
  if (path.frames.empty()) throw Error("bench-budget: an empty camera path");
  if (!(base.budgetMs > 0)) throw Error("bench-budget: the budget must be > 0 ms");
  BudgetRun run;
  run.policy = policy;
  run.budgetMs = base.budgetMs;
  Settings s0 = base;
  s0.camera = path.frames.front();
  Image img, scratch;
  TimeCriticalController ctl(r.levelInfo());
  if (policy != BudgetPolicy::ImageSampleDistance)
    ctl.calibrate(s0, [&](const LodFrame& f, Image& img) { return r.render(f, img); });

  // The fixed level: the finest whose full frame the calibrated model fits in 0.9 budget,
  // else the coarsest level that still shows something.
  int fixedLevel = 0;
  if (policy == BudgetPolicy::FixedLevel) {
    const auto levels = r.levelInfo();
    fixedLevel = -1;
    for (int l = 0; l < r.levelCount() && fixedLevel < 0; ++l) {
      Candidate c;
      c.level = l;
      c.step = s0.effectiveStep();
      if (QualityFront::levelContent(levels, l) > 0 && ctl.predict(c, s0) <= 0.9 * base.budgetMs) fixedLevel = l;
    }
    for (int l = r.levelCount() - 1; l >= 0 && fixedLevel < 0; --l)
      if (QualityFront::levelContent(levels, l) > 0) fixedLevel = l;
    fixedLevel = std::max(fixedLevel, 0);
  }

  double isd = 1;
  const auto t0 = Clock::now();
  for (int i = 0; i < static_cast<int>(path.frames.size()); ++i) {
    Settings s = base;
    s.camera = path.frames[static_cast<std::size_t>(i)];
    BudgetFrame bf;
    FrameStats st;
    if (policy == BudgetPolicy::Controller) {
      FrameRequest q = ctl.plan(msSince(t0), s, true);
      st = r.render(q.frame, img);
      ctl.report(st);
      bf.level = q.frame.settings.level;
      bf.downsample = q.frame.downsample;
      bf.predictedMs = st.predictedMs;
    } else {
      LodFrame f;
      f.settings = s;
      f.settings.level = policy == BudgetPolicy::FixedLevel ? fixedLevel : 0;
      f.downsample = policy == BudgetPolicy::ImageSampleDistance ? isd : 1;
      st = r.render(f, img);
      bf.level = f.settings.level;
      bf.downsample = f.downsample;
      if (policy == BudgetPolicy::ImageSampleDistance)
        isd = std::clamp(isd * std::sqrt(std::max(st.ms, 1e-3) / base.budgetMs), 1.0, 10.0);
    }
    bf.ms = st.ms;
    if (const Image* ref = refs ? refs(i) : nullptr) bf.psnr = cappedPsnr(img, *ref);
    run.frames.push_back(bf);
  }

  if (policy == BudgetPolicy::Controller) {
    Settings s = base;
    s.camera = path.frames.back();
    LodFrame fin;
    fin.settings = s;
    Image finalImage;
    r.render(fin, finalImage);
    if (lastReference) run.finalPsnr = cappedPsnr(finalImage, *lastReference);
    double spent = 0;
    while (spent < refineCapMs) {
      FrameRequest q = ctl.plan(msSince(t0), s, false);
      if (q.kind == FrameKind::Idle) break;
      FrameStats st = r.render(q.frame, img);
      ctl.report(st);
      spent += st.ms;
      ++run.refineFrames;
      if (run.refineTo50dBMs < 0 && cappedPsnr(img, finalImage) >= 50) run.refineTo50dBMs = spent;
      if (q.final) {
        run.refineToFinalMs = spent;
        break;
      }
    }
  }
  return run;
}

}  // namespace tcvol
