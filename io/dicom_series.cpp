// DICOM series through GDCM: gdcm::Scanner reads the tags of every file of the folder (the
// series, positions, orientations, sizes), gdcm::ImageReader decodes each slice's pixels
// (every transfer syntax GDCM has a codec for), gdcm::ImageWriter writes slices.
#include "io/dicom_series.h"

#include <gdcmAttribute.h>
#include <gdcmDataElement.h>
#include <gdcmExplicitDataElement.h>
#include <gdcmImplicitDataElement.h>
#include <gdcmFile.h>
#include <gdcmImage.h>
#include <gdcmImageReader.h>
#include <gdcmImageWriter.h>
#include <gdcmMediaStorage.h>
#include <gdcmScanner.h>
#include <gdcmTag.h>
#include <gdcmTrace.h>
#include <gdcmUIDGenerator.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <sstream>

#include <glm/geometric.hpp>

#include "io/file_util.h"

namespace tcvol {
namespace fs = std::filesystem;
namespace {

const gdcm::Tag kSeriesUid(0x0020, 0x000e), kSeriesDescription(0x0008, 0x103e), kModality(0x0008, 0x0060),
    kPosition(0x0020, 0x0032), kOrientation(0x0020, 0x0037), kRows(0x0028, 0x0010),
    kColumns(0x0028, 0x0011), kPixelSpacing(0x0028, 0x0030), kSliceThickness(0x0018, 0x0050),
    kFrames(0x0028, 0x0008);

std::string num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.6g", x);
  return buf;
}

std::string clean(const char* v) {  // a tag's text without DICOM's padding
  if (!v) return "";
  std::string s(v);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
  auto b = s.find_first_not_of(' ');
  return b == std::string::npos ? "" : s.substr(b);
}

// "a\b\c" -> numbers; empty when the text is missing or not all numbers.
std::vector<double> numbers(const std::string& text) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string part;
  while (std::getline(in, part, '\\')) {
    char* end = nullptr;
    double v = std::strtod(part.c_str(), &end);
    if (end == part.c_str() || !std::isfinite(v)) return {};
    out.push_back(v);
  }
  return out;
}

struct Scan {
  std::vector<std::string> files;  // the DICOM files of the folder, sorted by name
  gdcm::Scanner scanner;
};

// Scans the regular files of `folder` (not its sub-folders).
void scanFolder(const std::string& folder, Scan& scan) {
  std::vector<std::string> all;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(folder, ec))
    if (e.is_regular_file()) all.push_back(e.path().string());
  if (ec) throw Error("cannot read folder '" + folder + "': " + ec.message());
  std::sort(all.begin(), all.end());
  for (const auto& t : {kSeriesUid, kSeriesDescription, kModality, kPosition, kOrientation, kRows, kColumns,
                        kPixelSpacing, kSliceThickness, kFrames})
    scan.scanner.AddTag(t);
  scan.scanner.Scan(all);
  // Images only: a DICOMDIR or a report in the folder has no Rows.
  for (const auto& f : all)
    if (scan.scanner.IsKey(f.c_str()) && !clean(scan.scanner.GetValue(f.c_str(), kRows)).empty())
      scan.files.push_back(f);
}

std::string value(const Scan& s, const std::string& f, const gdcm::Tag& t) {
  return clean(s.scanner.GetValue(f.c_str(), t));
}

struct Grouped {
  std::vector<DicomSeriesInfo> series;
  std::vector<std::vector<std::string>> files;  // per series
};

Grouped group(const Scan& scan) {
  std::map<std::string, std::vector<std::string>> byUid;
  for (const auto& f : scan.files) byUid[value(scan, f, kSeriesUid)].push_back(f);
  Grouped g;
  for (auto& [uid, files] : byUid) {
    DicomSeriesInfo info;
    info.uid = uid.empty() ? "(no SeriesInstanceUID)" : uid;
    info.description = value(scan, files.front(), kSeriesDescription);
    info.modality = value(scan, files.front(), kModality);
    info.files = files.size();
    g.series.push_back(info);
    g.files.push_back(files);
  }
  return g;
}

std::string folderOf(const std::string& path) {
  if (fs::is_directory(path)) return path;
  const std::string parent = fs::path(path).parent_path().string();
  return parent.empty() ? "." : parent;
}

