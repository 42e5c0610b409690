#include "io/builtin_datasets.h"

#include <cmath>

namespace tcvol {
namespace {

constexpr double kPi = 3.14159265358979323846;

// The electric potential of five point charges on a 50^3 grid (softened by half a voxel),
// stored as u8: 128 is zero potential, 255 / 0 strongly positive / negative.
Volume makeEfield() {
  struct Charge { double x, y, z, q; };
  // Positions in voxel coordinates of the 50^3 grid, charges in arbitrary units.
  const Charge charges[5] = {{14, 16, 25, +1.0}, {35, 15, 20, +1.0}, {25, 34, 30, -1.0},
                             {18, 30, 12, +2.0}, {33, 33, 38, -1.5}};
  const int n = 50;
  Volume vol(VoxelType::U8, {n, n, n});
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        double phi = 0;
        for (const auto& c : charges) {
          double dx = i - c.x, dy = j - c.y, dz = k - c.z;
          phi += c.q / std::sqrt(dx * dx + dy * dy + dz * dz + 0.25);
        }
        double v = 127.5 + 127.5 * std::tanh(phi / 0.4);
        vol.setRaw(vol.index(i, j, k), std::floor(std::min(255.0, std::max(0.0, v))));
      }
  return vol;
}

// Marschner & Lobb (Vis '94): rho(x,y,z) = (1 - sin(pi z / 2) + a (1 + rho_r(r))) / (2 (1 + a)),
// rho_r(r) = cos(2 pi fM cos(pi r / 2)), fM = 6, a = 0.25, on [-1, 1]^3 sampled at 41^3.
Volume makeMarschnerLobb() {
  const int n = 41;
  const double fM = 6, a = 0.25;
  Volume vol(VoxelType::F32, {n, n, n});
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        double x = -1 + 2.0 * i / (n - 1), y = -1 + 2.0 * j / (n - 1), z = -1 + 2.0 * k / (n - 1);
        double r = std::sqrt(x * x + y * y);
        double rho = (1 - std::sin(kPi * z / 2) + a * (1 + std::cos(2 * kPi * fM * std::cos(kPi * r / 2)))) /
                     (2 * (1 + a));
        vol.setRaw(vol.index(i, j, k), rho);
      }
  return vol;
}

// Three nested thin shells (radii 9, 17, 25 voxels, tent profile 1.5 voxels wide, peak
// values 100, 170, 240) in a 64^3 u8 grid: thin features for conservativeness tests.
Volume makeSpheres() {
  const int n = 64;
  const double radii[3] = {9, 17, 25}, peaks[3] = {100, 170, 240}, width = 1.5;
  Volume vol(VoxelType::U8, {n, n, n});
  const double c = (n - 1) * 0.5;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        double r = std::sqrt((i - c) * (i - c) + (j - c) * (j - c) + (k - c) * (k - c));
        double v = 0;
        for (int s = 0; s < 3; ++s) v = std::max(v, peaks[s] * std::max(0.0, 1 - std::abs(r - radii[s]) / width));
        vol.setRaw(vol.index(i, j, k), std::round(v));
      }
  return vol;
}

}  // namespace

std::vector<std::string> builtinNames() { return {"efield", "marschner-lobb", "spheres"}; }

bool isBuiltin(const std::string& spec) { return spec.rfind("builtin:", 0) == 0; }

Volume makeBuiltin(const std::string& name) {
  Volume v;
  if (name == "efield") v = makeEfield();
  else if (name == "marschner-lobb") v = makeMarschnerLobb();
  else if (name == "spheres") v = makeSpheres();
  else throw Error("unknown built-in dataset '" + name + "' (known: efield, marschner-lobb, spheres)");
  v.updateStatistics();
  return v;
}

}  // namespace tcvol
