// File readers and writers: round trips for every format and type, the Debian sample files,
// and bad input (truncated, lying headers, absurd sizes, corrupt gzip...) that must throw
// tcvol::Error and never crash.
#include <gtest/gtest.h>
#include <unistd.h>
#include <zlib.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "io/format_readers.h"
#include "io/volume_info.h"
#include "io/volume_io.h"
#include "io/volume_writers.h"
#include "test_util.h"

using namespace tcvol;
namespace fs = std::filesystem;

namespace {

const char* kCh2 = "/usr/share/mricron/templates/ch2.nii.gz";
const char* kCh2Better = "/usr/share/mricron/templates/ch2better.nii.gz";
const char* kBrainSmall = "/usr/share/doc/libvolpack1-dev/examples/brainsmall.den";

const VoxelType kAllTypes[] = {VoxelType::U8, VoxelType::U16, VoxelType::I16, VoxelType::F32};

// A volume whose voxels all differ from their neighbours and span the type's range.
Volume makePattern(VoxelType type, const Dims& dims = {7, 5, 3}, glm::dvec3 spacing = {0.5, 1.25, 2}) {
  return test::patternVolume(type, dims, spacing);
}

RawOptions rawOpts(std::optional<Dims> dims = {}, std::optional<VoxelType> type = {},
                   std::optional<glm::dvec3> spacing = {}, bool bigEndian = false) {
  return RawOptions{dims, type, spacing, bigEndian};
}

// Incompressible voxels (a fixed linear congruential sequence).
Volume makeNoise(VoxelType type, const Dims& dims) {
  Volume v(type, dims);
  std::uint32_t x = 12345;
  for (std::size_t i = 0; i < v.byteCount(); ++i) {
    x = x * 1664525u + 1013904223u;
    v.bytes()[i] = static_cast<std::uint8_t>(x >> 24);
  }
  v.updateStatistics();
  return v;
}

void expectSameVolume(const Volume& want, const Volume& got) {
  EXPECT_EQ(voxelTypeName(want.type()), std::string(voxelTypeName(got.type())));
  EXPECT_EQ(want.dims(), got.dims());
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(want.spacing()[a], got.spacing()[a], 1e-6) << a;
  ASSERT_EQ(want.byteCount(), got.byteCount());
  EXPECT_EQ(0, std::memcmp(want.bytes(), got.bytes(), want.byteCount()));
  EXPECT_EQ(want.dataMin(), got.dataMin());
  EXPECT_EQ(want.dataMax(), got.dataMax());
}

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

void writeFile(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

void gzipFile(const fs::path& from, const fs::path& to) {
  std::string s = readFile(from);
  gzFile gz = gzopen(to.c_str(), "wb");
  ASSERT_NE(gz, nullptr);
  ASSERT_EQ(gzwrite(gz, s.data(), static_cast<unsigned>(s.size())), static_cast<int>(s.size()));
  ASSERT_EQ(gzclose(gz), Z_OK);
}

void truncateTo(const fs::path& p, std::uintmax_t size) { fs::resize_file(p, size); }

// Overwrites `n` bytes at `offset` with a pattern that is not valid deflate data.
void corrupt(const fs::path& p, std::size_t offset, std::size_t n) {
  std::string s = readFile(p);
  ASSERT_LT(offset + n, s.size());
  for (std::size_t i = 0; i < n; ++i) s[offset + i] = static_cast<char>(0xff ^ (i * 89));
  writeFile(p, s);
}

template <class T>
void patch(const fs::path& p, std::size_t offset, T value) {  // host byte order (the writers')
  std::string s = readFile(p);
  ASSERT_LE(offset + sizeof(T), s.size());
  std::memcpy(s.data() + offset, &value, sizeof(T));
  writeFile(p, s);
}

std::string nrrdHeader(const std::string& type, const std::string& sizes, const std::string& extra = "") {
  return "NRRD0004\ntype: " + type + "\ndimension: " +
         std::to_string(1 + std::count(sizes.begin(), sizes.end(), ' ')) + "\nsizes: " + sizes +
         "\n" + extra + "encoding: raw\n\n";
}

// Expects loadVolume(path) to throw tcvol::Error whose message contains `needle`.
void expectLoadError(const std::string& path, const std::string& needle = "",
                     const RawOptions& raw = {}) {
  try {
    loadVolume(path, raw);
    ADD_FAILURE() << "no error for " << path;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
        << "message: " << e.what() << "\nexpected to contain: " << needle;
  }
}

class Readers : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / "tcvol-tests" /
           (std::string(info->test_suite_name()) + "." + info->name() + "." + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

// ---------------------------------------------------------------- round trips

TEST_F(Readers, NrrdRoundTripsEveryTypeAndEncoding) {
  for (VoxelType t : kAllTypes)
    for (bool gzip : {false, true})
      for (const char* ext : {".nrrd", ".nhdr"}) {
        SCOPED_TRACE(std::string(voxelTypeName(t)) + (gzip ? " gzip " : " raw ") + ext);
        Volume v = makePattern(t);
        std::string p = path(std::string("v_") + voxelTypeName(t) + (gzip ? "_gz" : "") + ext);
        writeNrrd(v, p, {.gzip = gzip});
        if (std::string(ext) == ".nhdr") {  // detached: the header is text only
          EXPECT_LT(fs::file_size(p), 400u);
        }
        expectSameVolume(v, loadVolume(p));
      }
}

TEST_F(Readers, NrrdSpacingFromSpaceDirections) {
  Volume v = makePattern(VoxelType::U16, {4, 3, 2}, {0.25, 3, 1.5});
  writeNrrd(v, path("dirs.nrrd"), {.spaceDirections = true});
  EXPECT_NE(readFile(path("dirs.nrrd")).find("space directions"), std::string::npos);
  expectSameVolume(v, loadVolume(path("dirs.nrrd")));

  // Oblique directions: spacing is the norm of each vector.
  std::string h = nrrdHeader("uchar", "2 2 2",
                             "space dimension: 3\nspace directions: (0,0.5,0) (0.3,0,-0.4) (0,0,-2)\n");
  writeFile(path("oblique.nrrd"), h + std::string(8, '\x07'));
  Volume o = loadVolume(path("oblique.nrrd"));
  EXPECT_NEAR(o.spacing().x, 0.5, 1e-12);
  EXPECT_NEAR(o.spacing().y, 0.5, 1e-12);
  EXPECT_NEAR(o.spacing().z, 2.0, 1e-12);
  EXPECT_EQ(o.raw(7), 7);

  // No spacing at all: 1; negative spacings: their magnitude.
  writeFile(path("none.nrrd"), nrrdHeader("uchar", "2 1 1") + "ab");
  EXPECT_EQ(loadVolume(path("none.nrrd")).spacing(), glm::dvec3(1, 1, 1));
  writeFile(path("neg.nrrd"), nrrdHeader("uchar", "2 1 1", "spacings: -2 1 nan\n") + "ab");
  EXPECT_EQ(loadVolume(path("neg.nrrd")).spacing(), glm::dvec3(2, 1, 1));
}

TEST_F(Readers, NrrdBigEndianIsSwapped) {
  std::string data("\x01\x02\x00\x03\xff\xfe", 6);
  writeFile(path("be.nrrd"), nrrdHeader("short", "3 1 1", "endian: big\n") + data);
  Volume v = loadVolume(path("be.nrrd"));
  EXPECT_EQ(v.raw(0), 258);
  EXPECT_EQ(v.raw(1), 3);
  EXPECT_EQ(v.raw(2), -2);
}

TEST_F(Readers, NrrdTypesOutsideTheFourAreHandled) {
  // double -> f32 (documented conversion)
  double d[3] = {-1.5, 0.25, 1e30};
  writeFile(path("d.nrrd"), nrrdHeader("double", "3 1 1", "endian: little\n") +
                                std::string(reinterpret_cast<const char*>(d), sizeof d));
  Volume v = loadVolume(path("d.nrrd"));
  EXPECT_EQ(v.type(), VoxelType::F32);
  EXPECT_EQ(v.raw(0), -1.5);
  EXPECT_EQ(v.raw(1), 0.25);
  EXPECT_FLOAT_EQ(static_cast<float>(v.raw(2)), 1e30f);
  double big[1] = {1e300};
  writeFile(path("big.nrrd"), nrrdHeader("double", "1 1 1", "endian: little\n") +
                                  std::string(reinterpret_cast<const char*>(big), sizeof big));
  expectLoadError(path("big.nrrd"), "float range");
  // Others: an error that names the type.
  writeFile(path("i.nrrd"), nrrdHeader("int", "2 1 1", "endian: little\n") + std::string(8, '\0'));
  expectLoadError(path("i.nrrd"), "'int'");
  writeFile(path("c.nrrd"), nrrdHeader("signed char", "2 1 1") + std::string(2, '\0'));
  expectLoadError(path("c.nrrd"), "not supported");
  writeFile(path("u.nrrd"), nrrdHeader("quaternion", "2 1 1") + std::string(2, '\0'));
  expectLoadError(path("u.nrrd"));
}

TEST_F(Readers, NrrdAxisCount) {
  writeFile(path("4d.nrrd"), nrrdHeader("uchar", "1 2 3 4", "spacings: nan 2 3 4\n") + std::string(24, '\x05'));
  Volume v = loadVolume(path("4d.nrrd"));
  EXPECT_EQ(v.dims(), (Dims{2, 3, 4}));
  EXPECT_EQ(v.spacing(), glm::dvec3(2, 3, 4));
  writeFile(path("4dbad.nrrd"), nrrdHeader("uchar", "2 2 3 4") + std::string(48, '\x05'));
  expectLoadError(path("4dbad.nrrd"), "3-D");
  writeFile(path("2d.nrrd"), nrrdHeader("uchar", "4 4") + std::string(16, '\x05'));
  expectLoadError(path("2d.nrrd"), "3-D");
}

TEST_F(Readers, NrrdNanVoxelsAreCounted) {
  Volume v(VoxelType::F32, {3, 2, 1});
  v.setRaw(0, 1);
  v.setRaw(1, std::numeric_limits<double>::quiet_NaN());
  v.setRaw(2, -4);
  v.setRaw(3, std::numeric_limits<double>::infinity());
  v.setRaw(4, std::numeric_limits<double>::quiet_NaN());
  v.setRaw(5, 2);
  writeNrrd(v, path("nan.nrrd"));
  Volume r = loadVolume(path("nan.nrrd"));
  EXPECT_EQ(r.nonFiniteCount(), 3u);
  EXPECT_EQ(r.dataMin(), -4);
  EXPECT_EQ(r.dataMax(), 2);
  EXPECT_EQ(r.value(1), 0.0);
  EXPECT_EQ(summarizeVolume(r).nonFiniteCount, 3u);
}

TEST_F(Readers, NiftiRoundTripsEveryType) {
  for (VoxelType t : kAllTypes)
    for (const char* ext : {".nii", ".nii.gz"}) {
      SCOPED_TRACE(std::string(voxelTypeName(t)) + ext);
      Volume v = makePattern(t);
      std::string p = path(std::string("v_") + voxelTypeName(t) + ext);
      writeNifti(v, p);
      expectSameVolume(v, loadVolume(p));
    }
}

TEST_F(Readers, NiftiBigEndian) {
  for (VoxelType t : kAllTypes) {
    SCOPED_TRACE(voxelTypeName(t));
    Volume v = makePattern(t);
    writeNifti(v, path("be.nii"), /*bigEndian=*/true);
    EXPECT_EQ(readFile(path("be.nii")).substr(0, 4), std::string("\0\0\x01\x5c", 4));  // 348, MSB first
    expectSameVolume(v, loadVolume(path("be.nii")));
    writeNifti(v, path("be.nii.gz"), true);
    expectSameVolume(v, loadVolume(path("be.nii.gz")));
  }
}

TEST_F(Readers, NiftiSpacingIsAbsolutePixdim) {
  Volume v = makePattern(VoxelType::U8, {3, 3, 3}, {1, 1, 1});
  writeNifti(v, path("p.nii"));
  patch(path("p.nii"), 80, -2.5f);  // pixdim[1]
  patch(path("p.nii"), 84, 0.0f);   // pixdim[2]: unknown, 1
  EXPECT_EQ(loadVolume(path("p.nii")).spacing(), glm::dvec3(2.5, 1, 1));
}

TEST_F(Readers, DenRoundTripAndByteOrder) {
  Volume v = makePattern(VoxelType::U8, {9, 4, 6}, {1, 1, 1});
  writeDen(v, path("v.den"));
  EXPECT_EQ(fs::file_size(path("v.den")), 62u + 9 * 4 * 6);
  expectSameVolume(v, loadVolume(path("v.den")));
  // The same header written big-endian (version 0x0100 on disk as 00 01) reads the same.
  std::string s = readFile(path("v.den"));
  for (std::size_t i = 0; i < 58; i += 2) std::swap(s[i], s[i + 1]);
  std::swap(s[58], s[61]);
  std::swap(s[59], s[60]);
  writeFile(path("be.den"), s);
  expectSameVolume(v, loadVolume(path("be.den")));
  EXPECT_THROW(writeDen(makePattern(VoxelType::U16), path("x.den")), Error);
}

TEST_F(Readers, RawRoundTripsEveryTypeAndEndian) {
  for (VoxelType t : kAllTypes)
    for (bool big : {false, true}) {
      SCOPED_TRACE(std::string(voxelTypeName(t)) + (big ? " big" : " little"));
      Volume v = makePattern(t);
      std::string p = path(std::string("v_") + voxelTypeName(t) + (big ? "_be" : "") + ".raw");
      writeRaw(v, p, big);
      RawOptions o;
      o.dims = v.dims();
      o.type = t;
      o.spacing = v.spacing();
      o.bigEndian = big;
      expectSameVolume(v, loadVolume(p, o));
    }
  // A 2-byte type read in the wrong byte order differs.
  Volume v = makePattern(VoxelType::U16);
  writeRaw(v, path("le.raw"));
  RawOptions o = rawOpts(v.dims(), VoxelType::U16, v.spacing(), true);
  EXPECT_NE(loadVolume(path("le.raw"), o).raw(1), v.raw(1));
}

// ---------------------------------------------------------------- dispatch and parsing

TEST_F(Readers, DispatchByExtension) {
  Volume v = makePattern(VoxelType::I16);
  writeNrrd(v, path("UPPER.NRRD"));
  expectSameVolume(v, loadVolume(path("UPPER.NRRD")));
  writeNifti(v, path("upper.nii.gz"));
  fs::copy_file(path("upper.nii.gz"), path("UPPER.NII.GZ"));
  expectSameVolume(v, loadVolume(path("UPPER.NII.GZ")));
  fs::copy_file(path("upper.nii.gz"), path("mixed.Nii.gz"));
  expectLoadError(path("mixed.Nii.gz"), "one case");
  writeRaw(v, path("data.bin"));
  expectLoadError(path("data.bin"), "unknown file format");
  RawOptions o = rawOpts(v.dims(), VoxelType::I16, v.spacing());
  expectSameVolume(v, loadVolume(path("data.bin"), o));  // any name with --dims is raw
  // Self-describing formats: --spacing overrides, --dims/--type must agree.
  Volume s = loadVolume(path("UPPER.NRRD"), rawOpts({}, {}, glm::dvec3(3, 3, 3)));
  EXPECT_EQ(s.spacing(), glm::dvec3(3, 3, 3));
  expectLoadError(path("UPPER.NRRD"), "--dims", rawOpts(Dims{1, 2, 3}));
  expectLoadError(path("UPPER.NRRD"), "--type", rawOpts({}, VoxelType::U8));
  EXPECT_NO_THROW(loadVolume(path("UPPER.NRRD"), rawOpts(v.dims(), VoxelType::I16)));
  // Built-ins.
  Volume b = loadVolume("builtin:efield", rawOpts({}, {}, glm::dvec3(1, 2, 3)));
  EXPECT_EQ(b.spacing(), glm::dvec3(1, 2, 3));
  EXPECT_THROW(loadVolume("builtin:nope"), Error);
}

TEST_F(Readers, MissingFileAndDirectory) {
  for (const char* name : {"nope.nrrd", "nope.nhdr", "nope.nii", "nope.nii.gz", "nope.den", "nope.raw", "nope"}) {
    std::string p = path(name);
    expectLoadError(p, "cannot open '" + p + "': No such file or directory");
  }
  // A folder is read as a DICOM series or TIFF stack (docs/file-formats.md); an empty one is not.
  expectLoadError(dir_.string(), "holds no DICOM or TIFF slice file");
}

TEST(Parse, Dims) {
  EXPECT_EQ(parseDims("181x217x181"), (Dims{181, 217, 181}));
  EXPECT_EQ(parseDims(" 1X2x3 "), (Dims{1, 2, 3}));
  for (const char* bad : {"", "181", "181x217", "1x2x3x4", "0x1x1", "-1x2x3", "+1x2x3", "1x2xz",
                          "1.5x2x3", "1x2x3abc", "1xx3", "99999999999999999999x1x1", "1 x2x3"})
    EXPECT_THROW(parseDims(bad), Error) << bad;
}

TEST(Parse, Spacing) {
  EXPECT_EQ(parseSpacing("1,1,2.5"), glm::dvec3(1, 1, 2.5));
  EXPECT_EQ(parseSpacing("0.5"), glm::dvec3(0.5, 0.5, 0.5));
  EXPECT_EQ(parseSpacing(" 1e-3, 2 ,3"), glm::dvec3(1e-3, 2, 3));
  for (const char* bad : {"", "1,2", "1,2,3,4", "0,1,1", "-1,1,1", "a,b,c", "1,,2", "nan,1,1",
                          "inf,1,1", "1,2,3x", "1e999,1,1"})
    EXPECT_THROW(parseSpacing(bad), Error) << bad;
}

// ---------------------------------------------------------------- the Debian sample files

TEST(RealFiles, Ch2) {
  if (!fs::exists(kCh2)) GTEST_SKIP() << kCh2 << " not installed (mricron-data)";
  Volume v = loadVolume(kCh2);
  EXPECT_EQ(v.dims(), (Dims{181, 217, 181}));
  EXPECT_EQ(v.type(), VoxelType::U8);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(v.spacing()[a], 1.0, 1e-6);
  EXPECT_GT(v.dataMax(), 0);
  std::size_t nonzero = 0;
  for (std::size_t i = 0; i < v.voxelCount(); ++i) nonzero += v.raw(i) != 0;
  EXPECT_GT(nonzero, v.voxelCount() / 10);
  std::string info = describeVolume(v, kCh2);
  EXPECT_NE(info.find("181 x 217 x 181"), std::string::npos) << info;
  EXPECT_NE(info.find("u8"), std::string::npos);
}

TEST(RealFiles, Ch2Better) {
  if (!fs::exists(kCh2Better)) GTEST_SKIP() << kCh2Better << " not installed (mricron-data)";
  Volume v = loadVolume(kCh2Better);
  EXPECT_EQ(v.dims(), (Dims{301, 370, 316}));
  EXPECT_LT(v.dataMin(), v.dataMax());
}

TEST(RealFiles, BrainSmallDen) {
  if (!fs::exists(kBrainSmall)) GTEST_SKIP() << kBrainSmall << " not installed (libvolpack1-dev)";
  Volume v = loadVolume(kBrainSmall);
  EXPECT_EQ(v.dims(), (Dims{128, 128, 84}));
  EXPECT_EQ(v.type(), VoxelType::U8);
  EXPECT_EQ(v.spacing(), glm::dvec3(1, 1, 1));
  EXPECT_LT(v.dataMin(), v.dataMax());
}

// ---------------------------------------------------------------- bad input: NRRD

TEST_F(Readers, NrrdBadInput) {
  Volume v = makePattern(VoxelType::U16, {16, 16, 16});
  // Truncated data, attached and detached, raw and gzip.
  writeNrrd(v, path("t.nrrd"));
  truncateTo(path("t.nrrd"), fs::file_size(path("t.nrrd")) - 100);
  expectLoadError(path("t.nrrd"), "cannot read NRRD");
  writeNrrd(v, path("t.nhdr"));
  truncateTo(path("t.raw"), 1000);
  expectLoadError(path("t.nhdr"));
  writeNrrd(v, path("tg.nrrd"), {.gzip = true});
  truncateTo(path("tg.nrrd"), fs::file_size(path("tg.nrrd")) - 60);
  expectLoadError(path("tg.nrrd"));
  // Truncated header.
  writeNrrd(v, path("th.nrrd"));
  truncateTo(path("th.nrrd"), 30);
  expectLoadError(path("th.nrrd"));
  // Detached data missing.
  writeNrrd(v, path("m.nhdr"));
  fs::remove(path("m.raw"));
  expectLoadError(path("m.nhdr"));
  // Corrupt gzip stream.
  writeNrrd(v, path("cg.nrrd"), {.gzip = true});
  std::size_t dataAt = readFile(path("cg.nrrd")).find("\n\n") + 2;
  corrupt(path("cg.nrrd"), dataAt + 12, 40);
  expectLoadError(path("cg.nrrd"));
  writeNrrd(makeNoise(VoxelType::U8, {64, 64, 64}), path("cg2.nrrd"), {.gzip = true});
  corrupt(path("cg2.nrrd"), fs::file_size(path("cg2.nrrd")) / 2, 64);
  expectLoadError(path("cg2.nrrd"));
  writeNrrd(makeNoise(VoxelType::U8, {64, 64, 64}), path("crc.nrrd"), {.gzip = true});
  corrupt(path("crc.nrrd"), fs::file_size(path("crc.nrrd")) - 8, 4);
  expectLoadError(path("crc.nrrd"));
  writeNrrd(makeNoise(VoxelType::U8, {64, 64, 64}), path("trailer.nrrd"), {.gzip = true});
  truncateTo(path("trailer.nrrd"), fs::file_size(path("trailer.nrrd")) - 6);
  expectLoadError(path("trailer.nrrd"));
  // Headers that lie about the size, zero and absurd dims, unknown type.
  writeFile(path("lie.nrrd"), nrrdHeader("uchar", "4 4 4") + std::string(10, 'x'));
  expectLoadError(path("lie.nrrd"));
  writeFile(path("zero.nrrd"), nrrdHeader("uchar", "0 4 4"));
  expectLoadError(path("zero.nrrd"));
  writeFile(path("absurd.nrrd"), nrrdHeader("uchar", "100000 100000 100000") + std::string(10, 'x'));
  expectLoadError(path("absurd.nrrd"), "memory");
  writeFile(path("absurd2.nrrd"), nrrdHeader("float", "4000000000 4000000000 4000000000") + "x");
  expectLoadError(path("absurd2.nrrd"));
  writeFile(path("type.nrrd"), nrrdHeader("voxels", "2 2 2") + std::string(8, 'x'));
  expectLoadError(path("type.nrrd"));
  // Empty file, garbage.
  writeFile(path("empty.nrrd"), "");
  expectLoadError(path("empty.nrrd"));
  writeFile(path("garbage.nhdr"), std::string(300, '\x9c'));
  expectLoadError(path("garbage.nhdr"));
}

// ---------------------------------------------------------------- bad input: NIfTI

TEST_F(Readers, NiftiBadInput) {
  Volume v = makePattern(VoxelType::I16, {16, 16, 16});
  // Truncated: inside the data, inside the header; compressed too.
  writeNifti(v, path("t.nii"));
  truncateTo(path("t.nii"), fs::file_size(path("t.nii")) - 100);
  expectLoadError(path("t.nii"), "only");
  writeNifti(v, path("th.nii"));
  truncateTo(path("th.nii"), 200);
  expectLoadError(path("th.nii"));
  writeNifti(v, path("t.nii.gz"));
  truncateTo(path("t.nii.gz"), fs::file_size(path("t.nii.gz")) / 2);
  expectLoadError(path("t.nii.gz"));
  writeNifti(v, path("th.nii.gz"));
  truncateTo(path("th.nii.gz"), 40);
  expectLoadError(path("th.nii.gz"));
  // Corrupt gzip stream.
  writeNifti(v, path("c.nii.gz"));
  corrupt(path("c.nii.gz"), 14, 40);
  expectLoadError(path("c.nii.gz"));
  // ...in the middle of the data of a large, incompressible image (the header reads fine),
  // and in the gzip trailer's CRC only (all data decompresses; the check fails).
  Volume noise = makeNoise(VoxelType::I16, {64, 64, 64});
  writeNifti(noise, path("c2.nii.gz"));
  ASSERT_GT(fs::file_size(path("c2.nii.gz")), 400000u);
  corrupt(path("c2.nii.gz"), fs::file_size(path("c2.nii.gz")) / 2, 64);
  expectLoadError(path("c2.nii.gz"), "voxel data");
  writeNifti(noise, path("crc.nii.gz"));
  corrupt(path("crc.nii.gz"), fs::file_size(path("crc.nii.gz")) - 8, 4);
  expectLoadError(path("crc.nii.gz"), "corrupt");
  // Header that lies: dims larger than the data (plain and compressed).
  writeNifti(v, path("lie.nii"));
  patch(path("lie.nii"), 42, std::int16_t{64});  // dim[1]
  expectLoadError(path("lie.nii"), "only");
  writeNifti(v, path("lie_src.nii"));
  patch(path("lie_src.nii"), 46, std::int16_t{400});  // dim[3]
  gzipFile(path("lie_src.nii"), path("lie.nii.gz"));
  expectLoadError(path("lie.nii.gz"), "could not read the voxel data");
  // Zero, negative and absurd dims; unknown and unsupported types; extra dimensions.
  writeNifti(v, path("zero.nii"));
  patch(path("zero.nii"), 44, std::int16_t{0});  // dim[2]
  expectLoadError(path("zero.nii"));
  writeNifti(v, path("neg.nii"));
  patch(path("neg.nii"), 44, std::int16_t{-5});
  expectLoadError(path("neg.nii"));
  writeNifti(v, path("absurd.nii"));
  for (int d = 1; d <= 3; ++d) patch(path("absurd.nii"), 40 + 2 * d, std::int16_t{32767});
  expectLoadError(path("absurd.nii"), "memory");
  writeNifti(v, path("f64.nii"));
  patch(path("f64.nii"), 70, std::int16_t{64});  // DT_FLOAT64
  patch(path("f64.nii"), 72, std::int16_t{64});  // bitpix
  expectLoadError(path("f64.nii"), "FLOAT64");
  writeNifti(v, path("unk.nii"));
  patch(path("unk.nii"), 70, std::int16_t{12345});
  expectLoadError(path("unk.nii"));
  writeNifti(v, path("4d.nii"));
  patch(path("4d.nii"), 40, std::int16_t{4});  // dim[0]
  patch(path("4d.nii"), 48, std::int16_t{2});  // dim[4]
  expectLoadError(path("4d.nii"));
  // Empty file, garbage, not NIfTI.
  writeFile(path("empty.nii"), "");
  expectLoadError(path("empty.nii"));
  writeFile(path("empty.nii.gz"), "");
  expectLoadError(path("empty.nii.gz"));
  writeFile(path("garbage.nii.gz"), std::string(4000, '\x5a'));
  expectLoadError(path("garbage.nii.gz"));
}

// ---------------------------------------------------------------- bad input: .den and raw

TEST_F(Readers, DenBadInput) {
  Volume v = makePattern(VoxelType::U8, {10, 10, 10});
  writeDen(v, path("t.den"));
  truncateTo(path("t.den"), 500);
  expectLoadError(path("t.den"), "file has 500 bytes");
  writeDen(v, path("th.den"));
  truncateTo(path("th.den"), 30);
  expectLoadError(path("th.den"), "header");
  writeDen(v, path("long.den"));
  writeFile(path("long.den"), readFile(path("long.den")) + "extra");
  expectLoadError(path("long.den"), "bytes");
  writeDen(v, path("lie.den"));
  patch(path("lie.den"), 50, std::int16_t{20});  // map_len[0]: dims larger than the data
  expectLoadError(path("lie.den"), "inconsistent");
  patch(path("lie.den"), 58, std::int32_t{20 * 10 * 10});  // ...and a matching count
  expectLoadError(path("lie.den"), "bytes");
  writeDen(v, path("zero.den"));
  patch(path("zero.den"), 52, std::int16_t{0});
  patch(path("zero.den"), 58, std::int32_t{0});
  expectLoadError(path("zero.den"), "invalid dimensions");
  writeDen(v, path("neg.den"));
  patch(path("neg.den"), 52, std::int16_t{-10});
  patch(path("neg.den"), 58, std::int32_t{-1000});
  expectLoadError(path("neg.den"), "invalid dimensions");
  writeDen(v, path("absurd.den"));
  for (int a = 0; a < 3; ++a) patch(path("absurd.den"), 50 + 2 * a, std::int16_t{32767});
  patch(path("absurd.den"), 58, std::int32_t{-32769});  // 32767^3 mod 2^32 as int32
  expectLoadError(path("absurd.den"));
  writeDen(v, path("magic.den"));
  patch(path("magic.den"), 0, std::int16_t{7});
  expectLoadError(path("magic.den"), "not a density file");
  writeFile(path("empty.den"), "");
  expectLoadError(path("empty.den"));
}

TEST_F(Readers, RawBadInput) {
  Volume v = makePattern(VoxelType::F32, {8, 8, 8});
  writeRaw(v, path("v.raw"));
  RawOptions o = rawOpts(Dims{8, 8, 9}, VoxelType::F32);
  expectLoadError(path("v.raw"), "needs 2304 bytes but the file has 2048 bytes", o);
  o.dims = Dims{8, 8, 4};
  expectLoadError(path("v.raw"), "needs 1024 bytes but the file has 2048 bytes", o);
  o.dims = Dims{100000, 100000, 100000};
  expectLoadError(path("v.raw"), "memory", o);
  o.dims = Dims{0, 8, 8};
  expectLoadError(path("v.raw"), "at least 1", o);
  expectLoadError(path("v.raw"), "--dims", {});  // a .raw without dims
  expectLoadError(path("v.raw"), "--type", rawOpts(Dims{8, 8, 8}));
  writeFile(path("empty.raw"), "");
  expectLoadError(path("empty.raw"), "the file has 0 bytes", rawOpts(Dims{1, 1, 1}, VoxelType::U8));
}

// ---------------------------------------------------------------- describeVolume

TEST(VolumeInfo, SummaryOfAKnownVolume) {
  Volume v(VoxelType::U8, {2, 2, 2}, {1, 2, 3});
  const double values[8] = {0, 0, 0, 0, 128, 128, 255, 255};
  for (int i = 0; i < 8; ++i) v.setRaw(i, values[i]);
  v.updateStatistics();
  VolumeSummary s = summarizeVolume(v);
  EXPECT_EQ(s.extent, glm::dvec3(1, 2, 3));
  EXPECT_EQ(s.histogram[0], 4u);
  EXPECT_EQ(s.histogram[8], 2u);
  EXPECT_EQ(s.histogram[15], 2u);
  EXPECT_EQ(s.finiteCount, 8u);
  EXPECT_EQ(s.p1, 0);
  EXPECT_EQ(s.p50, 0);
  EXPECT_EQ(s.p99, 255);
  std::string text = describeVolume(v, "test");
  for (const char* want : {"source:      test", "2 x 2 x 2", "u8", "1, 2, 3", "0 .. 255", "p99 255", "####"})
    EXPECT_NE(text.find(want), std::string::npos) << want << "\n" << text;
}

TEST(VolumeInfo, FloatWithNonFinite) {
  Volume v(VoxelType::F32, {5, 1, 1});
  const double values[5] = {1, std::nan(""), 3, std::numeric_limits<double>::infinity(), 2};
  for (int i = 0; i < 5; ++i) v.setRaw(i, values[i]);
  v.updateStatistics();
  VolumeSummary s = summarizeVolume(v);
  EXPECT_EQ(s.nonFiniteCount, 2u);
  EXPECT_EQ(s.finiteCount, 3u);
  EXPECT_EQ(s.p50, 2);
  EXPECT_EQ(s.histogram[0], 1u);
  EXPECT_EQ(s.histogram[8], 1u);
  EXPECT_EQ(s.histogram[15], 1u);
  EXPECT_NE(describeVolume(v, "f").find("non-finite:  2"), std::string::npos);

  Volume i16(VoxelType::I16, {3, 1, 1});
  i16.setRaw(0, -300);
  i16.setRaw(1, 5);
  i16.setRaw(2, 7);
  i16.updateStatistics();
  VolumeSummary t = summarizeVolume(i16);
  EXPECT_EQ(t.p1, -300);
  EXPECT_EQ(t.p50, 5);
  EXPECT_EQ(t.p99, 7);
}

}  // namespace
