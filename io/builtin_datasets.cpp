#include "io/builtin_datasets.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "renderer/parallel_guard.h"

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

// A small deterministic hash of a voxel's coordinates: noise in [-1, 1].
inline double hashNoise(std::uint32_t i, std::uint32_t j, std::uint32_t k) {
  std::uint32_t h = i * 73856093u ^ j * 19349663u ^ k * 83492791u;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return (h & 0xffff) / 32767.5 - 1.0;
}

}  // namespace

Volume makePhantom(int n) {
  if (n < 16 || n > 2048) throw Error("builtin:phantom:N needs N in 16..2048, got " + std::to_string(n));
  Volume vol(VoxelType::U8, {n, n, n});
  std::uint8_t* out = vol.bytes();
  const double h = (n - 1) * 0.5;
  // Head: an ellipsoid (semi-axes in units of h), scalp, skull, tissue with a folded
  // pattern, two ventricles; thin vessels of 1.5 voxels radius along the axes at any n.
  const double ax = 0.80, ay = 0.92, az = 0.85;
  const double vesselR = 1.5 / h;  // in units of h
  const double edge = 1.5 / h;     // boundary ramps, in units of h
  auto ramp = [edge](double d) { return std::clamp(d / edge + 0.5, 0.0, 1.0); };
  struct Tube { int axis; double a, b; };  // the two other coordinates, in units of h
  const Tube tubes[] = {{0, 0.10, 0.05}, {0, -0.30, 0.20}, {1, 0.25, -0.15}, {1, -0.20, 0.30}, {2, 0.05, -0.35}, {2, 0.35, 0.10}};
  ParallelGuard guard("builtin.phantom");  // renderer/parallel_guard.h
#pragma omp parallel for schedule(dynamic, 4) collapse(2)
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j) guard.run([&] {
      std::uint8_t* row = out + (static_cast<std::size_t>(k) * n + j) * n;
      const double y = (j - h) / h, z = (k - h) / h;
      const double yz = (y / ay) * (y / ay) + (z / az) * (z / az);
      if (yz >= (1 + edge) * (1 + edge)) {
        std::memset(row, 0, static_cast<std::size_t>(n));
        return;
      }
      for (int i = 0; i < n; ++i) {
        const double x = (i - h) / h;
        const double r = std::sqrt((x / ax) * (x / ax) + yz);  // 1 on the head's surface
        double v = 0;
        if (r < 1 + edge) {
          // Every boundary is a ramp about 1.5 voxels wide (partial volume, as a scanner sees
          // it), so the phantom has no staircase edges to alias.
          const double scalp = ramp(r - 0.97) * ramp(1 - r), skull = ramp(r - 0.90) * ramp(0.97 - r), inside = ramp(0.90 - r);
          double tissue = 95 + 22 * std::sin(9 * x) * std::sin(11 * y) * std::sin(10 * z);  // folds
          const double vl = std::sqrt(((x - 0.15) / 0.10) * ((x - 0.15) / 0.10) + (y / 0.25) * (y / 0.25) + (z / 0.15) * (z / 0.15));
          const double vr = std::sqrt(((x + 0.15) / 0.10) * ((x + 0.15) / 0.10) + (y / 0.25) * (y / 0.25) + (z / 0.15) * (z / 0.15));
          const double ventricle = std::max(ramp((1 - vl) * 0.10), ramp((1 - vr) * 0.10));
          tissue += (20 - tissue) * ventricle;
          for (const Tube& t : tubes) {
            const double p = t.axis == 0 ? y : x, q = t.axis == 2 ? y : z;
            const double d = std::sqrt((p - t.a) * (p - t.a) + (q - t.b) * (q - t.b));
            tissue += (200 - tissue) * ramp(vesselR - d);  // vessels
          }
          v = 70 * scalp + 230 * skull + tissue * inside;
          v += 3 * hashNoise(static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(j), static_cast<std::uint32_t>(k)) * ramp(1 - r);
        }
        row[i] = static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
      }
    });
  guard.rethrow();
  return vol;
}

std::vector<std::string> builtinNames() { return {"efield", "marschner-lobb", "spheres", "phantom"}; }

bool isBuiltin(const std::string& spec) { return spec.rfind("builtin:", 0) == 0; }

Volume makeBuiltin(const std::string& name) {
  Volume v;
  if (name == "efield") v = makeEfield();
  else if (name == "marschner-lobb") v = makeMarschnerLobb();
  else if (name == "spheres") v = makeSpheres();
  else if (name == "phantom") v = makePhantom(128);
  else if (name.rfind("phantom:", 0) == 0) {
    const std::string num = name.substr(8);
    if (num.empty() || num.size() > 5 || num.find_first_not_of("0123456789") != std::string::npos)
      throw Error("builtin:phantom:N needs a whole number N in 16..2048, got '" + num + "'");
    v = makePhantom(std::stoi(num));
  } else throw Error("unknown built-in dataset '" + name + "' (known: efield, marschner-lobb, spheres, phantom, phantom:N)");
  v.updateStatistics();
  return v;
}

}  // namespace tcvol
