// The format registry and the readers/writers that came with GDCM, VTK and libtiff
// (io/format_registry.h, io/dicom_series.h, io/image_formats.h): test data written here by
// those libraries' writers, round-tripped voxel for voxel with their placement, and broken
// in the ways real files break (truncated, missing or duplicate slices, mixed sizes, lying
// headers, two series without a choice), which must give one clear Error and never a crash.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/dicom_series.h"
#include "io/format_registry.h"
#include "io/image_formats.h"
#include "io/placement_io.h"
#include "io/volume_io.h"
#include "io/volume_writers.h"

using namespace tcvol;
namespace fs = std::filesystem;

namespace {

fs::path freshDir(const std::string& name) {
  fs::path p = fs::path(TCVOL_TEST_OUTPUT_DIR) / "formats" / name;  // one test per name
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// Voxels that differ from their neighbours, within the type's range.
Volume makeVolume(VoxelType type, const Dims& dims = {7, 5, 6}, glm::dvec3 spacing = {0.75, 0.5, 2.5}) {
  Volume v(type, dims, spacing);
  for (std::size_t i = 0; i < v.voxelCount(); ++i) {
    double x = 0;
    switch (type) {
      case VoxelType::U8: x = static_cast<double>((i * 37 + 11) % 256); break;
      case VoxelType::U16: x = static_cast<double>((i * 4099 + 7) % 65536); break;
      case VoxelType::I16: x = static_cast<double>((i * 97 + 7) % 4000) - 1024; break;  // CT-like
      case VoxelType::F32: x = (static_cast<double>(i) * 0.37 - 5.5) * 1.5e3; break;
    }
    v.setRaw(i, x);
  }
  v.updateStatistics();
  return v;
}

// A rotated, shifted placement (a rotation of 30 degrees about z, then 20 about x).
Placement obliquePlacement(PatientSpace space) {
  const double a = M_PI / 6, b = M_PI / 9;
  glm::dmat3 rz(glm::dvec3(std::cos(a), std::sin(a), 0), glm::dvec3(-std::sin(a), std::cos(a), 0), glm::dvec3(0, 0, 1));
  glm::dmat3 rx(glm::dvec3(1, 0, 0), glm::dvec3(0, std::cos(b), std::sin(b)), glm::dvec3(0, -std::sin(b), std::cos(b)));
  Placement p;
  p.space = space;
  p.direction = rx * rz;
  p.origin = {-101.5, 22.25, 37.125};
  return p;
}

void expectSameVoxels(const Volume& got, const Volume& want) {
  ASSERT_EQ(got.dims(), want.dims());
  ASSERT_EQ(got.type(), want.type());
  std::size_t bad = 0;
  for (std::size_t i = 0; i < want.voxelCount(); ++i)
    if (got.raw(i) != want.raw(i) && ++bad < 5) ADD_FAILURE() << "voxel " << i << ": " << got.raw(i) << " != " << want.raw(i);
  EXPECT_EQ(bad, 0u);
}

void expectPlacement(const Placement& got, const Placement& want, double tol = 1e-5) {
  EXPECT_EQ(patientSpaceName(got.space), std::string(patientSpaceName(want.space)));
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(got.origin[c], want.origin[c], tol * 100) << "origin " << c;
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(got.direction[c][r], want.direction[c][r], tol) << "axis " << c << " row " << r;
  }
}

// The one-line Error of `f`; fails the test when it does not throw or the message has no `part`.
template <class F>
std::string errorOf(F&& f, const std::string& part) {
  try {
    f();
  } catch (const Error& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.find('\n'), std::string::npos) << "not one line: " << m;
    EXPECT_NE(m.find(part), std::string::npos) << "'" << part << "' not in: " << m;
    return m;
  }
  ADD_FAILURE() << "no Error (expected one with '" << part << "')";
  return "";
}

void truncateFile(const fs::path& p, std::uintmax_t keep) { fs::resize_file(p, keep); }

void writeText(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

}  // namespace

// ---------------------------------------------------------------- registry

