#include "io/settings_json.h"

#include <iterator>
#include <type_traits>
#include <vector>

#include "renderer/fast_renderer.h"  // resolveThreads

namespace tcvol {

namespace {

template <class T>
nlohmann::json value(const T& v) {
  if constexpr (std::is_same_v<T, RenderMode>) return renderModeName(v);
  else if constexpr (std::is_same_v<T, Schedule>) return scheduleName(v);
  else if constexpr (std::is_same_v<T, StereoMode>) return stereoModeName(v);
  else if constexpr (std::is_array_v<T>) return nlohmann::json(std::vector<double>(std::begin(v), std::end(v)));
  else return v;
}

}  // namespace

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
          {"predicted_ms", f.predictedMs},
          {"samples", f.samples},
          {"samples_needed", f.samplesNeeded},
          {"viable_pixels", f.viablePixels},
          {"cast_pixels", f.castPixels},
          {"boundary_cells", f.boundaryCells},
          {"level", f.level}};
}

}  // namespace tcvol
