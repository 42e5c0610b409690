// The compact voxel storage (docs/renderer.md, "Storage"): what each volume becomes, the cost
// of 16-bit quantisation against the reference, boundary cells from brick ranges against the
// per-cell definition, the gradient fast path against the definition, and the memory report
// against the resident memory the OS measures.
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include <gtest/gtest.h>
#include <omp.h>

#include "io/builtin_datasets.h"
#include "lod/lod_memory_report.h"
#include "renderer/boundary_cells.h"
#include "renderer/fast_renderer.h"
#include "renderer/metrics.h"
#include "renderer/process_memory.h"
#include "renderer/reference_renderer.h"
#include "tests/test_util.h"

using namespace tcvol;

TEST(CompactStorage, EightBitVolumesShareTheirBytesOthersBecomeSixteenBit) {
  Volume u8 = makeBuiltin("efield");
  Grid g8 = normalisedGrid(u8);
  EXPECT_EQ(g8.code, VoxelCode::U8);
  EXPECT_TRUE(g8.sharesVolumeBytes());
  EXPECT_EQ(static_cast<const void*>(g8.u8()), static_cast<const void*>(u8.sharedBytes()->data()));
  for (std::size_t i = 0; i < u8.voxelCount(); i += 97) EXPECT_FLOAT_EQ(g8.value(i), static_cast<float>(u8.value(i)));
  // Writing to the volume afterwards detaches it: the grid keeps what it was made from.
  const float before = g8.value(0);
  u8.setRaw(0, u8.raw(0) == 0 ? 255 : 0);
  EXPECT_EQ(g8.value(0), before);

  // A window other than the type's: 16-bit codes of the normalised value.
  Volume w = makeBuiltin("efield");
  w.setWindow(40, 200);
  Grid gw = normalisedGrid(w);
  EXPECT_EQ(gw.code, VoxelCode::U16);
  EXPECT_FALSE(gw.sharesVolumeBytes());
  for (std::size_t i = 0; i < w.voxelCount(); i += 97) EXPECT_NEAR(gw.value(i), w.value(i), 0.5 / 65535 + 1e-7);

  Volume f32 = makeBuiltin("marschner-lobb");
  Grid gf = normalisedGrid(f32);
  EXPECT_EQ(gf.code, VoxelCode::U16);
  double worst = 0;
  for (std::size_t i = 0; i < f32.voxelCount(); ++i) worst = std::max(worst, std::abs(gf.value(i) - f32.value(i)));
  EXPECT_LE(worst, 0.5 / 65535 + 1e-7);
}

// 16-bit quantisation of f32 data changes the fast image's PSNR against the reference by less
// than 0.1 dB: the reference of the original volume against the reference of the quantised
// one is far above the fast path's own error.
TEST(CompactStorage, SixteenBitQuantisationCostsUnderATenthOfADecibel) {
  Volume vol = makeBuiltin("marschner-lobb");
  const TransferFunction tf = TransferFunction::fromSpec("marschner-lobb");
  auto grid = std::make_shared<Grid>(normalisedGrid(vol));
  // The quantised volume as an f32 volume holding code / 65535 exactly.
  Volume q(VoxelType::F32, vol.dims(), vol.spacing());
  for (std::size_t i = 0; i < vol.voxelCount(); ++i) q.setRaw(i, grid->value(i));
  q.updateStatistics();
  q.setWindow(0, 1);
  for (bool shading : {false, true}) {
    Settings s;
    s.width = s.height = 48;
    s.shading = shading;
    s.camera.azimuth = 30;
    s.camera.elevation = 20;
    Settings r = s;
    r.mode = RenderMode::Reference;
    Image refOrig, refQuant, fast;
    const Camera cam = Camera::make(s.camera, vol.halfExtent(), s.width, s.height);
    ReferenceRenderer(vol).render(r, cam, tf, refOrig);
    ReferenceRenderer(q).render(r, cam, tf, refQuant);
    FastRenderer fr(grid);
    fr.setTransferFunction(tf);
    fr.render(s, cam, fast);
    const double quantOnly = compareImages(refQuant, refOrig).psnr;
    const double against = compareImages(fast, refOrig).psnr, apart = compareImages(fast, refQuant).psnr;
    EXPECT_GE(quantOnly, 60) << "shading " << shading;
    EXPECT_LT(std::abs(against - apart), 0.1) << "shading " << shading << ": " << against << " vs " << apart;
  }
}