TEST(FormatRegistry, ExtensionsAndProbes) {
  EXPECT_EQ(formatByExtension("a/b/CT.NII.GZ")->name, "NIfTI");
  EXPECT_EQ(formatByExtension("x.mha")->name, "MetaImage");
  EXPECT_EQ(formatByExtension("x.tiff")->name, "TIFF");
  EXPECT_EQ(formatByExtension("x.vti")->name, "VTK image data");
  EXPECT_EQ(formatByExtension("x.nhdr")->name, "NRRD");
  EXPECT_EQ(formatByExtension("x.dat"), nullptr);
  EXPECT_EQ(stripFormatExtension("ch2.nii.gz"), "ch2");
  EXPECT_EQ(stripFormatExtension("head.mhd"), "head");
  // An unknown name is read by its first bytes: an NRRD and a DICOM slice without extension.
  fs::path d = freshDir("probe");
  Volume v = makeVolume(VoxelType::U8, {4, 3, 2});
  writeNrrd(v, (d / "vol.nrrd").string());
  fs::rename(d / "vol.nrrd", d / "vol.dat");
  expectSameVoxels(loadVolume((d / "vol.dat").string()), v);
  writeDicomSeries(v, (d / "series").string());
  fs::rename(d / "series" / "slice0001.dcm", d / "series" / "IM0001");
  LoadedVolume dl = loadVolumeDetailed((d / "series" / "IM0001").string());
  EXPECT_EQ(dl.format, "DICOM series");
  expectSameVoxels(dl.volume, v);
}

TEST(FormatRegistry, UnknownInputListsTheFormats) {
  fs::path d = freshDir("unknown");
  writeText(d / "notes.txt", "hello, not a volume");
  std::string m = errorOf([&] { loadVolume((d / "notes.txt").string()); }, "unknown file format");
  for (const char* name : {"NRRD", "NIfTI", "MetaImage", "TIFF", "VTK image data", "DICOM series"})
    EXPECT_NE(m.find(name), std::string::npos) << name;
  // A folder with no slice file is refused with the list too.
  errorOf([&] { loadVolume(d.string()); }, "no DICOM or TIFF slice file");
  errorOf([&] { loadVolume((d / "missing").string()); }, "No such file or directory");
  errorOf([&] { writerFor((d / "out.xyz").string()); }, "no writer");
}

// ---------------------------------------------------------------- DICOM

TEST(DicomSeries, RoundTripWithRescaleAndOrientation) {
  fs::path d = freshDir("dicom-rt");
  Volume v = makeVolume(VoxelType::I16);
  v.setPlacement(obliquePlacement(PatientSpace::LPS));
  DicomWriteOptions o;
  o.intercept = -1024;  // stored = value + 1024: the reader must add the intercept back
  writeDicomSeries(v, (d / "ct").string(), o);
  // Name order is not slice order: the reader sorts by position along the normal.
  std::vector<fs::path> files;
  for (auto& e : fs::directory_iterator(d / "ct")) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (std::size_t k = 0; k < files.size(); ++k)
    fs::rename(files[k], d / "ct" / ("z" + std::to_string(files.size() - k) + ".dcm"));
  LoadedVolume got = loadVolumeDetailed((d / "ct").string());
  EXPECT_EQ(got.format, "DICOM series");
  expectSameVoxels(got.volume, v);  // i16: the rescaled values are integers in its range
  EXPECT_NEAR(got.volume.spacing().x, 0.75, 1e-9);
  EXPECT_NEAR(got.volume.spacing().y, 0.5, 1e-9);
  EXPECT_NEAR(got.volume.spacing().z, 2.5, 1e-6);  // from the positions
  expectPlacement(got.volume.placement(), v.placement());
  ASSERT_FALSE(got.details.empty());
  EXPECT_NE(got.details[0].find("rescale slope/intercept applied"), std::string::npos);
  // One file of the series opens the whole series.
  expectSameVoxels(loadVolume((d / "ct" / "z3.dcm").string()), v);
}

