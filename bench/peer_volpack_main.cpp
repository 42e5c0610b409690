// tcvol-peer-volpack: renders our scene with VolPack's shear-warp over the bench orbit, on one
// thread, and writes PFM images in our camera convention plus the frame times as JSON. Run by
// `tcvol bench --peers`; usable alone (see bench/README.md).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "bench/orbit.h"
#include "bench/volpack_renderer.h"
#include "io/volume_io.h"
#include "renderer/error.h"
#include "renderer/image.h"
#include "renderer/transfer_function.h"

namespace {

std::vector<int> parseIndexList(const std::string& text) {
  std::vector<int> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    if (!item.empty()) out.push_back(std::stoi(item));
  return out;
}

int run(int argc, char** argv) {
  CLI::App app{"tcvol-peer-volpack: the bench orbit rendered by VolPack (shear-warp), for comparison"};
  std::string volume, tfSpec = "grey-ramp", size = "256x256", outDir, statsPath, save;
  double elevation = 20, ert = 0.99;
  int views = 36;
  bool shading = false;
  app.add_option("--volume,-v", volume, "volume file or builtin:NAME")->required();
  app.add_option("--tf", tfSpec, "transfer function file or preset name");
  app.add_option("--size", size, "image size WxH");
  app.add_option("--elevation", elevation, "orbit elevation (degrees)");
  app.add_option("--views", views, "orbit views (azimuth i * 360 / views)")->check(CLI::Range(1, 3600));
  app.add_option("--ert", ert, "VolPack's maximum ray opacity (early termination)")->check(CLI::Range(1e-6, 1.0));
  app.add_flag("--shading", shading, "head-light Phong shading matched to the contract");
  app.add_option("--out", outDir, "folder for view_NNN.pfm images");
  app.add_option("--save", save, "comma-separated view indices to write (default: all)");
  app.add_option("--stats", statsPath, "frame times as JSON");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  int W = 0, H = 0;
  char x = 0;
  std::istringstream sz(size);
  if (!(sz >> W >> x >> H) || x != 'x' || W < 1 || H < 1 || W > 8192 || H > 8192)
    throw tcvol::Error("--size must be WxH, got '" + size + "'");

  tcvol::Volume vol = tcvol::loadVolume(volume);
  tcvol::TransferFunction tf = tcvol::TransferFunction::fromSpec(tfSpec);
  tcvol::VolpackRenderer vp(vol, tf, shading, ert);

  std::vector<int> saveIdx = save.empty() ? std::vector<int>{} : parseIndexList(save);
  auto wanted = [&](int i) {
    if (save.empty()) return true;
    for (int s : saveIdx)
      if (s == i) return true;
    return false;
  };
  if (!outDir.empty()) std::filesystem::create_directories(outDir);

  auto orbit = tcvol::bench::orbitViews(views, elevation);
  tcvol::Image img;
  {  // warm-up frame (first-touch allocations inside VolPack)
    tcvol::Camera cam = tcvol::Camera::make(orbit[0], vol.halfExtent(), W, H);
    vp.render(cam, img);
  }
  nlohmann::json frames = nlohmann::json::array();
  std::vector<double> ms;
  for (int i = 0; i < views; ++i) {
    tcvol::Camera cam = tcvol::Camera::make(orbit[i], vol.halfExtent(), W, H);
    double shadeMs = 0;
    const double t = vp.render(cam, img, &shadeMs);
    ms.push_back(t);
    frames.push_back({{"view", i}, {"azimuth", orbit[i].azimuth}, {"elevation", orbit[i].elevation}, {"ms", t}, {"shade_ms", shadeMs}});
    if (!outDir.empty() && wanted(i)) {
      char name[32];
      std::snprintf(name, sizeof(name), "view_%03d.pfm", i);
      tcvol::writePfm(img, (std::filesystem::path(outDir) / name).string());
    }
  }
  const double med = tcvol::median(ms), p90 = tcvol::quantile(ms, 0.9);
  if (!statsPath.empty()) {
    nlohmann::json j = {{"peer", "volpack"},
                        {"volume", volume},
                        {"tf", tfSpec},
                        {"width", W},
                        {"height", H},
                        {"shading", shading},
                        {"ert", ert},
                        {"threads", 1},
                        {"image_bits", 8},
                        {"preprocess_ms", vp.preprocessMs()},
                        {"median_ms", med},
                        {"p90_ms", p90},
                        {"frames", frames}};
    std::ofstream out(statsPath);
    out << j.dump(2) << '\n';
    if (!out) throw tcvol::Error("cannot write '" + statsPath + "'");
  }
  std::printf("volpack: %s %dx%d %s: preprocessing %.1f ms, median %.2f ms, p90 %.2f ms over %d views\n", volume.c_str(), W, H,
              shading ? "shaded" : "unshaded", vp.preprocessMs(), med, p90, views);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tcvol-peer-volpack: error: %s\n", e.what());
    return 1;
  }
}
