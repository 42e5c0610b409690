#include "bench/peers.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "renderer/error.h"

namespace tcvol::bench {
namespace fs = std::filesystem;

std::string shellQuote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

namespace {

std::string tail(const std::string& path, std::size_t maxChars = 600) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  if (s.size() > maxChars) s = "..." + s.substr(s.size() - maxChars);
  for (auto& c : s)
    if (c == '\n') c = ' ';
  return s;
}

bool runLogged(const std::string& cmd, const std::string& log) {
  const std::string full = cmd + " > " + shellQuote(log) + " 2>&1";
  return std::system(full.c_str()) == 0;
}

std::string saveList(const std::vector<int>& save) {
  std::string s;
  for (int i : save) {
    if (!s.empty()) s += ',';
    s += std::to_string(i);
  }
  return s;
}

// stats.json and view_NNN.pfm from a peer's work folder.
void readPeerOutput(const std::string& dir, const std::vector<int>& save, PeerOutput& out) {
  std::ifstream in(fs::path(dir) / "stats.json");
  if (!in) throw Error("no stats.json in " + dir);
  nlohmann::json j = nlohmann::json::parse(in);
  out.medianMs = j.at("median_ms").get<double>();
  out.p90Ms = j.at("p90_ms").get<double>();
  out.preprocessMs = j.value("preprocess_ms", 0.0);
  out.threads = j.value("threads", 1);
  out.imageBits = j.value("image_bits", 8);
  for (int i : save) {
    char name[32];
    std::snprintf(name, sizeof(name), "view_%03d.pfm", i);
    out.images[i] = readPfm((fs::path(dir) / name).string());
  }
  out.ran = true;
}

}  // namespace

std::string findVolpackPeer(const std::string& configured) {
  std::error_code ec;
  if (!configured.empty()) return fs::is_regular_file(configured, ec) ? configured : "";
#ifdef TCVOL_PEER_VOLPACK
  if (fs::is_regular_file(TCVOL_PEER_VOLPACK, ec)) return TCVOL_PEER_VOLPACK;
#endif
  return "";
}

std::string findVtkPython(const std::string& configured) {
  std::vector<std::string> candidates;
  if (!configured.empty()) candidates.push_back(configured);
  else {
    if (const char* e = std::getenv("TCVOL_PYTHON")) candidates.push_back(e);
    candidates.push_back("/usr/bin/python3");  // Debian's, where python3-vtk9 lives
    candidates.push_back("python3");
  }
  for (auto& py : candidates) {
    const std::string cmd = shellQuote(py) + " -c 'import vtk' > /dev/null 2>&1";
    if (std::system(cmd.c_str()) == 0) return py;
  }
  return "";
}

std::string vtkPeerScript() { return std::string(TCVOL_BENCH_SOURCE_DIR) + "/vtk_peer.py"; }

PeerOutput runVolpackPeer(const std::string& exe, const std::string& volumeSpec, const std::string& tfSpec, int width,
                          int height, double elevation, int views, const std::vector<int>& save, bool shading, double ert,
                          const std::string& workDir) {
  PeerOutput out;
  fs::create_directories(workDir);
  char num[64];
  std::snprintf(num, sizeof(num), "%g", elevation);
  std::string cmd = shellQuote(exe) + " --volume " + shellQuote(volumeSpec) + " --tf " + shellQuote(tfSpec) + " --size " +
                    std::to_string(width) + "x" + std::to_string(height) + " --elevation " + num + " --views " +
                    std::to_string(views) + " --save " + saveList(save) + " --out " + shellQuote(workDir) + " --stats " +
                    shellQuote((fs::path(workDir) / "stats.json").string());
  std::snprintf(num, sizeof(num), "%.17g", ert);
  cmd += std::string(" --ert ") + num + (shading ? " --shading" : "");
  const std::string log = (fs::path(workDir) / "log.txt").string();
  if (!runLogged(cmd, log)) {
    out.note = "tcvol-peer-volpack failed: " + tail(log);
    return out;
  }
  try {
    readPeerOutput(workDir, save, out);
  } catch (const std::exception& e) {
    out.ran = false;
    out.note = std::string("tcvol-peer-volpack output unreadable: ") + e.what();
  }
  return out;
}

