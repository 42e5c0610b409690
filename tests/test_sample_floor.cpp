// The floor kernels (bench/sample_floor.h): scalar and SIMD give the same colours, and both
// compute the contract's sample (trilinear value, trilinear central-difference gradient, TF,
// head-light shading, front-to-back compositing), checked against a double-precision walk.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "bench/sample_floor.h"
#include "renderer/grid.h"
#include "renderer/transfer_function.h"

using namespace tcvol;
using namespace tcvol::bench;

namespace {

Grid waveGrid(VoxelCode code) {
  Grid g = Grid::zeros(40, 36, 44, {1.0, 1.2, 0.9}, code);
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        g.set(i, j, k, static_cast<float>(0.5 + 0.45 * std::sin(0.31 * i + 0.17 * j) * std::cos(0.23 * k - 0.11 * i)));
  g.summarise();
  return g;
}

TfTable rampTable() {
  TransferFunction tf = TransferFunction::fromSpec("grey-ramp");
  TfTable t;
  t.build(tf, 0.4);
  return t;
}

// One ray of the floor scene in double precision, the restart included.
std::vector<double> walk(const Grid& g, const TfTable& t, bool shading, const SampleFloorKernels& k, int r) {
  float o[3], st[3];
  k.ray(r, o, st);
  const float* l = k.light();
  double acc[4] = {0, 0, 0, 0};
  for (int n = 0; n < k.length(); ++n) {
    double p[3];
    int c[3];
    double f[3];
    for (int a = 0; a < 3; ++a) {
      p[a] = static_cast<double>(o[a]) + n * static_cast<double>(st[a]);
      c[a] = static_cast<int>(p[a]);
      f[a] = p[a] - c[a];
    }
    auto tri = [&](auto at) {
      double v = 0;
      for (int d = 0; d < 8; ++d) {
        const int dx = d & 1, dy = (d >> 1) & 1, dz = d >> 2;
        v += (dx ? f[0] : 1 - f[0]) * (dy ? f[1] : 1 - f[1]) * (dz ? f[2] : 1 - f[2]) * at(c[0] + dx, c[1] + dy, c[2] + dz);
      }
      return v;
    };
    const double val = tri([&](int i, int j, int kk) { return static_cast<double>(g.at(i, j, kk)); });
    const double tv = std::min(std::max(val, 0.0), 1.0) * TfTable::kBins;
    const int bi = std::min(static_cast<int>(tv), TfTable::kBins - 1);
    double col[4];
    for (int q = 0; q < 4; ++q) col[q] = t.rgba[bi * 4 + q] + (tv - bi) * (t.rgba[bi * 4 + 4 + q] - t.rgba[bi * 4 + q]);
    if (shading) {
      double gr[3];
      for (int a = 0; a < 3; ++a) gr[a] = tri([&](int i, int j, int kk) { return static_cast<double>(voxelGradient(g, i, j, kk)[a]); });
      const double len = std::sqrt(gr[0] * gr[0] + gr[1] * gr[1] + gr[2] * gr[2]);
      const double ndl = std::abs(gr[0] * l[0] + gr[1] * l[1] + gr[2] * l[2]) / len;
      for (int q = 0; q < 3; ++q) col[q] = col[q] * (0.3 + 0.7 * ndl) + 0.2 * std::pow(ndl, 20);
    }
    const double w = (1 - acc[3]) * col[3];
    for (int q = 0; q < 3; ++q) acc[q] += w * col[q];
    acc[3] += w;
    if (acc[3] >= 0.99)
      for (double& a : acc) a = 0;
  }
  return {acc[0], acc[1], acc[2], acc[3]};
}

}  // namespace

TEST(SampleFloor, ScalarAndSimdKernelsGiveTheSameColours) {
  const TfTable t = rampTable();
  for (VoxelCode code : {VoxelCode::U8, VoxelCode::U16})
    for (bool shading : {false, true}) {
      const Grid g = waveGrid(code);
      SampleFloorKernels k(g, t, shading);
      ASSERT_GT(k.rays(), 8);
      ASSERT_GT(k.length(), 10);
      std::vector<float> a, b, c;
      k.runScalar(a);
      k.runSimd(b, false);
      ASSERT_EQ(a.size(), static_cast<std::size_t>(k.rays()) * 4);
      EXPECT_EQ(a, b) << "portable, code " << static_cast<int>(code) << " shading " << shading;
      if (SampleFloorKernels::hasAvx2()) {
        k.runSimd(c);
        EXPECT_EQ(a, c) << "AVX2, code " << static_cast<int>(code) << " shading " << shading;
      }
      double sum = 0;
      for (float x : a) sum += x;
      EXPECT_GT(sum, 1.0);  // the rays composite something
    }
}

TEST(SampleFloor, KernelsComputeTheContractSample) {
  const TfTable t = rampTable();
  for (bool shading : {false, true}) {
    const Grid g = waveGrid(VoxelCode::U16);
    SampleFloorKernels k(g, t, shading);
    std::vector<float> out;
    k.runScalar(out);
    for (int r = 0; r < k.rays(); r += 37) {
      const std::vector<double> want = walk(g, t, shading, k, r);
      for (int q = 0; q < 4; ++q) EXPECT_NEAR(out[r * 4 + q], want[q], 2e-4) << "ray " << r << " channel " << q;
    }
  }
}

TEST(SampleFloor, TooSmallGridHasNoFloor) {
  const Grid g = Grid::zeros(6, 30, 30, {1, 1, 1});
  const SampleFloor f = measureSampleFloor(g, rampTable(), true, 1, 1);
  EXPECT_EQ(f.samples, 0u);
  EXPECT_EQ(f.simdNs, 0.0);
}

TEST(SampleFloor, FrameFloorIsSamplesTimesCostPerThreadPlusProjection) {
  EXPECT_DOUBLE_EQ(frameFloorMs(1e6, 2.0, 2, 0.5), 1.5);
  EXPECT_DOUBLE_EQ(frameFloorMs(1e6, 2.0, 0, 0), 2.0);  // threads below 1 count as 1
}
