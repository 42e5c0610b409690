#include "io/settings_json.h"

#include "renderer/fast_renderer.h"  // resolveThreads

namespace tcvol {

nlohmann::json settingsJson(const Settings& s) {
  return {{"width", s.width},
          {"height", s.height},
          {"azimuth", s.camera.azimuth},
          {"elevation", s.camera.elevation},
          {"roll", s.camera.roll},
          {"zoom", s.camera.zoom},
          {"pan_x", s.camera.panX},
          {"pan_y", s.camera.panY},
          {"shading", s.shading},
          {"mode", renderModeName(s.mode)},
          {"step", s.effectiveStep()},
          {"ert", s.mode == RenderMode::Reference ? 1.0 : s.ert},
          {"threads", resolveThreads(s.threads)},
          {"optimal_interpolation", s.optimalInterpolation},
          {"adaptive_depth", s.adaptiveDepth},
          {"density_threshold", s.densityThreshold},
          {"image_region", s.imageRegion},
          {"color_threshold", s.colorThreshold},
          {"empty_skip", s.emptySkip},
          {"simd", s.simd},
          {"schedule", scheduleName(s.schedule)},
          {"level", s.level},
          {"budget_ms", s.budgetMs},
          {"lod_scale", s.lodScale},
          {"stereo", stereoModeName(s.stereo)},
          {"eye_separation", s.eyeSeparation}};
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
