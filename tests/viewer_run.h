#pragma once
// Running `tcvol view --headless` from a test: the screenshot, the state JSON and the log of
// one run in the test output folder, and the image helpers the viewer tests share.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <glm/vec2.hpp>
#include <nlohmann/json.hpp>

#include "renderer/image.h"
#include "tests/test_util.h"

namespace tcvol::test {

// The size every screenshot test uses (and scripts/update-golden.sh): small and quick.
inline constexpr const char* kViewSize = "480x320";

struct ViewRun {
  int rc = -1;
  Image shot;
  nlohmann::json state;
  std::string log;
};

inline std::string readText(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs the viewer headless with `events` (may be empty) and extra arguments, in the test
// output folder (screenshots the viewer names itself land there).
// `env`: variables set for the run (by default the viewer's state folder, where it keeps its
// recent files, is a fresh one of this run in the test output folder, never the user's).
inline ViewRun runView(const std::string& name, const std::string& events, const std::string& extra = "",
                       const std::string& size = kViewSize, const std::string& env = "") {
  namespace fs = std::filesystem;
  const fs::path dir = outputDir();
  const fs::path png = dir / (name + ".png"), state = dir / (name + ".json"), log = dir / (name + ".log");
  fs::remove(png);
  fs::remove(state);
  const fs::path xdg = dir / (name + ".xdg-state");  // each run starts with no recent files
  fs::remove_all(xdg);
  const std::string vars = env.empty() ? "XDG_STATE_HOME='" + xdg.string() + "' " : env;
  std::string cmd = "cd '" + dir.string() + "' && " + vars + "'" + std::string(TCVOL_BINARY) + "' view --headless --size " + size +
                    " --screenshot '" + png.string() + "' --state '" + state.string() + "' " + extra;
  if (!events.empty()) {
    const fs::path ev = dir / (name + ".events");
    std::ofstream(ev) << events;
    cmd += " --events '" + ev.string() + "'";
  }
  cmd += " > '" + log.string() + "' 2>&1";
  ViewRun r;
  const int status = std::system(cmd.c_str());
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.log = readText(log);
  if (r.rc == 0) {
    r.shot = readPng(png.string());
    r.state = nlohmann::json::parse(readText(state));
  }
  return r;
}

// The part of `img` inside a widget rectangle of the state file ([x0, y0, x1, y1]).
inline Image crop(const Image& img, const nlohmann::json& rect) {
  const int x0 = static_cast<int>(std::ceil(rect[0].get<double>())), y0 = static_cast<int>(std::ceil(rect[1].get<double>()));
  const int x1 = std::min(img.width, static_cast<int>(rect[2].get<double>()));
  const int y1 = std::min(img.height, static_cast<int>(rect[3].get<double>()));
  Image out(std::max(0, x1 - x0), std::max(0, y1 - y0));
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < 4; ++c) out.pixel(x, y)[c] = img.pixel(x0 + x, y0 + y)[c];
  return out;
}

// Brightness-weighted centre of an image.
inline glm::dvec2 centroid(const Image& img) {
  double sx = 0, sy = 0, sw = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const float* p = img.pixel(x, y);
      const double w = p[0] + p[1] + p[2];
      sx += w * x;
      sy += w * y;
      sw += w;
    }
  return sw > 0 ? glm::dvec2(sx / sw, sy / sw) : glm::dvec2(-1, -1);
}

}  // namespace tcvol::test