namespace {
// The definition, cell by cell: non-empty when the TF has opacity in the corners' range; a
// boundary cell when non-empty with an empty or outside cell among its 26 neighbours.
void bruteCells(const Grid& g, const OpacityBins& bins, std::vector<std::uint8_t>& nonEmpty, std::vector<std::uint8_t>& boundary) {
  const int cx = g.cx(), cy = g.cy(), cz = g.cz();
  auto cell = [&](int i, int j, int k) { return static_cast<std::size_t>(i) + cx * (static_cast<std::size_t>(j) + static_cast<std::size_t>(cy) * k); };
  nonEmpty.assign(g.cellCount(), 0);
  boundary.assign(g.cellCount(), 0);
  for (int k = 0; k < cz; ++k)
    for (int j = 0; j < cy; ++j)
      for (int i = 0; i < cx; ++i) {
        float mn = 2, mx = -1;
        for (int c = 0; c < 8; ++c) {
          const float v = g.at(i + (c & 1), j + ((c >> 1) & 1), k + (c >> 2));
          mn = std::min(mn, v);
          mx = std::max(mx, v);
        }
        nonEmpty[cell(i, j, k)] = bins.anyOpaque(OpacityBins::entryLo(mn), OpacityBins::entryHi(mx));
      }
  for (int k = 0; k < cz; ++k)
    for (int j = 0; j < cy; ++j)
      for (int i = 0; i < cx; ++i) {
        if (!nonEmpty[cell(i, j, k)]) continue;
        bool near = false;
        for (int dk = -1; dk <= 1; ++dk)
          for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di) {
              const int a = i + di, b = j + dj, c = k + dk;
              near = near || a < 0 || b < 0 || c < 0 || a >= cx || b >= cy || c >= cz || !nonEmpty[cell(a, b, c)];
            }
        boundary[cell(i, j, k)] = near;
      }
}

// BoundaryCells::build against the definition: the runs cover exactly the boundary cells, the
// counts agree, and a block is non-empty exactly when one of its cells is.
void expectCellsAsDefined(const Grid& g, const TransferFunction& tf) {
  OpacityBins bins;
  bins.build(tf);
  const BoundaryCells b = BoundaryCells::build(g, bins);
  std::vector<std::uint8_t> nonEmpty, boundary;
  bruteCells(g, bins, nonEmpty, boundary);
  std::vector<std::uint8_t> fromRuns(g.cellCount(), 0);
  for (const CellRun& r : b.runs)
    for (int c = 0; c < r.count; ++c) fromRuns[static_cast<std::size_t>(r.i0 + c) + g.cx() * (static_cast<std::size_t>(r.j) + static_cast<std::size_t>(g.cy()) * r.k)] = 1;
  EXPECT_EQ(fromRuns, boundary);
  std::uint64_t count = 0, boundaryCount = 0;
  for (auto f : nonEmpty) count += f;
  for (auto f : boundary) boundaryCount += f;
  EXPECT_EQ(b.nonEmptyCount, count);
  EXPECT_EQ(b.cellCount, boundaryCount);
  std::vector<std::uint8_t> blocks(b.blockNonEmpty.size(), 0);
  for (int k = 0; k < g.cz(); ++k)
    for (int j = 0; j < g.cy(); ++j)
      for (int i = 0; i < g.cx(); ++i)
        if (nonEmpty[static_cast<std::size_t>(i) + g.cx() * (static_cast<std::size_t>(j) + static_cast<std::size_t>(g.cy()) * k)])
          blocks[b.blockIndex(i / 2, j / 2, k / 2)] = 1;
  EXPECT_EQ(b.blockNonEmpty, blocks);
}
}  // namespace