TEST(DicomSeries, FractionalSlopeGivesFloat) {
  fs::path d = freshDir("dicom-slope");
  Volume v = makeVolume(VoxelType::I16, {5, 4, 3});
  DicomWriteOptions o;
  o.slope = 0.5;  // stored = 2 * value
  writeDicomSeries(v, (d / "s").string(), o);
  Volume got = loadVolume((d / "s").string());
  ASSERT_EQ(got.type(), VoxelType::F32);
  for (std::size_t i = 0; i < v.voxelCount(); ++i) ASSERT_EQ(got.raw(i), v.raw(i)) << i;
}

TEST(DicomSeries, UnsignedKeepsItsType) {
  fs::path d = freshDir("dicom-u16");
  Volume v = makeVolume(VoxelType::U16, {6, 3, 4}, {1, 1, 1});
  writeDicomSeries(v, (d / "s").string());
  Volume got = loadVolume((d / "s").string());
  expectSameVoxels(got, v);
  expectPlacement(got.placement(), Placement{PatientSpace::LPS, glm::dmat3(1.0), glm::dvec3(0.0)});
}

TEST(DicomSeries, MissingDuplicateAndTruncatedSlices) {
  fs::path d = freshDir("dicom-bad");
  Volume v = makeVolume(VoxelType::I16, {6, 5, 5});
  writeDicomSeries(v, (d / "missing").string());
  fs::remove(d / "missing" / "slice0002.dcm");
  errorOf([&] { loadVolume((d / "missing").string()); }, "missing slice");

  writeDicomSeries(v, (d / "dup").string());
  fs::copy_file(d / "dup" / "slice0002.dcm", d / "dup" / "copy.dcm");
  errorOf([&] { loadVolume((d / "dup").string()); }, "duplicate slice position");

  writeDicomSeries(v, (d / "trunc").string());
  const fs::path victim = d / "trunc" / "slice0003.dcm";
  truncateFile(victim, fs::file_size(victim) - 20);  // pixel data cut short
  errorOf([&] { loadVolume((d / "trunc").string()); }, "slice0003.dcm");
}

TEST(DicomSeries, MixedSizesTiltAndUnevenSpacing) {
  fs::path d = freshDir("dicom-mixed");
  Volume v = makeVolume(VoxelType::I16, {6, 5, 4});
  DicomWriteOptions o;
  o.seriesUid = "1.2.826.0.1.3680043.2.1143.424242";
  writeDicomSeries(v, (d / "a").string(), o);
  Volume narrow = makeVolume(VoxelType::I16, {5, 5, 6});  // same series UID, other size
  writeDicomSeries(narrow, (d / "b").string(), o);
  fs::rename(d / "b" / "slice0005.dcm", d / "a" / "other.dcm");
  errorOf([&] { loadVolume((d / "a").string()); }, "mixed slice sizes");

  // Slices shifted within their plane as they advance: a tilted gantry.
  Volume t = makeVolume(VoxelType::I16, {6, 5, 4});
  Placement p;
  p.space = PatientSpace::LPS;
  p.direction = glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0, 1, 0), glm::normalize(glm::dvec3(0, 0.3, 1)));
  t.setPlacement(p);
  writeDicomSeries(t, (d / "tilt").string());
  errorOf([&] { loadVolume((d / "tilt").string()); }, "gantry tilt");

  // Two series interleaved with different spacings: uneven spacing.
  Volume s1 = makeVolume(VoxelType::I16, {6, 5, 3}, {1, 1, 2});
  Volume s2 = makeVolume(VoxelType::I16, {6, 5, 2}, {1, 1, 3});
  o.seriesUid = "1.2.826.0.1.3680043.2.1143.434343";
  writeDicomSeries(s1, (d / "u1").string(), o);
  Placement shifted;
  shifted.space = PatientSpace::LPS;
  shifted.origin = {0, 0, 4.5};
  s2.setPlacement(shifted);
  writeDicomSeries(s2, (d / "u2").string(), o);  // slices at 4.5 and 7.5 after 0, 2, 4
  fs::rename(d / "u2" / "slice0000.dcm", d / "u1" / "x0.dcm");
  fs::rename(d / "u2" / "slice0001.dcm", d / "u1" / "x1.dcm");
  errorOf([&] { loadVolume((d / "u1").string()); }, "uneven slice spacing");
}

