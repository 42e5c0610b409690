// Reading a box of a volume (io/volume_part.h): the part read at offsets equals the crop of
// the whole volume read by the format's reader, for raw, NRRD (attached and detached) and
// NIfTI-1, every voxel type, both byte orders, boxes at the borders, inside and spanning
// whole rows; gzip, built-ins and headers the part reader does not take are read whole and
// cropped, and give the same.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/volume_io.h"
#include "io/volume_part.h"
#include "io/volume_writers.h"
#include "test_util.h"

using namespace tcvol;
namespace fs = std::filesystem;

namespace {

const VoxelType kTypes[] = {VoxelType::U8, VoxelType::U16, VoxelType::I16, VoxelType::F32};
const Dims kDims{21, 13, 11};

Volume pattern(VoxelType type) { return test::patternVolume(type, kDims, {0.5, 1.25, 2}); }

// Boxes: the whole, the low and high corners (at the borders), one inside, one spanning whole
// rows (one read per slab), one voxel thick, and the overlap of a rank's part (docs/parallel-ranks.md).
std::vector<VoxelBox> boxes(const Dims& d) {
  return {{{0, 0, 0}, d},
          {{0, 0, 0}, {5, 4, 3}},
          {{d[0] - 6, d[1] - 3, d[2] - 2}, d},
          {{3, 2, 4}, {17, 9, 7}},
          {{0, 5, 2}, {d[0], 11, 9}},
          {{4, 0, 5}, {5, d[1], 6}},
          {{6, 0, 0}, {d[0], d[1], d[2]}}};
}

void expectSame(const Volume& want, const Volume& got, const std::string& what) {
  EXPECT_EQ(std::string(voxelTypeName(want.type())), voxelTypeName(got.type())) << what;
  EXPECT_EQ(want.dims(), got.dims()) << what;
  EXPECT_EQ(want.spacing(), got.spacing()) << what;
  ASSERT_EQ(want.byteCount(), got.byteCount()) << what;
  EXPECT_EQ(0, std::memcmp(want.bytes(), got.bytes(), want.byteCount())) << what;
  EXPECT_EQ(want.dataMin(), got.dataMin()) << what;
  EXPECT_EQ(want.dataMax(), got.dataMax()) << what;
}

// Each box of `spec` read as a part equals the crop of the whole; atOffsets as expected.
void expectPartsAreCrops(const std::string& spec, const RawOptions& raw, bool atOffsets) {
  const Volume whole = loadVolume(spec, raw);
  EXPECT_EQ(voxelLayout(spec, raw).has_value(), atOffsets) << spec;
  for (const VoxelBox& b : boxes(whole.dims())) {
    const std::string what = spec + " box " + std::to_string(b.lo[0]) + "," + std::to_string(b.lo[1]) + "," +
                             std::to_string(b.lo[2]) + " .. " + std::to_string(b.hi[0]) + "," + std::to_string(b.hi[1]) +
                             "," + std::to_string(b.hi[2]);
    VolumePart p = readVolumePart(spec, raw, [&](const Dims& d) {
      EXPECT_EQ(d, whole.dims()) << what;
      return b;
    });
    EXPECT_EQ(p.atOffsets, atOffsets) << what;
    EXPECT_EQ(p.whole, whole.dims()) << what;
    EXPECT_EQ(p.spacing, whole.spacing()) << what;
    expectSame(cropVolume(whole, b), p.volume, what);
  }
}

// A folder of the running test's own: ctest runs each test as its own process, two at a time,
// so a folder shared by the suite would be emptied by one test under another's feet.
fs::path dir() {
  static const fs::path d =
      test::freshDir(std::string("volume-part-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  return d;
}

}  // namespace

TEST(VolumePart, RawAtOffsetsEqualsCropOfWhole) {
  for (VoxelType t : kTypes)
    for (bool big : {false, true}) {
      const fs::path f = dir() / (std::string("p_") + voxelTypeName(t) + (big ? "_be" : "_le") + ".raw");
      writeRaw(pattern(t), f.string(), big);
      RawOptions raw{kDims, t, glm::dvec3(0.5, 1.25, 2), big};
      expectPartsAreCrops(f.string(), raw, true);
    }
}

TEST(VolumePart, NrrdAtOffsetsEqualsCropOfWhole) {
  for (VoxelType t : kTypes) {
    for (const char* ext : {".nrrd", ".nhdr"}) {
      const fs::path f = dir() / (std::string("p_") + voxelTypeName(t) + ext);
      writeNrrd(pattern(t), f.string());
      expectPartsAreCrops(f.string(), {}, true);
    }
    // Spacing given as space directions: the reader's spacing is the directions' norm.
    const fs::path f = dir() / (std::string("p_dirs_") + voxelTypeName(t) + ".nrrd");
    NrrdWriteOptions o;
    o.spaceDirections = true;
    writeNrrd(pattern(t), f.string(), o);
    expectPartsAreCrops(f.string(), {}, true);
  }
}

TEST(VolumePart, NrrdBigEndianAndByteSkipAtOffsets) {
  // A hand-written header: big-endian u16 after a byte skip, \r\n line ends.
  const Volume v = pattern(VoxelType::U16);
  std::string data(reinterpret_cast<const char*>(v.bytes()), v.byteCount());
  for (std::size_t i = 0; i + 1 < data.size(); i += 2) std::swap(data[i], data[i + 1]);  // host little-endian
  const fs::path f = dir() / "p_be_skip.nrrd";
  {
    std::ofstream out(f, std::ios::binary);
    out << "NRRD0004\r\ntype: ushort\r\ndimension: 3\r\nsizes: 21 13 11\r\nspacings: 0.5 1.25 2\r\n"
           "endian: big\r\nbyte skip: 5\r\nencoding: raw\r\n\r\nXXXXX"
        << data;
  }
  expectPartsAreCrops(f.string(), {}, true);
}

TEST(VolumePart, NiftiAtOffsetsEqualsCropOfWhole) {
  for (VoxelType t : kTypes)
    for (bool big : {false, true}) {
      const fs::path f = dir() / (std::string("p_") + voxelTypeName(t) + (big ? "_be" : "_le") + ".nii");
      writeNifti(pattern(t), f.string(), big);
      expectPartsAreCrops(f.string(), {}, true);
    }
}

TEST(VolumePart, GzipAndBuiltinsReadWholeAndCropped) {
  const fs::path nrrd = dir() / "p_gz.nrrd", nii = dir() / "p_gz.nii.gz";
  NrrdWriteOptions o;
  o.gzip = true;
  writeNrrd(pattern(VoxelType::I16), nrrd.string(), o);
  writeNifti(pattern(VoxelType::F32), nii.string());
  expectPartsAreCrops(nrrd.string(), {}, false);
  expectPartsAreCrops(nii.string(), {}, false);
  expectPartsAreCrops("builtin:spheres", {}, false);
}

TEST(VolumePart, EmptyBoxReadsNothing) {
  const fs::path f = dir() / "p_empty.nrrd";
  writeNrrd(pattern(VoxelType::U8), f.string());
  VolumePart p = readVolumePart(f.string(), {}, [](const Dims&) { return VoxelBox{}; });
  EXPECT_EQ(p.volume.voxelCount(), 0u);
  EXPECT_EQ(p.whole, kDims);
  EXPECT_TRUE(p.atOffsets);
}

TEST(VolumePart, BadFilesGiveTheReadersMessage) {
  // A truncated raw file and a NRRD whose data is short are not read at offsets: the format's
  // reader runs and says what is wrong.
  const fs::path raw = dir() / "p_short.raw", nrrd = dir() / "p_short.nrrd";
  writeRaw(pattern(VoxelType::U8), raw.string());
  fs::resize_file(raw, 100);
  writeNrrd(pattern(VoxelType::U16), nrrd.string());
  fs::resize_file(nrrd, fs::file_size(nrrd) - 10);
  auto all = [](const Dims& d) { return VoxelBox{{0, 0, 0}, d}; };
  RawOptions ro{kDims, VoxelType::U8, std::nullopt, false};
  EXPECT_THROW(readVolumePart(raw.string(), ro, all), Error);
  EXPECT_THROW(readVolumePart(nrrd.string(), {}, all), Error);
  EXPECT_THROW(readVolumePart((dir() / "missing.nrrd").string(), {}, all), Error);
  try {
    readVolumePart(raw.string(), ro, all);
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("bytes"), std::string::npos) << e.what();
  }
}
