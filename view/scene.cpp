#include "view/scene.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "renderer/image.h"
#include "view/orientation.h"

namespace tcvol {

void applyWindowOptions(Volume& vol, const SceneOptions& opt, double dataMin, double dataMax) {
  if (!opt.window.empty()) {
    double lo, hi;
    char c = 0, extra = 0;
    std::istringstream in(opt.window);
    if (!(in >> lo >> c >> hi) || c != ',' || (in >> extra)) throw Error("--window must be LO,HI, got '" + opt.window + "'");
    vol.setWindow(lo, hi);
  } else if (opt.dataWindow && dataMax > dataMin) {
    vol.setWindow(dataMin, dataMax);
  }
}

Scene loadScene(const SceneOptions& opt) {
  Scene s;
  s.volumeSpec = opt.volume;
  s.volume = loadVolume(opt.volume, opt.raw());
  applyWindowOptions(s.volume, opt, s.volume.dataMin(), s.volume.dataMax());
  if (opt.rightHanded && mirrorToRightHanded(s.volume))
    std::fprintf(stderr, "tcvol: note: '%s' is stored left-handed; the viewer mirrors it along i to show the anatomy\n",
                 opt.volume.c_str());
  s.tfSpec = opt.tf.empty() ? defaultTransferFunction(opt.volume) : opt.tf;
  s.tf = TransferFunction::fromSpec(s.tfSpec);
  if (s.volume.nonFiniteCount() > 0)
    std::fprintf(stderr, "tcvol: warning: %zu non-finite voxels (NaN/Inf) in '%s' are treated as 0\n",
                 s.volume.nonFiniteCount(), opt.volume.c_str());
  return s;
}

void writeImageAtomically(const Image& img, const std::string& path, bool pfm) {
  if (pfm) writePfm(img, path);  // both all-or-nothing (renderer/atomic_file.h)
  else writePng(img, path);
}

}  // namespace tcvol