TEST(CompactStorage, BoundaryCellsFromBrickRangesEqualTheDefinition) {
  // Smooth blobs plus noise over a grid that is not a multiple of the brick size, with TFs that
  // make bricks empty, full and mixed (a gap of zero opacity inside the range, too).
  Grid g = test::zeroGrid(37, 29, 23, {1, 1, 1});
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> noise(-0.03f, 0.03f);
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i) {
        const double d = std::hypot(i - 12.0, j - 14.0, k - 11.0), e = std::hypot(i - 28.0, j - 8.0, k - 15.0);
        g.set(i, j, k, static_cast<float>(std::exp(-d * d / 60) + 0.7 * std::exp(-e * e / 20)) + noise(rng));
      }
  g.summarise();
  const TransferFunction tfs[] = {
      TransferFunction({{0, 1, 1, 1, 0}, {0.3, 1, 1, 1, 0}, {0.5, 1, 1, 1, 0.5}, {1, 1, 1, 1, 1}}),
      TransferFunction({{0, 1, 1, 1, 0}, {0.2, 1, 1, 1, 0.3}, {0.4, 1, 1, 1, 0}, {0.6, 1, 1, 1, 0}, {0.7, 1, 1, 1, 0.8}, {1, 1, 1, 1, 0.8}}),
      TransferFunction({{0, 1, 1, 1, 0.1}, {1, 1, 1, 1, 0.1}}),
      TransferFunction({{0, 1, 1, 1, 0}, {1, 1, 1, 1, 0}})};
  for (const TransferFunction& tf : tfs) expectCellsAsDefined(g, tf);
}

TEST(CompactStorage, BoundaryCellsEqualTheDefinitionOnWideGridsForAnyThreadCount) {
  // Lines of several 64-cell words (and one of a partial word), bricks empty, full and mixed
  // next to each other, 8- and 16-bit codes, the layers shared out to 1, 2 and 3 threads.
  const int before = omp_get_max_threads();
  const TransferFunction tf({{0, 1, 1, 1, 0}, {0.25, 1, 1, 1, 0}, {0.35, 1, 1, 1, 0.6}, {0.6, 1, 1, 1, 0}, {0.8, 1, 1, 1, 1}, {1, 1, 1, 1, 1}});
  const int sizes[][3] = {{150, 21, 19}, {65, 12, 33}, {130, 3, 2}};
  for (const auto& d : sizes)
    for (VoxelCode code : {VoxelCode::U8, VoxelCode::U16}) {
      Grid g = Grid::zeros(d[0], d[1], d[2], {1, 1, 1}, code);
      std::mt19937 rng(static_cast<unsigned>(d[0] + d[1] + d[2]));
      std::uniform_real_distribution<float> noise(-0.05f, 0.05f);
      for (int k = 0; k < g.nz; ++k)
        for (int j = 0; j < g.ny; ++j)
          for (int i = 0; i < g.nx; ++i) {
            const double r = std::hypot(i - 0.45 * d[0], 2.0 * (j - 0.5 * d[1]), 2.0 * (k - 0.5 * d[2]));
            // Inside a slab (i in [90, 110)) everything is opaque: full bricks there.
            const float v = i >= 90 && i < 110 ? 0.9f : static_cast<float>(std::exp(-r * r / 900)) + noise(rng);
            g.set(i, j, k, v);
          }
      g.summarise();
      for (int threads : {1, 2, 3}) {
        SCOPED_TRACE(std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" + std::to_string(d[2]) +
                     (code == VoxelCode::U8 ? " u8, " : " u16, ") + std::to_string(threads) + " threads");
        omp_set_num_threads(threads);
        expectCellsAsDefined(g, tf);
      }
    }
  omp_set_num_threads(before);
}

