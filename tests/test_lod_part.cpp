// The levels of detail of a rank's part (lod/lod_part.h; docs/parallel-ranks.md, "Levels of
// detail on ranks"): built from the level-0 voxels lodPartSource names, every level of every
// part of 2, 3 and 4-rank splits holds exactly the whole level's voxel codes at its offset,
// and a level's part cast with the part's crop box gives the whole level's image in that box.
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "io/volume_part.h"
#include "lod/lod_part.h"
#include "parallel/kd_split.h"
#include "renderer/camera.h"
#include "renderer/fast_renderer.h"
#include "test_util.h"

using namespace tcvol;

namespace {

// Level 0 of the part: the voxels `box` of the whole volume, at their offset.
std::shared_ptr<Grid> levelZeroPart(const Volume& vol, const LodPartBox& box) {
  VoxelBox vb;
  for (int a = 0; a < 3; ++a) {
    vb.lo[a] = box.lo[a];
    vb.hi[a] = box.hi[a];
  }
  Volume pvol = cropVolume(vol, vb);
  pvol.setWindow(vol.windowLo(), vol.windowHi());  // the whole volume's
  auto g = std::make_shared<Grid>(normalisedGrid(pvol));
  g->offset = box.lo;
  g->whole = {static_cast<int>(vol.nx()), static_cast<int>(vol.ny()), static_cast<int>(vol.nz())};
  return g;
}

void expectPartLevelsAreWholeLevels(const char* name, int ranks, double lodScale) {
  const auto scene = test::builtinScene(name);
  const Volume& vol = scene.vol;
  LodOptions opt;
  opt.scale = lodScale;
  const LodHierarchy whole(scene.grid, opt);
  const LevelDims dims{static_cast<int>(vol.nx()), static_cast<int>(vol.ny()), static_cast<int>(vol.nz())};
  const KdSplit split = splitCells({dims[0] - 1, dims[1] - 1, dims[2] - 1}, ranks, BrickRanges::kBrickCells);
  Settings s;
  s.width = 40;
  s.height = 32;
  s.threads = 1;
  s.camera.azimuth = 135;
  s.camera.elevation = 45;
  const Camera cam = Camera::make(s.camera, vol.halfExtent(), s.width, s.height);
  for (int r = 0; r < ranks; ++r) {
    const KdPart& kp = split.parts[static_cast<std::size_t>(r)];
    if (kp.empty()) continue;
    const LodPartCells cells{kp.lo, kp.hi};
    const LodPartBox src = lodPartSource(dims, opt, cells);
    const LodHierarchy part = LodHierarchy::forPart(levelZeroPart(vol, src), cells, opt);
    ASSERT_EQ(part.levelCount(), whole.levelCount());
    for (int l = 0; l < whole.levelCount(); ++l) {
      const std::string at = std::string(name) + " ranks " + std::to_string(ranks) + " part " + std::to_string(r) +
                             " level " + std::to_string(l);
      const Grid& p = part.grid(l);
      const Grid& w = whole.grid(l);
      ASSERT_EQ(p.wholeDims(), whole.dims(l)) << at;
      EXPECT_EQ(p.spacing, w.spacing) << at;
      EXPECT_EQ(p.halfExtent(), w.halfExtent()) << at;
      EXPECT_EQ(p.offset[0] % 2 + p.offset[1] % 2 + p.offset[2] % 2, 0) << at;
      if (l > 0) {  // level 0 is the read box; the others are lodPartVoxels exactly
        const LodPartBox box = lodPartVoxels(dims, whole.dims(l), cells);
        EXPECT_EQ(p.offset, box.lo) << at;
        EXPECT_EQ(p.nx, box.hi[0] - box.lo[0]) << at;
      }
      std::size_t differing = 0;
      for (int k = 0; k < p.nz; ++k)
        for (int j = 0; j < p.ny; ++j)
          for (int i = 0; i < p.nx; ++i)
            differing += p.codeAt(p.index(i, j, k)) !=
                         w.codeAt(w.index(i + p.offset[0], j + p.offset[1], k + p.offset[2]));
      EXPECT_EQ(differing, 0u) << at;
      // The level's part in the part's crop box casts the whole level's samples there (the
      // finest levels, a middle one and the coarsest: the footprints of all sizes).
      const int last = whole.levelCount() - 1;
      if (l > 2 && l != last / 2 && l != last) continue;
      Settings ps = s;
      ps.level = l;
      for (int a = 0; a < 3; ++a) {
        ps.clip.lo[a] = kp.lo[a] / static_cast<double>(split.cells[a]);
        ps.clip.hi[a] = kp.hi[a] / static_cast<double>(split.cells[a]);
      }
      FastRenderer wr(whole.gridPtr(l), TfStructures::build(w, scene.tf));
      FastRenderer pr(part.gridPtr(l), TfStructures::build(p, scene.tf));
      for (bool shade : {false, true}) {
        ps.shading = shade;
        Image a, b;
        wr.render(ps, cam, a);
        pr.render(ps, cam, b);
        EXPECT_TRUE(test::identical(a, b)) << at << (shade ? " shaded" : "") << ": " << compareImages(b, a).psnr << " dB";
      }
    }
  }
}

}  // namespace

TEST(LodPart, PartLevelsHoldTheWholeLevelsVoxels) {
  for (int n : {2, 3, 4}) expectPartLevelsAreWholeLevels("marschner-lobb", n, 0.8);
}

TEST(LodPart, CoarseScaleAndAnotherVolume) {
  for (int n : {2, 4}) expectPartLevelsAreWholeLevels("spheres", n, 0.5);
}

TEST(LodPart, SourceCoversTheFilterFootprint) {
  // 96 voxels a side split in two along z at cell 48: level 0's own box is 46 .. 95 (2
  // voxels of overlap); the coarser levels' low-pass reaches much further down.
  const LevelDims dims{96, 96, 96};
  const LodPartCells upper{{0, 0, 48}, {95, 95, 95}};
  const LodPartBox own = lodPartVoxels(dims, dims, upper);
  EXPECT_EQ(own.lo[2], 46);
  EXPECT_EQ(own.hi[2], 96);
  LodOptions opt;
  const LodPartBox src = lodPartSource(dims, opt, upper);
  EXPECT_LT(src.lo[2], 46 - 20);
  EXPECT_EQ(src.lo[2] % 2, 0);
  EXPECT_EQ(src.hi[2], 96);
  EXPECT_EQ(src.lo[0], 0);
  EXPECT_EQ(src.hi[0], 96);
  // A part missing two voxels of that footprint is refused, not filtered wrong.
  auto g = std::make_shared<Grid>(Grid::zeros(96, 96, 96 - src.lo[2] - 2, {1, 1, 1}, VoxelCode::U8));
  g->summarise();
  g->offset = {0, 0, src.lo[2] + 2};
  g->whole = dims;
  EXPECT_THROW(LodHierarchy::forPart(g, upper, opt), Error);
}