TEST(DicomSeries, TwoSeriesNeedAChoice) {
  fs::path d = freshDir("dicom-two");
  Volume a = makeVolume(VoxelType::I16, {6, 5, 3});
  Volume b = makeVolume(VoxelType::U16, {4, 4, 2});
  DicomWriteOptions oa, ob;
  oa.description = "first";
  oa.seriesUid = "1.2.826.0.1.3680043.2.1143.1";
  ob.description = "second";
  ob.seriesUid = "1.2.826.0.1.3680043.2.1143.2";
  writeDicomSeries(a, (d / "both").string(), oa);
  writeDicomSeries(b, (d / "b").string(), ob);
  for (auto& e : fs::directory_iterator(d / "b")) fs::rename(e.path(), d / "both" / ("b-" + e.path().filename().string()));
  const std::string m = errorOf([&] { loadVolume((d / "both").string()); }, "2 DICOM series");
  EXPECT_NE(m.find("\"first\""), std::string::npos) << m;
  EXPECT_NE(m.find("\"second\""), std::string::npos) << m;
  auto list = listDicomSeries((d / "both").string());
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[0].description, "first");
  EXPECT_EQ(list[1].files, 2u);
  expectSameVoxels(loadVolume((d / "both").string() + "#1"), a);
  LoadedVolume second = loadVolumeDetailed((d / "both").string() + "#2");
  expectSameVoxels(second.volume, b);
  EXPECT_EQ(second.details.size(), 3u);  // the series read and both found
  // A file of the second series picks it.
  expectSameVoxels(loadVolume((d / "both" / "b-slice0000.dcm").string()), b);
  errorOf([&] { loadVolume((d / "both").string() + "#3"); }, "no series #3");
}

// ---------------------------------------------------------------- MetaImage

TEST(MetaImage, RoundTripsEveryTypeAndPlacement) {
  fs::path d = freshDir("mha");
  for (VoxelType t : {VoxelType::U8, VoxelType::U16, VoxelType::I16, VoxelType::F32}) {
    Volume v = makeVolume(t);
    v.setPlacement(obliquePlacement(PatientSpace::LPS));
    for (bool z : {false, true})
      for (const char* ext : {".mha", ".mhd"}) {
        const std::string name = std::string(voxelTypeName(t)) + (z ? "-z" : "") + ext;
        writeMetaImage(v, (d / name).string(), z);
        LoadedVolume got = loadVolumeDetailed((d / name).string());
        EXPECT_EQ(got.format, "MetaImage");
        expectSameVoxels(got.volume, v);
        EXPECT_NEAR(got.volume.spacing().z, 2.5, 1e-9);
        expectPlacement(got.volume.placement(), v.placement(), 1e-9);
      }
  }
  // A RAS placement is written as the same place in LPS.
  Volume r = makeVolume(VoxelType::U8, {3, 3, 3});
  r.setPlacement(obliquePlacement(PatientSpace::RAS));
  writeMetaImage(r, (d / "ras.mha").string());
  Placement back = loadVolume((d / "ras.mha").string()).placement();
  EXPECT_EQ(back.space, PatientSpace::LPS);
  EXPECT_NEAR(back.origin.x, -r.placement().origin.x, 1e-9);
  EXPECT_NEAR(back.direction[1].y, -r.placement().direction[1].y, 1e-9);
}

