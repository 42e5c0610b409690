#pragma once
// The one settings struct: everything a user can set, shared by the CLI, the viewer and the
// bench, each with its one default. The renderer receives a copy once per frame.
#include "renderer/camera.h"
#include "renderer/clip_region.h"

namespace tcvol {

enum class RenderMode { Fast, Brute, Reference };
enum class StereoMode { Off, Anaglyph, SideBySide };
// How traversal rows are shared among threads: contiguous blocks of equal predicted work
// (the scheme of Wan et al.), OpenMP's dynamic schedule of single rows, or contiguous blocks
// of equal row counts with work stealing (renderer/work_stealing.h).
enum class Schedule { Balanced, Dynamic, Stealing };
// How the samples of a ray make its pixel (docs/rendering-model.md section 5): front-to-back
// compositing, or the maximum / minimum intensity projection.
enum class Composite { Over, Mip, MinIp };

const char* renderModeName(RenderMode m);
RenderMode parseRenderMode(const char* name);  // "fast" | "brute" | "reference"; throws Error
const char* stereoModeName(StereoMode m);
StereoMode parseStereoMode(const char* name);  // "off" | "anaglyph" | "side-by-side"
const char* scheduleName(Schedule s);
Schedule parseSchedule(const char* name);  // "balanced" | "dynamic" | "stealing"
const char* compositeName(Composite c);
Composite parseComposite(const char* name);  // "over" | "mip" | "minip"

struct Settings {
  // Image and camera.
  int width = 512, height = 512;
  CameraParams camera;
  bool shading = false;
  float background[3] = {0, 0, 0};
  Composite composite = Composite::Over;
  ClipRegion clip;  // default: nothing clipped (renderer/clip_region.h)

  // Sampling. step is in units of L0 = min spacing; 0 picks the mode's default (fast and
  // brute 0.4 L0, the rate at which the built-ins' thin TF features stay at >= 35 dB
  // post-classified; reference 1/16; docs/renderer.md, "Default step").
  RenderMode mode = RenderMode::Fast;
  double step = 0;
  // Pre-integrated classification (fast and brute, compositing only): each step classifies the
  // segment between two samples from a table of segment integrals (renderer/preintegration.h)
  // instead of the sample alone; the reference always post-classifies.
  bool preintegrate = false;
  double ert = 0.99;  // early ray termination opacity (1 = off); the reference never stops early
  int threads = 0;    // 0: every core

  // Accelerations (each switchable; the issue on accelerations sets the defaults).
  bool optimalInterpolation = true;
  bool adaptiveDepth = true;
  double densityThreshold = 0.02;
  int imageRegion = 1;  // adaptive image sampling region side I in pixels (1 = off; Wan et al. used 3)
  double colorThreshold = 0.03;
  bool emptySkip = true;
  bool simd = true;
  Schedule schedule = Schedule::Stealing;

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

  // Every field equal: whether anything changed at all (the viewer's signal to re-render).
  bool operator==(const Settings&) const = default;
};

// What a field of Settings changes (a bit set; docs/architecture.md, "The change signal").
enum SettingsRole : unsigned {
  kRoleGeometry = 1u << 0,   // the rays and the depth buffers: image size, camera, mode
  kRoleShading = 1u << 1,    // the colour along a ray: shading, background, sampling, accelerations
  kRoleSpeed = 1u << 2,      // only how fast: threads, schedule (the images are bitwise equal)
  kRoleLevel = 1u << 3,      // the fixed level of detail
  kRoleBudget = 1u << 4,     // the frame budget
  kRoleHierarchy = 1u << 5,  // the levels themselves
  kRoleStereo = 1u << 6,     // the eyes
  kRoleAll = (1u << 7) - 1,
};

// The one list of Settings' fields: calls f(name, fieldOfA, fieldOfB, roles) for each, in
// declaration order, the camera's six one by one; `name` is the field's JSON key. The JSON
// form (io/settings_json.h) and sameFields() go through it, and tests/test_settings.cpp
// fails when a field is added to Settings but not here.
template <class S, class F>
void forEachSettingsField(S& a, S& b, F&& f) {
  f("width", a.width, b.width, kRoleGeometry);
  f("height", a.height, b.height, kRoleGeometry);
  f("azimuth", a.camera.azimuth, b.camera.azimuth, kRoleGeometry);
  f("elevation", a.camera.elevation, b.camera.elevation, kRoleGeometry);
  f("roll", a.camera.roll, b.camera.roll, kRoleGeometry);
  f("zoom", a.camera.zoom, b.camera.zoom, kRoleGeometry);
  f("pan_x", a.camera.panX, b.camera.panX, kRoleGeometry);
  f("pan_y", a.camera.panY, b.camera.panY, kRoleGeometry);
  f("shading", a.shading, b.shading, kRoleShading);
  f("background", a.background, b.background, kRoleShading);
  f("composite", a.composite, b.composite, kRoleShading);
  f("clip", a.clip, b.clip, kRoleShading);
  f("mode", a.mode, b.mode, kRoleGeometry | kRoleShading);
  f("step", a.step, b.step, kRoleShading);
  f("preintegrate", a.preintegrate, b.preintegrate, kRoleShading);
  f("ert", a.ert, b.ert, kRoleShading);
  f("threads", a.threads, b.threads, kRoleSpeed);
  f("optimal_interpolation", a.optimalInterpolation, b.optimalInterpolation, kRoleShading);
  f("adaptive_depth", a.adaptiveDepth, b.adaptiveDepth, kRoleShading);
  f("density_threshold", a.densityThreshold, b.densityThreshold, kRoleShading);
  f("image_region", a.imageRegion, b.imageRegion, kRoleShading);
  f("color_threshold", a.colorThreshold, b.colorThreshold, kRoleShading);
  f("empty_skip", a.emptySkip, b.emptySkip, kRoleShading);
  f("simd", a.simd, b.simd, kRoleShading);
  f("schedule", a.schedule, b.schedule, kRoleSpeed);
  f("level", a.level, b.level, kRoleLevel);
  f("budget_ms", a.budgetMs, b.budgetMs, kRoleBudget);
  f("lod_scale", a.lodScale, b.lodScale, kRoleHierarchy);
  f("stereo", a.stereo, b.stereo, kRoleStereo);
  f("eye_separation", a.eyeSeparation, b.eyeSeparation, kRoleStereo);
}
template <class S, class F>
void forEachSettingsField(S& s, F&& f) {
  forEachSettingsField(s, s, [&](const char* name, auto& x, auto&, unsigned roles) { f(name, x, roles); });
}

// Whether every field with one of `roles` is equal in a and b.
bool sameFields(const Settings& a, const Settings& b, unsigned roles);

}  // namespace tcvol