std::string seriesLine(std::size_t n, const DicomSeriesInfo& s) {
  std::string line = "#" + std::to_string(n) + " " + s.uid;
  if (!s.description.empty()) line += " \"" + s.description + "\"";
  if (!s.modality.empty()) line += " " + s.modality;
  return line + " (" + std::to_string(s.files) + " files)";
}

// GDCM prints warnings and errors on stderr as it goes; this reader reports its own, one line.
void quietGdcm() {
  gdcm::Trace::WarningOff();
  gdcm::Trace::ErrorOff();
  gdcm::Trace::DebugOff();
}

struct Slice {
  std::string file;
  glm::dvec3 position{0.0};
  double along = 0;  // position along the slice normal
};

}  // namespace

std::vector<DicomSeriesInfo> listDicomSeries(const std::string& path) {
  quietGdcm();
  Scan scan;
  scanFolder(folderOf(path), scan);
  return group(scan).series;
}

LoadedVolume readDicomSeries(const std::string& path, int series) {
  const std::string what = "cannot read DICOM '" + path + "': ";
  const bool isFolder = fs::is_directory(path);
  quietGdcm();
  Scan scan;
  scanFolder(folderOf(path), scan);
  if (scan.files.empty()) throw Error(what + "no DICOM image file in the folder");
  Grouped g = group(scan);

  std::size_t pick = 0;
  if (series > 0) {
    if (static_cast<std::size_t>(series) > g.series.size())
      throw Error(what + "there is no series #" + std::to_string(series) + "; the folder holds " +
                  std::to_string(g.series.size()));
    pick = static_cast<std::size_t>(series - 1);
  } else if (!isFolder) {  // the series of this file
    bool found = false;
    for (std::size_t s = 0; s < g.files.size() && !found; ++s)
      for (const auto& f : g.files[s])
        if (std::error_code ec; fs::equivalent(f, path, ec)) {
          pick = s;
          found = true;
          break;
        }
    if (!found) throw Error(what + "not a DICOM image file GDCM can read");
  } else if (g.series.size() > 1) {
    std::string list;
    for (std::size_t s = 0; s < g.series.size(); ++s) list += (s ? "; " : "") + seriesLine(s + 1, g.series[s]);
    throw Error(what + "the folder holds " + std::to_string(g.series.size()) +
                " DICOM series, pick one with PATH#N: " + list);
  }
  const std::vector<std::string>& files = g.files[pick];
  const std::string sw = what + "series #" + std::to_string(pick + 1) + ": ";

  // Geometry from the tags, checked before any pixel is read.
  const std::string f0 = files.front();
  const auto orient = numbers(value(scan, f0, kOrientation));
  if (orient.size() != 6) throw Error(sw + "no usable Image Orientation (Patient) in '" + f0 + "'");
  glm::dvec3 row(orient[0], orient[1], orient[2]), col(orient[3], orient[4], orient[5]);
  if (std::fabs(glm::length(row) - 1) > 1e-2 || std::fabs(glm::length(col) - 1) > 1e-2 ||
      std::fabs(glm::dot(row, col)) > 1e-2)
    throw Error(sw + "the Image Orientation (Patient) of '" + f0 + "' is not two orthogonal unit vectors");
  row = glm::normalize(row);
  col = glm::normalize(col);
  const glm::dvec3 normal = glm::normalize(glm::cross(row, col));
  const std::string rows0 = value(scan, f0, kRows), cols0 = value(scan, f0, kColumns);
  std::vector<Slice> slices;
  for (const auto& f : files) {
    const auto o = numbers(value(scan, f, kOrientation));
    if (o.size() != 6) throw Error(sw + "no usable Image Orientation (Patient) in '" + f + "'");
    for (int c = 0; c < 6; ++c)
      if (std::fabs(o[c] - orient[c]) > 1e-3)
        throw Error(sw + "the slices have different orientations ('" + f0 + "' and '" + f + "')");
    if (value(scan, f, kRows) != rows0 || value(scan, f, kColumns) != cols0)
      throw Error(sw + "mixed slice sizes: '" + f0 + "' is " + cols0 + "x" + rows0 + ", '" + f + "' is " +
                  value(scan, f, kColumns) + "x" + value(scan, f, kRows));
    const std::string frames = value(scan, f, kFrames);
    if (!frames.empty() && frames != "1")
      throw Error(sw + "'" + f + "' is a multi-frame image (" + frames + " frames); only series of single slices are read");
    const auto p = numbers(value(scan, f, kPosition));
    if (p.size() != 3 && files.size() > 1)
      throw Error(sw + "no usable Image Position (Patient) in '" + f + "'; the slices cannot be ordered");
    Slice s;
    s.file = f;
    if (p.size() == 3) s.position = {p[0], p[1], p[2]};
    s.along = glm::dot(s.position, normal);
    slices.push_back(s);
  }
  std::sort(slices.begin(), slices.end(), [](const Slice& a, const Slice& b) { return a.along < b.along; });

  const auto ps = numbers(value(scan, f0, kPixelSpacing));  // row spacing (y) \ column spacing (x)
  glm::dvec3 spacing(1.0);
  if (ps.size() == 2 && ps[0] > 0 && ps[1] > 0) spacing = {ps[1], ps[0], 1.0};
  if (slices.size() > 1) {
    std::vector<double> gaps;
    for (std::size_t k = 1; k < slices.size(); ++k) {
      double gap = slices[k].along - slices[k - 1].along;
      if (gap < 1e-4)
        throw Error(sw + "duplicate slice position " + num(slices[k].along) + " along the normal ('" +
                    slices[k - 1].file + "' and '" + slices[k].file + "')");
      gaps.push_back(gap);
    }
    std::vector<double> sorted = gaps;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double d = sorted[sorted.size() / 2];
    const double tol = std::max(1e-3, 0.01 * d);
    for (std::size_t k = 0; k < gaps.size(); ++k) {
      if (std::fabs(gaps[k] - d) <= tol) continue;
      const double ratio = gaps[k] / d;
      if (std::fabs(ratio - std::round(ratio)) * d <= tol && std::round(ratio) >= 2)
        throw Error(sw + "missing slice: " + num(std::round(ratio) - 1) + " slice(s) absent between positions " +
                    num(slices[k].along) + " and " + num(slices[k + 1].along) + " (spacing " + num(d) + ")");
      throw Error(sw + "uneven slice spacing: " + num(gaps[k]) + " between positions " + num(slices[k].along) +
                  " and " + num(slices[k + 1].along) + ", " + num(d) + " elsewhere");
    }
    // Gantry tilt (or a sheared stack): the slice origins do not advance along the normal.
    const glm::dvec3 run = slices.back().position - slices.front().position;
    const glm::dvec3 lateral = run - normal * glm::dot(run, normal);
    if (glm::length(lateral) > std::max(1e-2, 1e-3 * glm::length(run))) {
      const double tilt = std::atan2(glm::length(lateral), glm::dot(run, normal)) * 180.0 / M_PI;
      throw Error(sw + "gantry tilt: the slices are shifted " + num(glm::length(lateral)) +
                  " mm within their plane over the series (" + num(tilt) +
                  " degrees from the slice normal); a tilted series is not supported");
    }
    spacing.z = d;
  } else {
    const auto t = numbers(value(scan, f0, kSliceThickness));
    if (t.size() == 1 && t[0] > 0) spacing.z = t[0];
  }

  // Pixels.
  const long nx = std::strtol(cols0.c_str(), nullptr, 10), ny = std::strtol(rows0.c_str(), nullptr, 10);
  if (nx < 1 || ny < 1) throw Error(sw + "invalid Rows/Columns " + cols0 + "x" + rows0);
  const Dims dims{nx, ny, static_cast<std::int64_t>(slices.size())};
  std::size_t total = 0;
  try {
    total = checkedVolumeBytes(dims, 4) / 4;
  } catch (const Error& e) {
    throw Error(sw + e.what());
  }
  std::vector<float> values(total);
  const std::size_t perSlice = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  bool rescaled = false, integral = true;
  int storedBits = 0;
  bool storedSigned = false;
  bool monochrome1 = false;
  std::vector<char> buf;
  for (std::size_t k = 0; k < slices.size(); ++k) {
    const std::string& f = slices[k].file;
    gdcm::ImageReader r;
    r.SetFileName(f.c_str());
    if (!r.Read()) throw Error(sw + "GDCM cannot read the image of '" + f + "' (truncated or corrupt)");
    // GDCM pads a pixel data element cut short by the end of the file: compare the file's
    // size with what its elements need (preamble and "DICM", meta header, data set).
    {
      const gdcm::File& file = r.GetFile();
      const gdcm::TransferSyntax ts = file.GetHeader().GetDataSetTransferSyntax();
      if (ts != gdcm::TransferSyntax::DeflatedExplicitVRLittleEndian) {
        const std::uint64_t need =
            (file.GetHeader().GetPreamble().IsEmpty() ? 0 : 132) +
            static_cast<std::uint64_t>(file.GetHeader().GetLength<gdcm::ExplicitDataElement>()) +
            static_cast<std::uint64_t>(ts.GetNegociatedType() == gdcm::TransferSyntax::Implicit
                                           ? file.GetDataSet().GetLength<gdcm::ImplicitDataElement>()
                                           : file.GetDataSet().GetLength<gdcm::ExplicitDataElement>());
        const std::uint64_t have = fs::file_size(f);
        if (have < need)
          throw Error(sw + "'" + f + "' is truncated: " + std::to_string(have) + " bytes, its elements need " +
                      std::to_string(need));
      }
    }
    const gdcm::Image& img = r.GetImage();
    const unsigned int* d = img.GetDimensions();
    if (static_cast<long>(d[0]) != nx || static_cast<long>(d[1]) != ny ||
        (img.GetNumberOfDimensions() > 2 && d[2] != 1))
      throw Error(sw + "'" + f + "' holds a " + std::to_string(d[0]) + "x" + std::to_string(d[1]) +
                  " image; its Rows/Columns say " + cols0 + "x" + rows0);
    const gdcm::PixelFormat& pf = img.GetPixelFormat();
    if (pf.GetSamplesPerPixel() != 1) throw Error(sw + "'" + f + "' is not a grey-scale image");
    const int alloc = pf.GetBitsAllocated(), stored = pf.GetBitsStored();
    const bool sgn = pf.GetPixelRepresentation() == 1;
    if ((alloc != 8 && alloc != 16) || stored < 1 || stored > alloc)
      throw Error(sw + "'" + f + "' has " + std::to_string(alloc) + "-bit pixels (" + std::to_string(stored) +
                  " stored); 8- and 16-bit pixels are read");
    if (k == 0) { storedBits = alloc; storedSigned = sgn; }
    else if (alloc != storedBits || sgn != storedSigned)
      throw Error(sw + "the slices have different pixel formats ('" + slices[0].file + "' and '" + f + "')");
    if (img.GetPhotometricInterpretation() == gdcm::PhotometricInterpretation::MONOCHROME1) monochrome1 = true;
    const std::size_t need = perSlice * static_cast<std::size_t>(alloc / 8);
    if (img.GetBufferLength() < need)
      throw Error(sw + "'" + f + "' holds " + std::to_string(img.GetBufferLength()) + " bytes of pixels, not " +
                  std::to_string(need));
    buf.assign(img.GetBufferLength(), 0);
    if (!img.GetBuffer(buf.data()))
      throw Error(sw + "GDCM cannot decode the pixels of '" + f + "' (truncated or corrupt)");
    const double slope = img.GetSlope(), intercept = img.GetIntercept();
    if (!std::isfinite(slope) || !std::isfinite(intercept) || slope == 0)
      throw Error(sw + "'" + f + "' has an unusable rescale slope/intercept");
    if (slope != 1 || intercept != 0) rescaled = true;
    if (slope != 1 || intercept != std::round(intercept)) integral = false;
    const std::uint32_t mask = stored >= 32 ? 0xffffffffu : ((1u << stored) - 1u);
    float* out = values.data() + k * perSlice;
    for (std::size_t i = 0; i < perSlice; ++i) {
      std::uint32_t raw = 0;
      if (alloc == 8) raw = static_cast<unsigned char>(buf[i]);
      else { std::uint16_t v; std::memcpy(&v, buf.data() + 2 * i, 2); raw = v; }
      raw &= mask;
      std::int64_t s = raw;
      if (sgn && (raw & (1u << (stored - 1)))) s -= (std::int64_t(1) << stored);  // sign-extend
      out[i] = static_cast<float>(slope * static_cast<double>(s) + intercept);
    }
  }

  // The stored type when nothing was rescaled; i16 when the values stay integers in range.
  VoxelType type = VoxelType::F32;
  if (!rescaled) type = storedBits == 8 && !storedSigned ? VoxelType::U8 : storedSigned ? VoxelType::I16 : VoxelType::U16;
  if (!rescaled && storedBits == 8 && storedSigned) type = VoxelType::I16;
  if (rescaled && integral) {
    auto [mn, mx] = std::minmax_element(values.begin(), values.end());
    if (*mn >= -32768 && *mx <= 32767) type = VoxelType::I16;
  }
  Volume vol(type, dims, spacing);
  for (std::size_t i = 0; i < total; ++i) vol.setRaw(i, values[i]);
  Placement p;
  p.space = PatientSpace::LPS;
  p.direction = glm::dmat3(row, col, normal);
  p.origin = slices.front().position;
  vol.setPlacement(p);
  vol.updateStatistics();

  LoadedVolume out;
  out.volume = std::move(vol);
  out.details.push_back("series:      " + seriesLine(pick + 1, g.series[pick]) + ", " +
                        std::to_string(slices.size()) + " slices" +
                        (rescaled ? ", rescale slope/intercept applied" : "") +
                        (monochrome1 ? ", MONOCHROME1 (higher values display darker)" : ""));
  if (g.series.size() > 1)
    for (std::size_t s = 0; s < g.series.size(); ++s)
      out.details.push_back(std::string("  in folder: ") + seriesLine(s + 1, g.series[s]) + (s == pick ? "  <- read" : ""));
  return out;
}

