#include "view/options.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include "io/format_registry.h"
#include "renderer/input_file.h"
#include "renderer/transfer_function.h"

namespace tcvol {

RawOptions SceneOptions::raw() const {
  RawOptions r;
  if (!dims.empty()) r.dims = parseDims(dims);
  if (!type.empty()) r.type = parseVoxelType(type);
  if (!spacing.empty()) r.spacing = parseSpacing(spacing);
  if (endian == "big") r.bigEndian = true;
  else if (endian != "little") throw Error("--endian must be little or big");
  return r;
}

void addSceneOptions(CLI::App& app, SceneOptions& sc, bool volumeRequired) {
  auto* v = app.add_option("--volume,-v", sc.volume, "volume file or folder (" + formatListText() + "), PATH#N for series N of a DICOM folder, or builtin:NAME");
  if (volumeRequired) v->required();
  app.add_option("--tf", sc.tf, "transfer function file or preset name (default: the dataset's preset)");
  app.add_option("--dims", sc.dims, "raw files: NXxNYxNZ");
  app.add_option("--type", sc.type, "raw files: u8|u16|i16|f32");
  app.add_option("--spacing", sc.spacing, "voxel spacing SX,SY,SZ (overrides the file's)");
  app.add_option("--endian", sc.endian, "raw files: little|big")->check(CLI::IsMember({"little", "big"}));
  app.add_option("--window", sc.window, "value window LO,HI for normalisation");
}

void addSettingsOptions(CLI::App& app, Settings& s, std::string& sizeText, std::string& modeText) {
  app.add_option("--size", sizeText, "image size WxH")->default_str("512x512");
  app.add_option("--azimuth", s.camera.azimuth, "azimuth (degrees)");
  app.add_option("--elevation", s.camera.elevation, "elevation (degrees)");
  app.add_option("--roll", s.camera.roll, "roll (degrees)");
  app.add_option("--zoom", s.camera.zoom, "zoom (1: the whole box fits), [0.001, 1000]");
  app.add_option("--pan-x", s.camera.panX, "pan right (pixels)");
  app.add_option("--pan-y", s.camera.panY, "pan down (pixels)");
  app.add_flag("--shading,!--no-shading", s.shading, "Phong head-light shading (docs/rendering-model.md section 3)");
  app.add_option("--mode", modeText, "fast | brute | reference")->default_str("fast");
  app.add_option("--step", s.step, "sample step in units of L0 (fast: 0.4, reference: 1/16)");
  app.add_option("--preintegrate", s.preintegrate, "pre-integrated classification of the segment between samples, on|off");
  app.add_option("--ert", s.ert, "early ray termination opacity, (0, 1]");
  app.add_option("--threads", s.threads, "threads (0: every core)")->check(CLI::Range(0, kMaxThreads));
  app.add_option("--optimal-interpolation", s.optimalInterpolation, "samples on voxel layers (bilinear there), true|false");
  app.add_option("--adaptive-depth", s.adaptiveDepth, "lerp between layer samples that differ little, true|false");
  app.add_option("--density-threshold", s.densityThreshold, "adaptive depth sampling threshold")->check(CLI::Range(0.0, 1.0));
  app.add_option("--image-region", s.imageRegion, "adaptive image sampling region side I (1: off)")->check(CLI::Range(1, 64));
  app.add_option("--color-threshold", s.colorThreshold, "adaptive image sampling colour threshold")->check(CLI::Range(0.0, 1.0));
  app.add_option("--empty-skip", s.emptySkip, "skip samples in empty cells inside [Zn, Zf], true|false");
  app.add_option("--simd", s.simd, "vector-extension interpolation of value and gradient, true|false");
  app.add_option("--schedule", s.schedule, "traversal schedule: balanced|dynamic|stealing")
      ->transform(CLI::CheckedTransformer(std::map<std::string, Schedule>{
          {"balanced", Schedule::Balanced}, {"dynamic", Schedule::Dynamic}, {"stealing", Schedule::Stealing}}));
  app.add_option("--composite", s.composite, "over (compositing) | mip | minip (maximum / minimum intensity projection)")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, Composite>{{"over", Composite::Over}, {"mip", Composite::Mip}, {"minip", Composite::MinIp}}));
  app.add_option("--level", s.level, "level of detail (0: full resolution)")->check(CLI::NonNegativeNumber);
  app.add_option("--budget", s.budgetMs, "frame budget in ms (0: none)");
  app.add_option("--lod-scale", s.lodScale, "per-axis resolution ratio between LOD levels")->check(CLI::Range(0.05, 0.95));
}

