#include "lod/camera_path.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "renderer/error.h"

namespace tcvol {

CameraPath CameraPath::parse(std::istream& in, const std::string& source) {
  CameraPath p;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (auto h = line.find('#'); h != std::string::npos) line.erase(h);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::istringstream ls(line);
    CameraParams c;
    std::string extra;
    if (!(ls >> c.azimuth >> c.elevation >> c.roll >> c.zoom >> c.panX >> c.panY) || (ls >> extra))
      throw Error(source + ":" + std::to_string(n) + ": expected 'azimuth elevation roll zoom panX panY'");
    for (double v : {c.azimuth, c.elevation, c.roll, c.zoom, c.panX, c.panY})
      if (!std::isfinite(v)) throw Error(source + ":" + std::to_string(n) + ": values must be finite");
    if (!(c.zoom > 0)) throw Error(source + ":" + std::to_string(n) + ": zoom must be > 0");
    p.frames.push_back(c);
  }
  if (p.frames.empty()) throw Error(source + ": no frames in the camera path");
  return p;
}

CameraPath CameraPath::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot open camera path '" + path + "'");
  return parse(in, path);
}

CameraPath CameraPath::fromSpec(const std::string& spec) {
  std::filesystem::path p(spec);
  if (!std::filesystem::exists(p) && !p.has_parent_path()) {
    std::filesystem::path asset = std::filesystem::path(TCVOL_ASSET_DIR) / "paths" / p;
    if (std::filesystem::exists(asset)) return load(asset.string());
    for (const char* ext : {".path", ".txt"})
      if (!p.has_extension() && std::filesystem::exists(asset.string() + ext)) return load(asset.string() + ext);
  }
  return load(spec);
}

void CameraPath::save(const std::string& path) const {
  std::ofstream out(path);
  out << "# azimuth elevation roll zoom panX panY\n" << std::setprecision(17);
  for (const auto& c : frames)
    out << c.azimuth << ' ' << c.elevation << ' ' << c.roll << ' ' << c.zoom << ' ' << c.panX << ' ' << c.panY << '\n';
  if (!out) throw Error("cannot write camera path '" + path + "'");
}

CameraPath CameraPath::orbit(int frames, double elevation, double zoom) {
  if (frames < 1) throw Error("an orbit needs at least one frame");
  CameraPath p;
  for (int f = 0; f < frames; ++f) {
    CameraParams c;
    c.azimuth = 360.0 * f / frames;
    c.elevation = elevation;
    c.zoom = zoom;
    p.frames.push_back(c);
  }
  return p;
}

}  // namespace tcvol