void writeDicomSeries(const Volume& vol, const std::string& folder, const DicomWriteOptions& opts) {
  const std::string what = "cannot write DICOM series '" + folder + "': ";
  quietGdcm();
  gdcm::PixelFormat pf;
  switch (vol.type()) {
    case VoxelType::U8: pf = gdcm::PixelFormat::UINT8; break;
    case VoxelType::U16: pf = gdcm::PixelFormat::UINT16; break;
    case VoxelType::I16: pf = gdcm::PixelFormat::INT16; break;
    case VoxelType::F32:
      throw Error(what + "f32 voxels: the writer stores integers (u8, u16 or i16)");
  }
  if (vol.voxelCount() == 0) throw Error(what + "the volume is empty");
  if (vol.nx() > 65535 || vol.ny() > 65535) throw Error(what + "slices above 65535 pixels do not fit DICOM");
  if (!(opts.slope != 0) || !std::isfinite(opts.slope) || !std::isfinite(opts.intercept))
    throw Error(what + "invalid rescale slope/intercept");
  std::error_code ec;
  if (fs::exists(folder, ec)) {
    if (!fs::is_directory(folder) || !fs::is_empty(folder))
      throw Error(what + "it exists and is not an empty folder (nothing is overwritten)");
  } else if (!fs::create_directories(folder, ec)) {
    throw Error(what + "cannot create the folder: " + ec.message());
  }
  const Placement& pl = vol.placement();
  glm::dmat3 dir = pl.space == PatientSpace::None ? glm::dmat3(1.0) : pl.direction;
  glm::dvec3 origin = pl.space == PatientSpace::None ? glm::dvec3(0.0) : pl.origin;
  if (pl.space == PatientSpace::RAS) {  // DICOM patient space is LPS
    for (int c = 0; c < 3; ++c) { dir[c].x = -dir[c].x; dir[c].y = -dir[c].y; }
    origin.x = -origin.x;
    origin.y = -origin.y;
  }
  gdcm::UIDGenerator uids;
  const std::string study = uids.Generate();
  const std::string seriesUid = opts.seriesUid.empty() ? std::string(uids.Generate()) : opts.seriesUid;
  const std::size_t perSlice = static_cast<std::size_t>(vol.nx() * vol.ny());
  const std::size_t es = voxelTypeSize(vol.type());
  for (std::int64_t k = 0; k < vol.nz(); ++k) {
    gdcm::ImageWriter w;
    gdcm::Image& img = w.GetImage();
    img.SetNumberOfDimensions(2);
    img.SetDimension(0, static_cast<unsigned int>(vol.nx()));
    img.SetDimension(1, static_cast<unsigned int>(vol.ny()));
    img.SetPixelFormat(pf);
    img.SetPhotometricInterpretation(gdcm::PhotometricInterpretation::MONOCHROME2);
    img.SetTransferSyntax(gdcm::TransferSyntax::ExplicitVRLittleEndian);
    img.SetSpacing(0, vol.spacing().x);
    img.SetSpacing(1, vol.spacing().y);
    img.SetSpacing(2, vol.spacing().z);
    const glm::dvec3 pos = origin + dir[2] * (vol.spacing().z * static_cast<double>(k));
    const double o[3] = {pos.x, pos.y, pos.z};
    img.SetOrigin(o);
    img.SetOrigin(2, o[2]);  // SetOrigin(array) sets only NumberOfDimensions (2) components
    const double cosines[6] = {dir[0].x, dir[0].y, dir[0].z, dir[1].x, dir[1].y, dir[1].z};
    img.SetDirectionCosines(cosines);
    img.SetSlope(opts.slope);
    img.SetIntercept(opts.intercept);
    std::vector<char> pixels(perSlice * es);
    if (opts.slope == 1 && opts.intercept == 0) {
      std::memcpy(pixels.data(), vol.bytes() + static_cast<std::size_t>(k) * perSlice * es, pixels.size());
    } else {
      for (std::size_t i = 0; i < perSlice; ++i) {
        const double s = std::round((vol.raw(static_cast<std::size_t>(k) * perSlice + i) - opts.intercept) / opts.slope);
        if (vol.type() == VoxelType::U8) pixels[i] = static_cast<char>(static_cast<std::uint8_t>(std::clamp(s, 0.0, 255.0)));
        else if (vol.type() == VoxelType::U16) { auto v = static_cast<std::uint16_t>(std::clamp(s, 0.0, 65535.0)); std::memcpy(&pixels[2 * i], &v, 2); }
        else { auto v = static_cast<std::int16_t>(std::clamp(s, -32768.0, 32767.0)); std::memcpy(&pixels[2 * i], &v, 2); }
      }
    }
    gdcm::DataElement pixelData(gdcm::Tag(0x7fe0, 0x0010));
    pixelData.SetByteValue(pixels.data(), static_cast<std::uint32_t>(pixels.size()));
    img.SetDataElement(pixelData);

    gdcm::DataSet& ds = w.GetFile().GetDataSet();
    auto put = [&ds](const gdcm::Tag& t, const std::string& v, gdcm::VR vr) {
      gdcm::DataElement de(t);
      de.SetVR(vr);
      std::string s = v;
      if (s.size() % 2) s += (vr == gdcm::VR::UI ? '\0' : ' ');
      de.SetByteValue(s.data(), static_cast<std::uint32_t>(s.size()));
      ds.Replace(de);
    };
    put(gdcm::Tag(0x0008, 0x0016), gdcm::MediaStorage::GetMSString(gdcm::MediaStorage::CTImageStorage), gdcm::VR::UI);
    put(gdcm::Tag(0x0008, 0x0018), uids.Generate(), gdcm::VR::UI);
    put(gdcm::Tag(0x0020, 0x000d), study, gdcm::VR::UI);
    put(kSeriesUid, seriesUid, gdcm::VR::UI);
    put(kModality, "CT", gdcm::VR::CS);
    put(kSeriesDescription, opts.description, gdcm::VR::LO);
    put(gdcm::Tag(0x0020, 0x0013), std::to_string(k + 1), gdcm::VR::IS);
    put(kSliceThickness, num(vol.spacing().z), gdcm::VR::DS);
    char name[32];
    std::snprintf(name, sizeof name, "slice%04lld.dcm", static_cast<long long>(k));
    const std::string file = (fs::path(folder) / name).string();
    w.SetFileName(file.c_str());
    if (!w.Write()) throw Error(what + "GDCM could not write '" + file + "'");
  }
}

}  // namespace tcvol
