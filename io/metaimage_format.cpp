// MetaImage (.mhd header + data file, or .mha with the data attached) through the MetaIO
// library that VTK ships (vtkmetaio), which reads raw and zlib-compressed data, either byte
// order, and slice lists. The header is read alone first, so that dims and type are checked
// before MetaIO allocates.
#include <vtkmetaio/metaImage.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "io/file_util.h"
#include "io/image_formats.h"
#include "io/placement_io.h"

namespace tcvol {
namespace {

VoxelType typeOf(vtkmetaio::MET_ValueEnumType t, const std::string& what) {
  switch (t) {
    case vtkmetaio::MET_UCHAR: return VoxelType::U8;
    case vtkmetaio::MET_USHORT: return VoxelType::U16;
    case vtkmetaio::MET_SHORT: return VoxelType::I16;
    case vtkmetaio::MET_FLOAT: return VoxelType::F32;
    default: {
      char name[32] = "?";
      vtkmetaio::MET_TypeToString(t, name);
      throw Error(what + "element type " + name +
                  " is not supported (use MET_UCHAR, MET_USHORT, MET_SHORT or MET_FLOAT)");
    }
  }
}

vtkmetaio::MET_ValueEnumType metTypeOf(VoxelType t) {
  switch (t) {
    case VoxelType::U8: return vtkmetaio::MET_UCHAR;
    case VoxelType::U16: return vtkmetaio::MET_USHORT;
    case VoxelType::I16: return vtkmetaio::MET_SHORT;
    case VoxelType::F32: return vtkmetaio::MET_FLOAT;
  }
  return vtkmetaio::MET_NONE;
}

// MetaIO reports problems on std::cerr, some of them (a short read, a failed uncompress)
// while still returning success: its messages are captured while it runs and make the read
// fail with the first of them.
class CerrCapture {
 public:
  CerrCapture() : old_(std::cerr.rdbuf(buf_.rdbuf())) {}
  ~CerrCapture() { std::cerr.rdbuf(old_); }
  CerrCapture(const CerrCapture&) = delete;
  CerrCapture& operator=(const CerrCapture&) = delete;
  std::string firstLine() const {
    std::string t = buf_.str();
    auto b = t.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return "";
    t = t.substr(b);
    return t.substr(0, t.find('\n'));
  }

