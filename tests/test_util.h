#pragma once
// Shared helpers for image tests: compare with a tolerance and, on failure, leave the
// image, the reference and the diff in the test output folder; and the tcvol binary run
// through the shell.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "io/builtin_datasets.h"
#include "renderer/grid.h"
#include "renderer/image.h"
#include "renderer/metrics.h"
#include "renderer/reference_renderer.h"
#include "renderer/settings.h"
#include "renderer/transfer_function.h"

namespace tcvol::test {

inline std::filesystem::path outputDir() {
  std::filesystem::path p(TCVOL_TEST_OUTPUT_DIR);
  std::filesystem::create_directories(p);
  return p;
}

// An empty folder `name` in the test output folder (emptied if it was there).
inline std::filesystem::path freshDir(const std::string& name) {
  const std::filesystem::path d = outputDir() / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// Asserts PSNR >= minPsnr; on failure writes NAME.png, NAME-ref.png, NAME-diff.png.
inline ::testing::AssertionResult psnrAtLeast(const Image& img, const Image& ref, double minPsnr, const std::string& name) {
  ImageError e = compareImages(img, ref);
  if (e.psnr >= minPsnr) return ::testing::AssertionSuccess() << name << ": " << e.psnr << " dB";
  auto dir = outputDir();
  writePng(img, (dir / (name + ".png")).string());
  writePng(ref, (dir / (name + "-ref.png")).string());
  writePng(diffImage(img, ref), (dir / (name + "-diff.png")).string());
  return ::testing::AssertionFailure() << name << ": PSNR " << e.psnr << " dB < " << minPsnr << " (max err " << e.maxAbs
                                       << "); images in " << dir.string();
}

// A volume whose voxels all differ from their neighbours and span the type's range (the
// readers' round trips and the part reader's crops).
inline Volume patternVolume(VoxelType type, const Dims& dims, const glm::dvec3& spacing) {
  Volume v(type, dims, spacing);
  for (std::size_t i = 0; i < v.voxelCount(); ++i) {
    double x = 0;
    switch (type) {
      case VoxelType::U8: x = static_cast<double>((i * 37 + 11) % 256); break;
      case VoxelType::U16: x = static_cast<double>((i * 4099 + 7) % 65536); break;
      case VoxelType::I16: x = static_cast<double>((i * 4099 + 7) % 65536) - 32768; break;
      case VoxelType::F32: x = (static_cast<double>(i) * 0.37 - 5.5) * 1.5e3; break;
    }
    v.setRaw(i, x);
  }
  v.updateStatistics();
  return v;
}

// An nx x ny x nz grid of zeros with the given voxel spacing.
// 16-bit codes; set() voxels, then summarise() before rendering.
inline Grid zeroGrid(int nx, int ny, int nz, glm::dvec3 spacing) { return Grid::zeros(nx, ny, nz, spacing); }

// Every voxel's value, x fastest.
inline std::vector<float> gridValues(const Grid& g) {
  std::vector<float> v(g.voxelCount());
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = g.value(i);
  return v;
}

// A built-in dataset with its preset TF and its normalised grid: the accuracy tests' scene.
struct BuiltinScene {
  Volume vol;
  TransferFunction tf;
  std::shared_ptr<Grid> grid;
};
inline BuiltinScene builtinScene(const std::string& name) {
  BuiltinScene s{makeBuiltin(name), TransferFunction::fromSpec(name), nullptr};
  s.grid = std::make_shared<Grid>(normalisedGrid(s.vol));
  return s;
}

// Settings that converge to the reference (docs/rendering-model.md): a tiny step, no early
// termination, only the exact accelerations; with optimal interpolation (shaded) the lattice
// is voxel-aligned.
inline Settings convergingSettings(const Settings& s, bool shade) {
  Settings fine = s.withoutAccelerations();
  fine.emptySkip = fine.simd = true;
  fine.optimalInterpolation = shade;
  fine.step = 1.0 / 16;
  fine.ert = 1.0;
  return fine;
}

// The reference renderer's image of `s` (mode reference, its own step) over the volume's box.
inline Image referenceImage(const Volume& vol, const TransferFunction& tf, const Settings& s) {
  ReferenceRenderer ref(vol);
  Settings r = s;
  r.mode = RenderMode::Reference;
  r.step = 0;
  Image img;
  ref.render(r, Camera::make(r.camera, vol.halfExtent(), r.width, r.height), tf, img);
  return img;
}

inline bool identical(const Image& a, const Image& b) { return a.width == b.width && a.height == b.height && a.rgba == b.rgba; }

struct CliRun {
  int rc = -1;      // -1: killed by a signal
  std::string out;  // stdout and stderr
};

// Runs `PREFIX tcvol ARGS` through the shell (ARGS may hold redirections and quotes; PREFIX
// e.g. environment variables or "ulimit -v N;").
inline CliRun runTcvol(const std::string& args, const std::string& prefix = "") {
  const std::string cmd = prefix + " '" + std::string(TCVOL_BINARY) + "' " + args + " 2>&1";
  CliRun r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
  const int status = ::pclose(p);
  r.rc = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace tcvol::test