void applySettingsText(Settings& s, const std::string& sizeText, const std::string& modeText) {
  if (!sizeText.empty()) {
    int w = 0, h = 0;
    char x = 0, extra = 0;
    std::istringstream in(sizeText);
    if (!(in >> w >> x >> h) || x != 'x' || (in >> extra) || w < 1 || h < 1 || w > 16384 || h > 16384)
      throw Error("--size must be WxH with 1 <= W, H <= 16384, got '" + sizeText + "'");
    s.width = w;
    s.height = h;
  }
  if (!modeText.empty()) s.mode = parseRenderMode(modeText.c_str());
  // CLI11's range checks let NaN through (every comparison with it is false): each number
  // is checked here, and numbers in messages are short (renderer/input_file.h).
  for (double a : {s.camera.azimuth, s.camera.elevation, s.camera.roll, s.camera.panX, s.camera.panY})
    if (!std::isfinite(a) || std::abs(a) > kMaxCameraValue)
      throw Error("camera angles and pan must be finite and within +-" + shortNumber(kMaxCameraValue));
  if (!(s.camera.zoom >= kMinZoom && s.camera.zoom <= kMaxZoom))
    throw Error("--zoom must lie in [" + shortNumber(kMinZoom) + ", " + shortNumber(kMaxZoom) + "], got " + shortNumber(s.camera.zoom));
  auto inRange = [](const char* flag, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi))
      throw Error(std::string(flag) + " must lie in [" + shortNumber(lo) + ", " + shortNumber(hi) + "], got " + shortNumber(v));
  };
  inRange("--step", s.step, 0, 100);
  inRange("--ert", s.ert, 1e-6, 1);
  inRange("--density-threshold", s.densityThreshold, 0, 1);
  inRange("--color-threshold", s.colorThreshold, 0, 1);
  inRange("--budget", s.budgetMs, 0, 1e6);
  inRange("--lod-scale", s.lodScale, 0.05, 0.95);
  inRange("--eye-separation", s.eyeSeparation, -90, 90);
  inRange("--threads", s.threads, 0, kMaxThreads);
}

namespace {

// Numbers separated by `sep`, each finite, every one of them; false otherwise.
bool parseNumbers(const std::string& text, char sep, std::vector<double>& out) {
  out.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t end = std::min(text.find(sep, start), text.size());
    const char* b = text.data() + start;
    const char* e = text.data() + end;
    double v = 0;
    auto [ptr, ec] = std::from_chars(b, e, v);
    if (b == e || ec != std::errc() || ptr != e || !std::isfinite(v)) return false;
    out.push_back(v);
    if (end == text.size()) return true;
    start = end + 1;
  }
}

}  // namespace

void addClipOptions(CLI::App& app, ClipText& text) {
  app.add_option("--crop", text.crop,
                 "crop box X0:X1,Y0:Y1,Z0:Z1, fractions 0..1 of the volume's extent per axis (docs/rendering-model.md section 8)");
  app.add_option("--clip-plane", text.planes,
                 "clip plane NX,NY,NZ,D keeping dot(n, p) + D >= 0: normal in world axes, D in world units (mm) from the "
                 "volume's centre; repeatable, up to 6");
}

void applyClipText(Settings& s, const ClipText& text) {
  ClipRegion r;
  if (!text.crop.empty()) {
    const std::string bad = "--crop must be X0:X1,Y0:Y1,Z0:Z1 with 0 <= X0 < X1 <= 1 on each axis (fractions of the volume's extent), got '" +
                            escapeForMessage(text.crop) + "'";
    std::vector<double> axes;
    std::size_t start = 0;
    for (int a = 0; a < 3; ++a) {
      const std::size_t end = a < 2 ? text.crop.find(',', start) : text.crop.size();
      if (end == std::string::npos) throw Error(bad);
      std::vector<double> v;
      if (!parseNumbers(text.crop.substr(start, end - start), ':', v) || v.size() != 2 || !(v[0] >= 0 && v[0] < v[1] && v[1] <= 1))
        throw Error(bad);
      r.lo[a] = v[0];
      r.hi[a] = v[1];
      start = end + 1;
    }
  }
  if (text.planes.size() > static_cast<std::size_t>(ClipRegion::kMaxPlanes))
    throw Error("--clip-plane: at most " + std::to_string(ClipRegion::kMaxPlanes) + " planes, got " + std::to_string(text.planes.size()));
  for (const std::string& t : text.planes) {
    std::vector<double> v;
    const std::string bad = "--clip-plane must be NX,NY,NZ,D (four finite numbers, a non-zero normal), got '" + escapeForMessage(t) + "'";
    if (!parseNumbers(t, ',', v) || v.size() != 4 || !(std::abs(v[3]) <= 1e12)) throw Error(bad);
    ClipPlane& p = r.planes[r.planeCount++];
    try {
      p.normal = unitNormal({v[0], v[1], v[2]});
    } catch (const Error&) {
      throw Error(bad);
    }
    p.d = v[3];
  }
  validateClipRegion(r, "--crop / --clip-plane");
  s.clip = r;
}

std::string defaultTransferFunction(const std::string& spec) {
  std::string name = spec.rfind("builtin:", 0) == 0 ? spec.substr(8) : stripFormatExtension(std::filesystem::path(spec).filename().string());
  for (auto& p : TransferFunction::presetNames())
    if (p == name) return p;
  if (name.rfind("phantom", 0) == 0) return "ct-bone";
  // The MRI heads the project ships with (Colin27 and VolPack's brainsmall).
  for (const char* mri : {"ch2", "brainsmall"})
    if (name.rfind(mri, 0) == 0) return "mri-brain";
  return "grey-ramp";
}

}  // namespace tcvol
