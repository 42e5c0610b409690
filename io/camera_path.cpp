#include "io/camera_path.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "renderer/error.h"

namespace tcvol {

CameraPath CameraPath::parse(std::istream& in, const std::string& source) {
  CameraPath path;
  std::string line;
  for (int lineNo = 1; std::getline(in, line); ++lineNo) {
    if (auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream ls(line);
    CameraParams p;
    std::string extra;
    if (!(ls >> p.azimuth)) {
      ls.clear();
      if (ls >> extra) throw Error(source + ":" + std::to_string(lineNo) + ": expected 'azimuth elevation roll zoom panX panY'");
      continue;  // blank or comment
    }
    if (!(ls >> p.elevation >> p.roll >> p.zoom >> p.panX >> p.panY) || (ls >> extra))
      throw Error(source + ":" + std::to_string(lineNo) + ": expected 6 numbers 'azimuth elevation roll zoom panX panY'");
    for (double v : {p.azimuth, p.elevation, p.roll, p.zoom, p.panX, p.panY})
      if (!std::isfinite(v)) throw Error(source + ":" + std::to_string(lineNo) + ": values must be finite");
    if (p.zoom <= 0) throw Error(source + ":" + std::to_string(lineNo) + ": zoom must be > 0");
    path.frames.push_back(p);
  }
  if (path.frames.empty()) throw Error(source + ": no camera in the path");
  return path;
}

CameraPath CameraPath::load(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw Error("cannot open camera path '" + file + "'");
  return parse(in, file);
}

void CameraPath::save(const std::string& file, const std::string& comment) const {
  const std::string tmp = file + ".tcvol-tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw Error("cannot write camera path '" + file + "'");
    out << "# tcvol camera path: azimuth elevation roll zoom panX panY (degrees, pixels)\n";
    if (!comment.empty()) out << "# " << comment << '\n';
    char buf[256];
    for (const auto& p : frames) {
      std::snprintf(buf, sizeof buf, "%.6g %.6g %.6g %.6g %.6g %.6g\n", p.azimuth, p.elevation, p.roll, p.zoom, p.panX, p.panY);
      out << buf;
    }
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(tmp);
      throw Error("cannot write camera path '" + file + "'");
    }
  }
  std::filesystem::rename(tmp, file);
}

CameraPath CameraPath::fromSpec(const std::string& spec) {
  namespace fs = std::filesystem;
  const fs::path p(spec);
  if (!fs::exists(p) && !p.has_parent_path()) {
    const fs::path asset = fs::path(TCVOL_ASSET_DIR) / "paths" / p;
    if (fs::exists(asset)) return load(asset.string());
    if (!p.has_extension() && fs::exists(asset.string() + ".path")) return load(asset.string() + ".path");
  }
  return load(spec);
}

CameraPath CameraPath::orbit(const CameraParams& start, int frames, double degrees) {
  CameraPath path;
  for (int f = 0; f < frames; ++f) {
    CameraParams p = start;
    p.azimuth = start.azimuth + degrees * f / frames;
    path.frames.push_back(p);
  }
  return path;
}

}  // namespace tcvol
