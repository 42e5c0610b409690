// A grid part at an offset into a whole grid (renderer/grid.h; docs/parallel-ranks.md, "What
// each rank holds"): the voxels of one part of a k-d split (parallel/kd_split.h, partVoxels)
// cast with the part's crop box give the image of the whole grid cast with that crop box:
// the same lattice, the same samples, the same values and gradients, so no pixel moves.
#include <gtest/gtest.h>

#include <sys/mman.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>

#include <memory>
#include <string>

#include "io/volume_part.h"
#include "parallel/kd_split.h"
#include "renderer/camera.h"
#include "renderer/fast_renderer.h"
#include "test_util.h"

using namespace tcvol;

namespace {

struct View {
  const char* volume;
  double azimuth, elevation;
  bool shading;
  RenderMode mode;
  double ert;
};

FastRenderer rendererOf(std::shared_ptr<Grid> g, const TransferFunction& tf) {
  auto s = TfStructures::build(*g, tf);
  return FastRenderer(std::move(g), std::move(s));
}

// Renders every part of a split of `v.volume` over `ranks` both ways; `exact` asks for equal
// images, else the PSNR must reach minDb (docs/parallel-ranks.md, "Accuracy").
void expectPartsRenderAsWhole(const View& v, int ranks, bool exact, double minDb) {
  const auto scene = test::builtinScene(v.volume);
  const Volume& vol = scene.vol;
  FastRenderer whole = rendererOf(scene.grid, scene.tf);
  const std::array<int, 3> dims{static_cast<int>(vol.nx()), static_cast<int>(vol.ny()), static_cast<int>(vol.nz())};
  const KdSplit split = splitCells({dims[0] - 1, dims[1] - 1, dims[2] - 1}, ranks, BrickRanges::kBrickCells);
  Settings s;
  s.width = 48;
  s.height = 40;
  s.threads = 1;
  s.camera.azimuth = v.azimuth;
  s.camera.elevation = v.elevation;
  s.shading = v.shading;
  s.mode = v.mode;
  s.ert = v.ert;
  const Camera cam = Camera::make(s.camera, vol.halfExtent(), s.width, s.height);
  for (int r = 0; r < ranks; ++r) {
    const KdPart& part = split.parts[static_cast<std::size_t>(r)];
    if (part.empty()) continue;
    Settings ps = s;
    for (int a = 0; a < 3; ++a) {
      ps.clip.lo[a] = part.lo[a] / static_cast<double>(split.cells[a]);
      ps.clip.hi[a] = part.hi[a] / static_cast<double>(split.cells[a]);
    }
    const PartVoxels pv = partVoxels(part, dims);
    VoxelBox box;
    for (int a = 0; a < 3; ++a) {
      box.lo[a] = pv.lo[a];
      box.hi[a] = pv.hi[a];
    }
    Volume pvol = cropVolume(vol, box);
    pvol.setWindow(vol.windowLo(), vol.windowHi());  // the whole volume's (a part's own range differs)
    auto g = std::make_shared<Grid>(normalisedGrid(pvol));
    g->offset = pv.lo;
    g->whole = dims;
    EXPECT_EQ(g->halfExtent(), scene.grid->halfExtent());
    FastRenderer partRenderer = rendererOf(g, scene.tf);
    Image a, b;
    whole.render(ps, cam, a);
    partRenderer.render(ps, cam, b);
    const std::string name = std::string("grid_part_") + v.volume + "_" + std::to_string(ranks) + "_" + std::to_string(r);
    if (exact) EXPECT_TRUE(test::identical(a, b)) << name << ": " << compareImages(b, a).psnr << " dB";
    else EXPECT_TRUE(test::psnrAtLeast(b, a, minDb, name));
  }
}

const View kViews[] = {
    {"spheres", 30, 20, false, RenderMode::Fast, 0.99},
    {"spheres", 200, -35, true, RenderMode::Fast, 1},
    {"marschner-lobb", 135, 45, true, RenderMode::Fast, 0.99},
    {"marschner-lobb", 90, 0, true, RenderMode::Fast, 0.99},
    {"marschner-lobb", -70, -80, true, RenderMode::Brute, 1},
    {"spheres", 10, 80, true, RenderMode::Brute, 0.99},
};

}  // namespace

TEST(GridPart, OffsetAndWholeGiveTheWholeGridsFrame) {
  Grid g = Grid::zeros(10, 6, 4, {1, 2, 0.5});
  const glm::dvec3 o = g.origin(), h = g.halfExtent();
  g.whole = {20, 6, 8};
  g.offset = {4, 0, 2};
  EXPECT_TRUE(g.isPart());
  EXPECT_EQ(g.wholeOrigin(), glm::dvec3(-9.5, -5, -1.75));
  EXPECT_EQ(g.origin(), glm::dvec3(-9.5 + 4, -5, -1.75 + 1));
  EXPECT_EQ(g.halfExtent(), glm::dvec3(9.5, 5, 1.75));
  EXPECT_NE(g.halfExtent(), h);
  g.whole = {0, 0, 0};
  g.offset = {0, 0, 0};
  EXPECT_EQ(g.origin(), o);  // a whole grid: as before
}

