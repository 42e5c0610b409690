#pragma once
// The one settings struct: everything a user can set, shared by the CLI, the viewer and the
// bench, each with its one default. The renderer receives a copy once per frame.
#include "renderer/camera.h"

namespace tcvol {

enum class RenderMode { Fast, Brute, Reference };
enum class StereoMode { Off, Anaglyph, SideBySide };
// How traversal rows are shared among threads: contiguous blocks of equal predicted work
// (the seed's scheme) or OpenMP's dynamic schedule of single rows.
enum class Schedule { Balanced, Dynamic };

const char* renderModeName(RenderMode m);
RenderMode parseRenderMode(const char* name);  // "fast" | "brute" | "reference"; throws Error
const char* stereoModeName(StereoMode m);
StereoMode parseStereoMode(const char* name);  // "off" | "anaglyph" | "side-by-side"
const char* scheduleName(Schedule s);
Schedule parseSchedule(const char* name);  // "balanced" | "dynamic"

struct Settings {
  // Image and camera.
  int width = 512, height = 512;
  CameraParams camera;
  bool shading = false;
  float background[3] = {0, 0, 0};

  // Sampling. step is in units of L0 = min spacing; 0 picks the mode's default (fast and
  // brute 0.5: half a voxel, the rate at which thin TF features stay above 35 dB; reference 1/16).
  RenderMode mode = RenderMode::Fast;
  double step = 0;
  double ert = 0.99;  // early ray termination opacity (1 = off); the reference never stops early
  int threads = 0;    // 0: every core

  // Accelerations (each switchable; the issue on accelerations sets the defaults).
  bool optimalInterpolation = true;
  bool adaptiveDepth = true;
  double densityThreshold = 0.02;
  int imageRegion = 1;  // adaptive image sampling region side I in pixels (1 = off; the seed used 3)
  double colorThreshold = 0.03;
  bool emptySkip = true;
  bool simd = true;
  Schedule schedule = Schedule::Dynamic;

  // Level of detail and the time-critical controller.
  int level = 0;          // fixed level when budgetMs == 0
  double budgetMs = 0;    // 0: no budget, render at `level`
  double lodScale = 0.8;  // per-axis resolution ratio between neighbouring levels

  // Stereo: two parallel views at azimuth +- eyeSeparation / 2 degrees.
  StereoMode stereo = StereoMode::Off;
  double eyeSeparation = 4;

  // A copy with every acceleration off (plain lattice, no skipping, no adaptive sampling,
  // scalar): the brute-force ladder's first rungs, and the baseline of the tests.
  Settings withoutAccelerations() const {
    Settings c = *this;
    c.optimalInterpolation = c.adaptiveDepth = c.emptySkip = c.simd = false;
    c.imageRegion = 1;
    return c;
  }

  // The step actually used, in units of L0.
  double effectiveStep() const { return step > 0 ? step : (mode == RenderMode::Reference ? 1.0 / 16 : 0.4); }
};

}  // namespace tcvol
