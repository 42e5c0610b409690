#pragma once
// Recorded camera paths (assets/paths/*.path): one frame a line,
//   azimuth elevation roll zoom panX panY
// (degrees, degrees, degrees, zoom factor > 0, pixels, pixels; CameraParams' meaning), with
// '#' starting a comment and blank lines ignored. The viewer writes the same format.
#include <istream>
#include <string>
#include <vector>

#include "renderer/camera.h"

namespace tcvol {

struct CameraPath {
  std::vector<CameraParams> frames;

  // Throws Error naming source:line for a malformed or non-finite line, a zoom <= 0, or a
  // path without frames.
  static CameraPath parse(std::istream& in, const std::string& source);
  static CameraPath load(const std::string& path);
  // A path file name without a directory ("orbit.path") is looked up in assets/paths.
  static CameraPath fromSpec(const std::string& spec);
  void save(const std::string& path) const;

  // A full turn of azimuth in `frames` steps at a fixed elevation (for tests and defaults).
  static CameraPath orbit(int frames, double elevation = 20, double zoom = 1);
};

}  // namespace tcvol