TEST(MetaImage, MalformedFiles) {
  fs::path d = freshDir("mha-bad");
  Volume v = makeVolume(VoxelType::U16, {8, 8, 8});
  writeMetaImage(v, (d / "cut.mhd").string());
  truncateFile(d / "cut.raw", fs::file_size(d / "cut.raw") / 2);
  errorOf([&] { loadVolume((d / "cut.mhd").string()); }, "has 512 bytes, not 1024");
  writeMetaImage(v, (d / "cut.mha").string(), true);
  truncateFile(d / "cut.mha", fs::file_size(d / "cut.mha") - 40);
  errorOf([&] { loadVolume((d / "cut.mha").string()); }, "MetaImage");
  writeText(d / "huge.mhd",
            "ObjectType = Image\nNDims = 3\nDimSize = 100000 100000 100000\nElementType = MET_FLOAT\n"
            "ElementDataFile = huge.raw\n");
  writeText(d / "huge.raw", "tiny");
  errorOf([&] { loadVolume((d / "huge.mhd").string()); }, "more than this machine's");
  writeText(d / "rgb.mha", "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementNumberOfChannels = 3\n"
                           "ElementType = MET_UCHAR\nElementDataFile = LOCAL\n");
  errorOf([&] { loadVolume((d / "rgb.mha").string()); }, "channels");
  writeText(d / "int.mha", "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementType = MET_INT\nElementDataFile = LOCAL\n");
  errorOf([&] { loadVolume((d / "int.mha").string()); }, "MET_INT");
  writeText(d / "garbage.mha", "this is not a header at all");
  errorOf([&] { loadVolume((d / "garbage.mha").string()); }, "MetaImage");
  writeText(d / "nodata.mhd", "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\nElementDataFile = gone.raw\n");
  errorOf([&] { loadVolume((d / "nodata.mhd").string()); }, "gone.raw");
}

// ---------------------------------------------------------------- TIFF

TEST(Tiff, MultiPageAndFolderOfSlices) {
  fs::path d = freshDir("tiff");
  for (VoxelType t : {VoxelType::U8, VoxelType::U16, VoxelType::I16, VoxelType::F32})
    for (bool deflate : {false, true}) {
      Volume v = makeVolume(t, {9, 7, 5}, {0.25, 0.5, 1});
      const fs::path f = d / (std::string(voxelTypeName(t)) + (deflate ? "-z" : "") + ".tif");
      writeTiff(v, f.string(), deflate);
      LoadedVolume got = loadVolumeDetailed(f.string());
      EXPECT_EQ(got.format, "TIFF");
      expectSameVoxels(got.volume, v);
      EXPECT_NEAR(got.volume.spacing().x, 0.25, 1e-6);  // from the resolution tags
      EXPECT_NEAR(got.volume.spacing().y, 0.5, 1e-6);
    }
  // A folder of single-page slices, numbered without padding: slice2 comes before slice10.
  Volume v = makeVolume(VoxelType::U16, {6, 4, 12});
  fs::create_directories(d / "stack");
  const std::size_t slice = static_cast<std::size_t>(6 * 4);
  for (int k = 0; k < 12; ++k) {
    Volume s(VoxelType::U16, {6, 4, 1});
    for (std::size_t i = 0; i < slice; ++i) s.setRaw(i, v.raw(k * slice + i));
    writeTiff(s, (d / "stack" / ("slice" + std::to_string(k + 1) + ".tif")).string());
  }
  writeText(d / "stack" / "readme.txt", "not a slice");
  expectSameVoxels(loadVolume((d / "stack").string()), v);
}

TEST(Tiff, MalformedStacks) {
  fs::path d = freshDir("tiff-bad");
  Volume v = makeVolume(VoxelType::U16, {32, 32, 4});
  writeTiff(v, (d / "cut.tif").string());
  truncateFile(d / "cut.tif", fs::file_size(d / "cut.tif") / 2);
  errorOf([&] { loadVolume((d / "cut.tif").string()); }, "TIFF");
  writeText(d / "liar.tif", std::string("II*\0", 4) + "\x08\0\0\0garbage-not-a-directory");
  errorOf([&] { loadVolume((d / "liar.tif").string()); }, "TIFF");
  fs::create_directories(d / "mixed");
  writeTiff(makeVolume(VoxelType::U16, {6, 4, 1}), (d / "mixed" / "a1.tif").string());
  writeTiff(makeVolume(VoxelType::U16, {5, 4, 1}), (d / "mixed" / "a2.tif").string());
  errorOf([&] { loadVolume((d / "mixed").string()); }, "mixed page sizes");
  fs::create_directories(d / "multi");
  writeTiff(makeVolume(VoxelType::U8, {6, 4, 1}), (d / "multi" / "a1.tif").string());
  writeTiff(makeVolume(VoxelType::U8, {6, 4, 3}), (d / "multi" / "a2.tif").string());
  errorOf([&] { loadVolume((d / "multi").string()); }, "one page per file");
}

