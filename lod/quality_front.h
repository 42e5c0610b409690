#pragma once
// The speed-against-error front the controller chooses from: candidate settings, each with
// its expected error, ordered best first. The default front is every level x a few steps x
// a few image sample distances, ranked by a heuristic error model (docs/lod.md); a measured
// front (the bench writes one) keeps the order it was measured in.
#include <istream>
#include <string>
#include <utility>
#include <vector>

#include "lod/lod_renderer.h"

namespace tcvol {

struct Candidate {
  int level = 0;
  double step = 0.5;       // in units of the level's L0
  double ert = 0.99;  // Settings().ert
  double downsample = 1;   // image sample distance (pixels)
  int imageRegion = 1;     // adaptive image sampling (Settings.imageRegion; 1: off)
  double colorThreshold = 0;
  double expectedError = 0;  // lower is better; units of the front (heuristic: voxels of blur)

  // These settings applied to `base` (which gives camera, size, threads, shading...).
  LodFrame apply(const Settings& base) const;
  bool sameSettings(const Candidate& o) const;
};

// Errors measured at calibration (RMSE against the full-quality frame of the same view),
// from which a candidate's expected error is interpolated: the levels at full image sampling,
// coarser image sampling at level 0 (by pixel size in voxels, so that zoom moves along it),
// and a coarser step. The parts add in quadrature.
struct MeasuredErrors {
  bool valid = false;
  std::vector<std::pair<double, double>> level;  // (spacing ratio, RMSE), from (1, 0)
  std::vector<std::pair<double, double>> image;  // (pixel size in original voxels, RMSE), from (p, 0)
  double stepRatio = 2, stepError = 0;           // RMSE of step x stepRatio at level 0
  double defaultStep = 0.4;
  double eval(const Candidate& c, double spacingRatio, double pixelVoxels) const;
};

struct QualityFront {
  std::vector<Candidate> candidates;  // best (lowest expected error) first
  bool measured = false;              // false: ranked at each view (errors or heuristicError)
  MeasuredErrors errors;              // from calibration; heuristicError while not valid

  // levels x steps {1, 1.5, 2, 2.5} x the default step x downsample {1, 1.25, 1.5, 2, 2.5, 3,
  // 4, 6, 8}; the first candidate is level 0 at the default step, downsample 1: the default
  // full-quality frame.
  static QualityFront defaultFront(const std::vector<LevelInfo>& levels);
  // Heuristic blur, in original voxels, combined in quadrature: the level's voxel weighted
  // 1.5 (its prefilter and coarser trilinear reconstruction), the image sample distance in
  // voxels, and the world step. pixelVoxels: one full-image pixel in original voxels.
  static double heuristicError(const Candidate& c, double spacingRatio, double pixelVoxels);
  // The share of level 0's visible surface a level keeps for the current TF: its boundary
  // cells times r^2 over level 0's, at most 1. Thin features blurred below the TF's range
  // vanish from coarse levels; a level that lost all of them (0 cells) is useless.
  static double levelContent(const std::vector<LevelInfo>& levels, int level);
  // Recomputes the expected errors for this view and sorts (stable; no-op when measured):
  // the measured errors if valid, else heuristicError / content^2; infinite for a level that
  // shows nothing level 0 shows.
  void rank(const std::vector<LevelInfo>& levels, double pixelVoxels);

  // Text: one candidate a line "level step ert downsample imageRegion colorThreshold error",
  // '#' comments; the order of the file is kept. Throws Error with file:line on bad input.
  static QualityFront parse(std::istream& in, const std::string& source);
  static QualityFront load(const std::string& path);
  void save(const std::string& path) const;
};

}  // namespace tcvol
