#include "io/camera_path.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "renderer/atomic_file.h"
#include "renderer/error.h"
#include "renderer/input_file.h"

namespace tcvol {

CameraPath CameraPath::parse(std::istream& in, const std::string& source) {
  CameraPath path;
  std::string line;
  for (int lineNo = 1; getLineLimited(in, line, source, lineNo); ++lineNo) {
    if (path.frames.size() >= 10000000) throw Error(source + ":" + std::to_string(lineNo) + ": more than 10^7 cameras");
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
    if (!(p.zoom >= kMinZoom && p.zoom <= kMaxZoom))
      throw Error(source + ":" + std::to_string(lineNo) + ": zoom must lie in [" + shortNumber(kMinZoom) + ", " +
                  shortNumber(kMaxZoom) + "], got " + shortNumber(p.zoom));
    for (double v : {p.azimuth, p.elevation, p.roll, p.panX, p.panY})
      if (std::abs(v) > kMaxCameraValue)
        throw Error(source + ":" + std::to_string(lineNo) + ": angles and pan must lie within +-" + shortNumber(kMaxCameraValue) +
                    ", got " + shortNumber(v));
    path.frames.push_back(p);
  }
  if (path.frames.empty()) throw Error(source + ": no camera in the path");
  return path;
}

CameraPath CameraPath::load(const std::string& file) {
  requireRegularFile(file, "camera path");
  std::ifstream in(file);
  if (!in) throw Error("cannot open camera path '" + file + "'");
  return parse(in, file);
}

void CameraPath::save(const std::string& file, const std::string& comment) const {
  writeFileAtomically(file, text(comment));
}

std::string CameraPath::text(const std::string& comment) const {
  std::string out = "# tcvol camera path: azimuth elevation roll zoom panX panY (degrees, pixels)\n";
  if (!comment.empty()) out += "# " + comment + '\n';
  char buf[256];
  for (const auto& p : frames) {
    std::snprintf(buf, sizeof buf, "%.6g %.6g %.6g %.6g %.6g %.6g\n", p.azimuth, p.elevation, p.roll, p.zoom, p.panX, p.panY);
    out += buf;
  }
  return out;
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
  for (int f = 0; f < frames; ++f) path.frames.push_back(orbitView(start, degrees, f, frames));
  return path;
}

}  // namespace tcvol