// Brick ranges by their definition: brick (bi, bj, bk) is the min and max code of the voxels
// [8 b, min(8 b + 8, n - 1)] on each axis.
template <class T>
void bruteBricks(const Grid& g, const T* v, std::vector<std::uint16_t>& lo, std::vector<std::uint16_t>& hi) {
  const BrickRanges& b = g.bricks;
  lo.assign(b.lo.size(), 0);
  hi.assign(b.hi.size(), 0);
  for (int bk = 0; bk < b.bz; ++bk)
    for (int bj = 0; bj < b.by; ++bj)
      for (int bi = 0; bi < b.bx; ++bi) {
        std::uint32_t mn = ~0u, mx = 0;
        for (int k = 8 * bk; k <= std::min(8 * bk + 8, g.nz - 1); ++k)
          for (int j = 8 * bj; j <= std::min(8 * bj + 8, g.ny - 1); ++j)
            for (int i = 8 * bi; i <= std::min(8 * bi + 8, g.nx - 1); ++i) {
              mn = std::min<std::uint32_t>(mn, v[g.index(i, j, k)]);
              mx = std::max<std::uint32_t>(mx, v[g.index(i, j, k)]);
            }
        lo[b.index(bi, bj, bk)] = static_cast<std::uint16_t>(mn);
        hi[b.index(bi, bj, bk)] = static_cast<std::uint16_t>(mx);
      }
}

TEST(CompactStorage, BrickRangesEqualTheDefinitionForAnyThreadCount) {
  // Random codes (each brick's extremes anywhere, on the shared faces too), sizes that are
  // not multiples of the brick, a single voxel layer on an axis, 8- and 16-bit codes.
  const int sizes[][3] = {{37, 29, 23}, {9, 9, 9}, {8, 17, 1}, {1, 5, 30}, {70, 1, 1}};
  const int before = omp_get_max_threads();
  for (const auto& d : sizes)
    for (VoxelCode code : {VoxelCode::U8, VoxelCode::U16}) {
      Grid g = Grid::zeros(d[0], d[1], d[2], {1, 1, 1}, code);
      std::mt19937 rng(static_cast<unsigned>(d[0] * 1000 + d[1] * 10 + d[2]));
      std::uniform_int_distribution<std::uint32_t> any(0, g.maxCode());
      for (std::size_t i = 0; i < g.voxelCount(); ++i) g.setCode(i, any(rng));
      std::vector<std::uint16_t> lo, hi;
      for (int threads : {1, 2, 3, 5}) {
        SCOPED_TRACE(std::to_string(d[0]) + "x" + std::to_string(d[1]) + "x" + std::to_string(d[2]) +
                     (code == VoxelCode::U8 ? " u8, " : " u16, ") + std::to_string(threads) + " threads");
        omp_set_num_threads(threads);
        g.summarise();
        if (code == VoxelCode::U8) bruteBricks(g, g.u8(), lo, hi);
        else bruteBricks(g, g.u16(), lo, hi);
        EXPECT_EQ(g.bricks.lo, lo);
        EXPECT_EQ(g.bricks.hi, hi);
        EXPECT_EQ(g.bricks.bx, std::max(1, (g.cx() + 7) / 8));
      }
    }
  omp_set_num_threads(before);
}

// The memory report of a scene adds up to what the OS measures: the report plus the resident
// memory before the volume existed is within 15% of the resident memory after a frame.
TEST(CompactStorage, MemoryReportAddsUpToTheResidentMemory) {
#if defined(TCVOL_SANITIZED)
  GTEST_SKIP() << "ASan's shadow memory and quarantine are resident too: the Release build checks this";
#endif
  const std::size_t before = residentBytes();
  if (before == 0) GTEST_SKIP() << "no /proc/self/statm here";
  Volume vol = makePhantom(256);  // 16 MiB of u8 voxels
  vol.updateStatistics();
  auto lod = std::make_shared<LodHierarchy>(LodHierarchy::fromVolume(vol));
  LodRenderer r(lod);
  r.setTransferFunction(TransferFunction::fromSpec("ct-bone"));
  LodFrame f;
  f.settings.width = f.settings.height = 256;
  f.settings.shading = true;
  Image img;
  r.render(f, img);
  const MemoryReport m = memoryReport(vol, r);
  const double measured = static_cast<double>(residentBytes());
  const double accounted = static_cast<double>(m.total() + before);
  EXPECT_TRUE(m.level0Shared);
  EXPECT_NEAR(accounted / measured, 1.0, 0.15) << m.text() << "before " << before << " measured " << measured;
  // Everything per level-0 voxel, every level included: well under the raw volume's 3x.
  EXPECT_LT(m.perVoxel(), 3.0) << m.text();
}