// ---------------------------------------------------------------- VTK image data, NIfTI-2

TEST(Vti, RoundTripWithOriginAndDirection) {
  fs::path d = freshDir("vti");
  for (VoxelType t : {VoxelType::U8, VoxelType::U16, VoxelType::I16, VoxelType::F32}) {
    Volume v = makeVolume(t);
    v.setPlacement(obliquePlacement(PatientSpace::Unlabeled));
    const fs::path f = d / (std::string(voxelTypeName(t)) + ".vti");
    writeVti(v, f.string());
    LoadedVolume got = loadVolumeDetailed(f.string());
    EXPECT_EQ(got.format, "VTK image data");
    expectSameVoxels(got.volume, v);
    EXPECT_NEAR(got.volume.spacing().z, 2.5, 1e-9);
    expectPlacement(got.volume.placement(), v.placement(), 1e-9);
  }
}

TEST(Vti, MalformedFiles) {
  fs::path d = freshDir("vti-bad");
  Volume v = makeVolume(VoxelType::F32, {16, 16, 16});
  writeVti(v, (d / "cut.vti").string());
  truncateFile(d / "cut.vti", fs::file_size(d / "cut.vti") / 2);
  errorOf([&] { loadVolume((d / "cut.vti").string()); }, "cannot read VTK image data");
  writeText(d / "huge.vti",
            "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
            "<ImageData WholeExtent=\"0 99999 0 99999 0 99999\" Origin=\"0 0 0\" Spacing=\"1 1 1\">\n"
            "<Piece Extent=\"0 99999 0 99999 0 99999\"><PointData Scalars=\"s\">"
            "<DataArray type=\"Float32\" Name=\"s\" format=\"ascii\">1 2 3</DataArray></PointData></Piece>\n"
            "</ImageData></VTKFile>\n");
  errorOf([&] { loadVolume((d / "huge.vti").string()); }, "more than this machine's");
  writeText(d / "garbage.vti", "<?xml version=\"1.0\"?><VTKFile type=\"ImageData\"><ImageData");
  errorOf([&] { loadVolume((d / "garbage.vti").string()); }, "cannot read VTK image data");
}

TEST(Nifti2, RoundTripWithSform) {
  fs::path d = freshDir("nifti2");
  for (VoxelType t : {VoxelType::U8, VoxelType::U16, VoxelType::I16, VoxelType::F32})
    for (const char* ext : {".nii", ".nii.gz"}) {
      Volume v = makeVolume(t);
      v.setPlacement(obliquePlacement(PatientSpace::RAS));
      const fs::path f = d / (std::string(voxelTypeName(t)) + ext);
      writeNifti2(v, f.string());
      LoadedVolume got = loadVolumeDetailed(f.string());
      EXPECT_EQ(got.format, "NIfTI");
      ASSERT_FALSE(got.details.empty());
      EXPECT_EQ(got.details[0], "version:     NIfTI-2");
      expectSameVoxels(got.volume, v);
      EXPECT_NEAR(got.volume.spacing().z, 2.5, 1e-6);
      expectPlacement(got.volume.placement(), v.placement());
    }
  // An LPS placement (from DICOM) is written as the same place in RAS.
  Volume l = makeVolume(VoxelType::I16, {4, 4, 4});
  l.setPlacement(obliquePlacement(PatientSpace::LPS));
  writeNifti2(l, (d / "lps.nii").string());
  Placement back = loadVolume((d / "lps.nii").string()).placement();
  EXPECT_EQ(back.space, PatientSpace::RAS);
  EXPECT_NEAR(back.origin.y, -l.placement().origin.y, 1e-4);
  EXPECT_NEAR(back.direction[0].x, -l.placement().direction[0].x, 1e-5);
}