TEST(GridPart, BruteForcePartsCastTheWholeGridsSamples) {
  for (const View& v : kViews)
    if (v.mode == RenderMode::Brute)
      for (int n : {2, 3, 4}) expectPartsRenderAsWhole(v, n, true, 0);
}

TEST(GridPart, FastPartsCastTheWholeGridsSamples) {
  for (const View& v : kViews)
    if (v.mode == RenderMode::Fast)
      for (int n : {2, 3, 4}) expectPartsRenderAsWhole(v, n, true, 0);
}

namespace {

// The codes of `g` copied into pages of their own with an unreadable page right before them
// (atEnd false) or right after them (atEnd true): a read outside the codes faults.
std::shared_ptr<Grid> guardedCopy(const Grid& g, bool atEnd) {
  const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  const std::size_t bytes = g.voxelBytes();
  const std::size_t span = (bytes + page - 1) / page * page;
  void* base = mmap(nullptr, span + 2 * page, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  EXPECT_NE(base, MAP_FAILED);
  char* first = static_cast<char*>(base) + page;
  mprotect(base, page, PROT_NONE);
  mprotect(first + span, page, PROT_NONE);
  char* codes = atEnd ? first + span - bytes : first;
  std::memcpy(codes, g.data_, bytes);
  auto out = std::make_shared<Grid>(g);
  out->data_ = codes;
  out->owner_ = std::shared_ptr<const void>(base, [span, page](const void* p) { munmap(const_cast<void*>(p), span + 2 * page); });
  out->writable_ = nullptr;
  out->shared_ = false;
  return out;
}

}  // namespace

// A part's renders read only the part's own codes (docs/parallel-ranks.md, "What each rank
// holds"), whatever path casts them: with the codes between unreadable pages, every part of a
// 3- and 4-way split, composited (shaded, pre-integrated) and MIP / MinIP, in packets (both
// builds) and one ray at a time, gives the whole grid's pixels without a fault.
TEST(GridPart, PartsReadOnlyTheirOwnCodes) {
  const auto scene = test::builtinScene("marschner-lobb");
  const Volume& vol = scene.vol;
  FastRenderer whole = rendererOf(scene.grid, scene.tf);
  const std::array<int, 3> dims{static_cast<int>(vol.nx()), static_cast<int>(vol.ny()), static_cast<int>(vol.nz())};
  int k = 0;
  for (int ranks : {3, 4}) {
    const KdSplit split = splitCells({dims[0] - 1, dims[1] - 1, dims[2] - 1}, ranks, BrickRanges::kBrickCells);
    for (const KdPart& part : split.parts) {
      if (part.empty()) continue;
      const PartVoxels pv = partVoxels(part, dims);
      VoxelBox box;
      for (int a = 0; a < 3; ++a) box.lo[a] = pv.lo[a], box.hi[a] = pv.hi[a];
      Volume pvol = cropVolume(vol, box);
      pvol.setWindow(vol.windowLo(), vol.windowHi());
      Grid pg = normalisedGrid(pvol);
      pg.offset = pv.lo;
      pg.whole = dims;
      for (bool atEnd : {false, true}) {
        FastRenderer partRenderer = rendererOf(guardedCopy(pg, atEnd), scene.tf);
        for (const char* packets : {"off", "portable", static_cast<const char*>(nullptr)}) {
          Settings s;
          s.width = 40;
          s.height = 36;
          s.threads = 1;
          s.camera = {-35.0 + 47 * k, 25.0 - 9 * (k % 5), 0, 1, 0, 0};
          s.shading = k % 2 == 0;
          s.preintegrate = k % 3 == 1;
          s.composite = k % 4 == 3 ? Composite::Mip : k % 4 == 2 ? Composite::MinIp : Composite::Over;
          for (int a = 0; a < 3; ++a) {
            s.clip.lo[a] = part.lo[a] / static_cast<double>(split.cells[a]);
            s.clip.hi[a] = part.hi[a] / static_cast<double>(split.cells[a]);
          }
          ++k;
          const Camera cam = Camera::make(s.camera, vol.halfExtent(), s.width, s.height);
          if (packets) setenv("TCVOL_PACKETS", packets, 1);
          else unsetenv("TCVOL_PACKETS");
          Image a, b;
          whole.render(s, cam, a);
          partRenderer.render(s, cam, b);
          unsetenv("TCVOL_PACKETS");
          if (s.composite == Composite::Over) {
            EXPECT_TRUE(test::identical(a, b)) << "case " << k;
          }
        }
      }
    }
  }
}
