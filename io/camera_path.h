#pragma once
// Camera paths: one camera a frame, recorded in the viewer and replayed by the viewer and
// the benches (tcvol bench-budget). Text format (docs/viewer.md): one line per frame,
//   azimuth elevation roll zoom panX panY
// angles in degrees, zoom > 0, pan in pixels of the image the path was recorded at;
// '#' starts a comment, blank lines are ignored.
#include <istream>
#include <string>
#include <vector>

#include "renderer/camera.h"

namespace tcvol {

struct CameraPath {
  std::vector<CameraParams> frames;

  // Throws Error naming `source` and the line for a malformed line.
  static CameraPath parse(std::istream& in, const std::string& source);
  static CameraPath load(const std::string& path);
  // All or nothing (renderer/atomic_file.h): a failure leaves no partial path.
  void save(const std::string& path, const std::string& comment = "") const;
  std::string text(const std::string& comment = "") const;  // the file's contents
  // An orbit of `frames` frames, `degrees` of azimuth in all, from `start`.
  static CameraPath orbit(const CameraParams& start, int frames, double degrees);
  // A file, or a name in assets/paths ("orbit", "orbit.path", "sixdof.path").
  static CameraPath fromSpec(const std::string& spec);
};

}  // namespace tcvol
