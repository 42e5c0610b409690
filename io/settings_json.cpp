#include "io/settings_json.h"

#include <iterator>
#include <type_traits>
#include <vector>

#include "renderer/error.h"
#include "renderer/fast_renderer.h"  // resolveThreads
#include "renderer/input_file.h"     // escapeForMessage

namespace tcvol {

namespace {

template <class T>
nlohmann::json value(const T& v) {
  if constexpr (std::is_same_v<T, RenderMode>) return renderModeName(v);
  else if constexpr (std::is_same_v<T, Schedule>) return scheduleName(v);
  else if constexpr (std::is_same_v<T, StereoMode>) return stereoModeName(v);
  else if constexpr (std::is_same_v<T, Composite>) return compositeName(v);
  else if constexpr (std::is_same_v<T, ClipRegion>) return clipRegionJson(v);
  else if constexpr (std::is_array_v<T>) return nlohmann::json(std::vector<double>(std::begin(v), std::end(v)));
  else return v;
}

std::vector<double> numbers(const nlohmann::json& j, std::size_t n, const char* what) {
  if (!j.is_array() || j.size() != n) throw Error(std::string(what) + " must be an array of " + std::to_string(n) + " numbers");
  std::vector<double> out;
  for (const auto& x : j) {
    if (!x.is_number()) throw Error(std::string(what) + " must be an array of " + std::to_string(n) + " numbers");
    out.push_back(x.get<double>());
  }
  return out;
}

}  // namespace

nlohmann::json clipRegionJson(const ClipRegion& r) {
  nlohmann::json planes = nlohmann::json::array();
  for (int k = 0; k < r.planeCount; ++k) {
    const ClipPlane& p = r.planes[k];
    planes.push_back({p.normal.x, p.normal.y, p.normal.z, p.d});
  }
  return {{"lo", {r.lo.x, r.lo.y, r.lo.z}}, {"hi", {r.hi.x, r.hi.y, r.hi.z}}, {"planes", planes}};
}

ClipRegion parseClipRegionJson(const nlohmann::json& j) {
  if (!j.is_object()) throw Error("must be an object with lo, hi and planes");
  for (auto it = j.begin(); it != j.end(); ++it)
    if (it.key() != "lo" && it.key() != "hi" && it.key() != "planes") throw Error("unknown key '" + escapeForMessage(it.key()) + "'");
  for (const char* k : {"lo", "hi", "planes"})
    if (!j.contains(k)) throw Error(std::string(k) + " missing");
  ClipRegion r;
  const std::vector<double> lo = numbers(j["lo"], 3, "lo"), hi = numbers(j["hi"], 3, "hi");
  r.lo = {lo[0], lo[1], lo[2]};
  r.hi = {hi[0], hi[1], hi[2]};
  const nlohmann::json& planes = j["planes"];
  if (!planes.is_array() || planes.size() > ClipRegion::kMaxPlanes)
    throw Error("planes must be an array of at most " + std::to_string(ClipRegion::kMaxPlanes) + " [nx, ny, nz, d]");
  for (const auto& p : planes) {
    const std::vector<double> v = numbers(p, 4, "every plane");
    ClipPlane& pl = r.planes[r.planeCount++];
    pl.normal = unitNormal({v[0], v[1], v[2]});
    pl.d = v[3];
  }
  validateClipRegion(r, "the clip region");
  return r;
}

nlohmann::json settingsJson(const Settings& s) {
  nlohmann::json j = nlohmann::json::object();
  forEachSettingsField(s, [&](const char* name, const auto& v, unsigned) { j[name] = value(v); });
  // As rendered: the step and thread count actually used; the reference never stops early.
  j["step"] = s.effectiveStep();
  j["ert"] = s.mode == RenderMode::Reference ? 1.0 : s.ert;
  j["threads"] = resolveThreads(s.threads);
  return j;
}

nlohmann::json frameJson(const FrameStats& f) {
  return {{"ms", f.ms},
          {"classify_ms", f.classifyMs},
          {"projection_ms", f.projectionMs},
          {"traversal_ms", f.traversalMs},
          {"traversal_busy_ms", f.traversalBusyMs},
          {"predicted_ms", f.predictedMs},
          {"samples", f.samples},
          {"samples_needed", f.samplesNeeded},
          {"viable_pixels", f.viablePixels},
          {"cast_pixels", f.castPixels},
          {"boundary_cells", f.boundaryCells},
          {"level", f.level}};
}

}  // namespace tcvol