PeerOutput runVtkPeer(const std::string& python, const Grid& grid, const TransferFunction& tf, int width, int height,
                      const std::vector<CameraParams>& orbit, const std::vector<int>& save, bool shading, double stepL0,
                      int threads, const std::string& workDir) {
  PeerOutput out;
  fs::create_directories(workDir);
  const fs::path raw = fs::path(workDir) / "volume.f32";
  {
    std::ofstream f(raw, std::ios::binary);
    std::vector<float> v(grid.voxelCount());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = grid.value(i);
    f.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(float)));
    if (!f) throw Error("cannot write " + raw.string());
  }
  nlohmann::json scene;
  scene["volume"] = {{"path", raw.string()},
                     {"dims", {grid.nx, grid.ny, grid.nz}},
                     {"spacing", {grid.spacing.x, grid.spacing.y, grid.spacing.z}},
                     {"origin", {grid.origin().x, grid.origin().y, grid.origin().z}},
                     {"type", "float32"},
                     {"order", "x fastest"}};
  nlohmann::json pts = nlohmann::json::array();
  for (auto& p : tf.points()) pts.push_back({p.v, p.r, p.g, p.b, p.a});
  scene["tf"] = pts;
  const double L0 = std::min({grid.spacing.x, grid.spacing.y, grid.spacing.z});
  scene["width"] = width;
  scene["height"] = height;
  scene["shading"] = shading;
  scene["sample_distance"] = stepL0 * L0;
  scene["opacity_unit_distance"] = L0;
  scene["threads"] = threads;
  scene["save"] = save;
  nlohmann::json views = nlohmann::json::array();
  for (std::size_t i = 0; i < orbit.size(); ++i) {
    Camera c = Camera::make(orbit[i], grid.halfExtent(), width, height);
    views.push_back({{"azimuth", orbit[i].azimuth},
                     {"elevation", orbit[i].elevation},
                     {"u", {c.u.x, c.u.y, c.u.z}},
                     {"v", {c.v.x, c.v.y, c.v.z}},
                     {"d", {c.d.x, c.d.y, c.d.z}},
                     {"scale", c.scale}});
  }
  scene["views"] = views;
  scene["diagonal"] = 2 * std::sqrt(grid.halfExtent().x * grid.halfExtent().x + grid.halfExtent().y * grid.halfExtent().y +
                                    grid.halfExtent().z * grid.halfExtent().z);
  const std::string scenePath = (fs::path(workDir) / "scene.json").string();
  {
    std::ofstream f(scenePath);
    f << scene.dump(1) << '\n';
  }
  std::error_code ec;
  const bool xvfb = fs::exists("/usr/bin/xvfb-run", ec) || std::system("command -v xvfb-run > /dev/null 2>&1") == 0;
  std::string cmd = (xvfb ? std::string("xvfb-run -a ") : std::string()) + shellQuote(python) + " " +
                    shellQuote(vtkPeerScript()) + " --scene " + shellQuote(scenePath) + " --out " + shellQuote(workDir);
  const std::string log = (fs::path(workDir) / "log.txt").string();
  if (!runLogged(cmd, log)) {
    out.note = std::string("vtk_peer.py failed") + (xvfb ? "" : " (no xvfb-run)") + ": " + tail(log);
    return out;
  }
  try {
    readPeerOutput(workDir, save, out);
  } catch (const std::exception& e) {
    out.ran = false;
    out.note = std::string("vtk_peer.py output unreadable: ") + e.what();
  }
  return out;
}

}  // namespace tcvol::bench
