// tcvol compare: error figures of one image against a reference (docs/rendering-model.md section 7).
#include <cstdio>

#include "app/commands.h"
#include "view/scene.h"
#include "renderer/metrics.h"

namespace tcvol {

namespace {
int runCompare(const std::string& test, const std::string& ref, const std::string& diffPng) {
  Image a = readPfm(test), b = readPfm(ref);
  ImageError e = compareImages(a, b);
  if (e.nonFinite > 0)
    throw Error(std::to_string(e.nonFinite) + " NaN or Inf channel value(s) in '" + test + "' or '" + ref +
                "': the images cannot be compared");
  std::printf("rmse %.6g psnr %.3f dB max %.6g\n", e.rmse, e.psnr, e.maxAbs);
  if (!diffPng.empty()) writeImageAtomically(diffImage(a, b), diffPng, false);
  return 0;
}

}  // namespace

Command addCompareCommand(CLI::App& app) {
  struct State { std::string test, ref, diff; };
  auto st = std::make_shared<State>();
  auto* compare = app.add_subcommand("compare", "RMSE, PSNR and max error of a PFM image against a reference PFM");
  compare->add_option("image", st->test, "PFM image")->required();
  compare->add_option("reference", st->ref, "reference PFM image")->required();
  compare->add_option("--diff", st->diff, "write a diff PNG (10x the absolute error)");
  return {compare, [st] { return runCompare(st->test, st->ref, st->diff); }};
}

}  // namespace tcvol