 private:
  std::ostringstream buf_;
  std::streambuf* old_;
};

}  // namespace

Volume readMetaImage(const std::string& path) {
  io_detail::requireReadableFile(path);
  const std::string what = "cannot read MetaImage '" + path + "': ";
  Dims dims{};
  VoxelType type{};
  {
    vtkmetaio::MetaImage hdr;
    CerrCapture messages;
    if (!hdr.Read(path.c_str(), false))
      throw Error(what + "not a readable MetaImage header" +
                  (messages.firstLine().empty() ? "" : " (" + messages.firstLine() + ")"));
    if (hdr.NDims() != 3 && !(hdr.NDims() == 4 && hdr.DimSize(3) == 1))
      throw Error(what + "it has " + std::to_string(hdr.NDims()) + " dimensions; a 3-D volume is needed");
    if (hdr.ElementNumberOfChannels() != 1)
      throw Error(what + std::to_string(hdr.ElementNumberOfChannels()) + " channels per voxel; one is needed");
    type = typeOf(hdr.ElementType(), what);
    for (int a = 0; a < 3; ++a) dims[a] = hdr.DimSize(a);
    try {
      checkedVolumeBytes(dims, voxelTypeSize(type));
    } catch (const Error& e) {
      throw Error(what + e.what());
    }
    // An uncompressed data file must be large enough (MetaIO would read short silently).
    const char* data = hdr.ElementDataFileName();
    if (!hdr.CompressedData() && data && std::strcmp(data, "LOCAL") != 0 && std::strncmp(data, "LIST", 4) != 0 &&
        std::strchr(data, '%') == nullptr) {
      std::filesystem::path file = std::filesystem::path(path).parent_path() / data;
      const std::uint64_t need = checkedVolumeBytes(dims, voxelTypeSize(type));
      std::uint64_t have = io_detail::fileSize(file.string());
      if (have < need)
        throw Error(what + "the data file '" + file.string() + "' has " + std::to_string(have) + " bytes, not " +
                    std::to_string(need));
    }
  }
  vtkmetaio::MetaImage img;
  {
    CerrCapture messages;
    const bool ok = img.Read(path.c_str(), true);
    if (!ok || !messages.firstLine().empty())
      throw Error(what + "MetaIO could not read the voxel data (" +
                  (messages.firstLine().empty() ? std::string("missing, truncated or corrupt data") : messages.firstLine()) + ")");
  }
  if (img.ElementType() != metTypeOf(type) || img.DimSize(0) != dims[0] || img.DimSize(1) != dims[1] ||
      img.DimSize(2) != dims[2] || !img.ElementData())
    throw Error(what + "the file changed while it was read");
  glm::dvec3 spacing(1.0);
  for (int a = 0; a < 3; ++a) {
    double s = std::fabs(img.ElementSpacing(a));
    spacing[a] = std::isfinite(s) && s > 0 ? s : 1.0;
  }
  Volume vol(type, dims, spacing);
  std::memcpy(vol.bytes(), img.ElementData(), vol.byteCount());
  // TransformMatrix lists the directions of the i, j and k axes one after the other; the
  // space is ITK's, LPS.
  Placement p;
  p.space = PatientSpace::LPS;
  for (int c = 0; c < 3; ++c) {
    for (int r = 0; r < 3; ++r) p.direction[c][r] = img.TransformMatrix(c, r);
    p.origin[c] = img.Offset(c);
  }
  try {
    vol.setPlacement(p);
  } catch (const Error& e) {
    throw Error(what + "TransformMatrix/Offset: " + e.what());
  }
  vol.updateStatistics();
  return vol;
}

void writeMetaImage(const Volume& vol, const std::string& path, bool compressed) {
  const std::string what = "cannot write MetaImage '" + path + "': ";
  if (vol.voxelCount() == 0) throw Error(what + "the volume is empty");
  for (auto n : vol.dims())
    if (n > 0x7fffffff) throw Error(what + "dimensions too large");
  int dims[3] = {static_cast<int>(vol.nx()), static_cast<int>(vol.ny()), static_cast<int>(vol.nz())};
  float spacing[3] = {static_cast<float>(vol.spacing().x), static_cast<float>(vol.spacing().y),
                      static_cast<float>(vol.spacing().z)};
  vtkmetaio::MetaImage img(3, dims, spacing, metTypeOf(vol.type()), 1,
                           const_cast<std::uint8_t*>(vol.bytes()));  // MetaIO does not free it
  for (int a = 0; a < 3; ++a) img.ElementSpacing(a, vol.spacing()[a]);
  const Placement lps = io_detail::convertSpace(vol.placement(), PatientSpace::LPS);
  double m[9];
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m[c * 3 + r] = lps.direction[c][r];
  img.TransformMatrix(m);
  for (int a = 0; a < 3; ++a) img.Offset(a, lps.origin[a]);
  img.CompressedData(compressed);
  img.BinaryData(true);
  std::string lower = path;
  for (auto& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  std::string dataName;
  if (lower.ends_with(".mhd")) {
    dataName = std::filesystem::path(path).stem().string() + (compressed ? ".zraw" : ".raw");
  } else if (!lower.ends_with(".mha")) {
    throw Error(what + "the name must end in .mhd or .mha");
  }
  if (!img.Write(path.c_str(), dataName.empty() ? nullptr : dataName.c_str(), true))
    throw Error(what + "MetaIO could not write it");
}

}  // namespace tcvol