TEST(Nifti2, MalformedFiles) {
  fs::path d = freshDir("nifti2-bad");
  // Found by fuzz_nifti: NIfTI-1's 348-byte header size with the NIfTI-2 magic made VTK's
  // reader fault (SIGBUS); the header is checked before VTK sees it.
  const fs::path crash = fs::path(TCVOL_ASSET_DIR) / ".." / "tests" / "fuzz" / "corpus" / "nifti" / "regression-nifti1-size-nifti2-magic.nii";
  ASSERT_TRUE(fs::exists(crash));
  errorOf([&] { loadVolume(crash.string()); }, "header size");
  {
    Volume one = makeVolume(VoxelType::U8, {4, 4, 4});
    writeNifti2(one, (d / "zero-dims.nii").string());
    std::fstream f(d / "zero-dims.nii", std::ios::in | std::ios::out | std::ios::binary);
    const std::int64_t zero = 0;
    f.seekp(16);  // dim[0]
    f.write(reinterpret_cast<const char*>(&zero), 8);
  }
  errorOf([&] { loadVolume((d / "zero-dims.nii").string()); }, "dim[0]");
  Volume v = makeVolume(VoxelType::F32, {16, 16, 16});
  writeNifti2(v, (d / "cut.nii").string());
  truncateFile(d / "cut.nii", fs::file_size(d / "cut.nii") / 2);
  errorOf([&] { loadVolume((d / "cut.nii").string()); }, "NIfTI-2");
  writeNifti2(v, (d / "cut.nii.gz").string());
  truncateFile(d / "cut.nii.gz", fs::file_size(d / "cut.nii.gz") / 2);
  errorOf([&] { loadVolume((d / "cut.nii.gz").string()); }, "NIfTI-2");
}

// ---------------------------------------------------------------- NIfTI-1 and NRRD placement

TEST(Placement, Nifti1AndNrrdRoundTrip) {
  fs::path d = freshDir("placement");
  Volume v = makeVolume(VoxelType::I16);
  v.setPlacement(obliquePlacement(PatientSpace::RAS));
  writeNifti(v, (d / "a.nii.gz").string());
  Volume n = loadVolume((d / "a.nii.gz").string());
  expectSameVoxels(n, v);
  expectPlacement(n.placement(), v.placement());
  for (PatientSpace s : {PatientSpace::RAS, PatientSpace::LPS, PatientSpace::Unlabeled}) {
    v.setPlacement(obliquePlacement(s));
    writeNrrd(v, (d / "a.nrrd").string());
    Volume r = loadVolume((d / "a.nrrd").string());
    expectSameVoxels(r, v);
    EXPECT_NEAR(r.spacing().z, 2.5, 1e-9);
    expectPlacement(r.placement(), v.placement(), 1e-9);
    fs::remove(d / "a.nrrd");
  }
  // No placement in, none out.
  Volume plain = makeVolume(VoxelType::U8);
  writeNifti(plain, (d / "plain.nii").string());
  EXPECT_EQ(loadVolume((d / "plain.nii").string()).placement().space, PatientSpace::None);
}

// ---------------------------------------------------------------- every format, end to end

TEST(Convert, DicomToEveryWriterKeepsVoxelsAndPlacement) {
  fs::path d = freshDir("convert");
  Volume v = makeVolume(VoxelType::I16);
  v.setPlacement(obliquePlacement(PatientSpace::LPS));
  writeDicomSeries(v, (d / "ct").string());
  Volume in = loadVolume((d / "ct").string());
  for (const char* name : {"o.nrrd", "o.nii.gz", "o.mha", "o.tif", "o.vti", "dcm2"}) {
    const std::string out = (d / name).string();
    writerFor(out).write(in, out);
    Volume back = loadVolume(out);
    expectSameVoxels(back, v);
    if (std::string(name) != "o.tif") {  // TIFF has no placement
      const Placement want = io_detail::convertSpace(v.placement(), back.placement().space);
      Placement got = back.placement();
      if (got.space == PatientSpace::Unlabeled) got.space = want.space;  // .vti names no convention
      expectPlacement(got, want, 1e-4);
    }
  }
}
