// VTK XML image data (.vti) and NIfTI-2 through VTK's readers and writers. VTK reports
// failures through error events, not exceptions: each reader and writer here carries an
// observer that collects the first message, and its information pass (dims, type) is checked
// before the data pass allocates.
#include <nifti1_io.h>  // nifti_quatern_to_mat44 for the NIfTI-2 qform
#include <zlib.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkDataArray.h>
#include <vtkImageData.h>
#include <vtkInformation.h>
#include <vtkMatrix3x3.h>
#include <vtkMatrix4x4.h>
#include <vtkNIFTIImageHeader.h>
#include <vtkNIFTIImageReader.h>
#include <vtkNIFTIImageWriter.h>
#include <vtkNew.h>
#include <vtkSmartPointer.h>
#include <vtkPointData.h>
#include <vtkStreamingDemandDrivenPipeline.h>
#include <vtkType.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLImageDataWriter.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <glm/matrix.hpp>
#include <cstring>

#include "io/file_util.h"
#include "io/image_formats.h"
#include "io/placement_io.h"

namespace tcvol {
namespace {

// Collects the first error message of an algorithm; keeps VTK's output window quiet.
class ErrorCatcher {
 public:
  explicit ErrorCatcher(vtkObject* obj) {
    cb_->SetClientData(this);
    cb_->SetCallback([](vtkObject*, unsigned long, void* self, void* data) {
      auto* me = static_cast<ErrorCatcher*>(self);
      if (me->message.empty() && data) {
        std::string m = static_cast<const char*>(data);
        // VTK prefixes "ERROR: In FILE, line N\nvtkClass (0x...): " and ends with newlines.
        auto colon = m.find("): ");
        if (colon != std::string::npos) m = m.substr(colon + 3);
        for (auto& c : m) if (c == '\n' || c == '\r') c = ' ';
        while (!m.empty() && m.back() == ' ') m.pop_back();
        me->message = m.empty() ? "VTK reported an error" : m;
      }
    });
    obj->AddObserver(vtkCommand::ErrorEvent, cb_);
    obj->AddObserver(vtkCommand::WarningEvent, quiet_);
    wasShown_ = vtkObject::GetGlobalWarningDisplay();
    vtkObject::GlobalWarningDisplayOff();  // inner objects' messages: not on stderr
  }
  ~ErrorCatcher() { vtkObject::SetGlobalWarningDisplay(wasShown_); }
  ErrorCatcher(const ErrorCatcher&) = delete;
  ErrorCatcher& operator=(const ErrorCatcher&) = delete;
  std::string message;

 private:
  vtkNew<vtkCallbackCommand> cb_, quiet_;
  int wasShown_ = 1;
};

VoxelType typeOfVtk(int t, const std::string& what) {
  switch (t) {
    case VTK_UNSIGNED_CHAR: return VoxelType::U8;
    case VTK_UNSIGNED_SHORT: return VoxelType::U16;
    case VTK_SHORT: return VoxelType::I16;
    case VTK_FLOAT: return VoxelType::F32;
    case VTK_DOUBLE: return VoxelType::F32;  // converted
    default:
      throw Error(what + "scalar type " + std::string(vtkImageScalarTypeNameMacro(t)) +
                  " is not supported (use unsigned char, unsigned short, short, float or double)");
  }
}

int vtkTypeOf(VoxelType t) {
  switch (t) {
    case VoxelType::U8: return VTK_UNSIGNED_CHAR;
    case VoxelType::U16: return VTK_UNSIGNED_SHORT;
    case VoxelType::I16: return VTK_SHORT;
    case VoxelType::F32: return VTK_FLOAT;
  }
  return VTK_VOID;
}

// Dims of a whole extent, checked like every reader's (>= 1, fits in memory).
Dims extentDims(const int ext[6], VoxelType type, const std::string& what) {
  Dims d{static_cast<std::int64_t>(ext[1]) - ext[0] + 1, static_cast<std::int64_t>(ext[3]) - ext[2] + 1,
         static_cast<std::int64_t>(ext[5]) - ext[4] + 1};
  try {
    checkedVolumeBytes(d, voxelTypeSize(type));
  } catch (const Error& e) {
    throw Error(what + e.what());
  }
  return d;
}

// Copies image scalars (one component, nx*ny*nz tuples) into a new volume.
Volume volumeFrom(vtkImageData* img, const Dims& dims, VoxelType type, const glm::dvec3& spacing,
                  const std::string& what) {
  vtkDataArray* a = img ? img->GetPointData()->GetScalars() : nullptr;
  if (!a && img && img->GetPointData()->GetNumberOfArrays() > 0) a = img->GetPointData()->GetArray(0);
  if (!a) throw Error(what + "no point data array");
  if (a->GetNumberOfComponents() != 1)
    throw Error(what + std::to_string(a->GetNumberOfComponents()) + " components per voxel; one is needed");
  Volume vol(type, dims, spacing);
  if (static_cast<std::size_t>(a->GetNumberOfTuples()) != vol.voxelCount())
    throw Error(what + "the data array holds " + std::to_string(a->GetNumberOfTuples()) + " values, not " +
                std::to_string(vol.voxelCount()));
  if (a->GetDataType() == VTK_DOUBLE) {
    for (std::size_t i = 0; i < vol.voxelCount(); ++i) {
      double x = a->GetComponent(static_cast<vtkIdType>(i), 0);
      if (std::isfinite(x) && std::fabs(x) > 3.4028234663852886e38)
        throw Error(what + "a double value exceeds the float range");
      vol.setRaw(i, x);
    }
  } else {
    if (typeOfVtk(a->GetDataType(), what) != type) throw Error(what + "the file changed while it was read");
    std::memcpy(vol.bytes(), a->GetVoidPointer(0), vol.byteCount());
  }
  return vol;
}

// A VTK image holding a copy of the volume's voxels and its spacing (placement not set).
vtkSmartPointer<vtkImageData> imageOf(const Volume& vol, const std::string& what) {
  if (vol.voxelCount() == 0) throw Error(what + "the volume is empty");
  for (auto n : vol.dims())
    if (n > 0x7fffffff) throw Error(what + "dimensions too large for VTK");
  auto img = vtkSmartPointer<vtkImageData>::New();
  img->SetDimensions(static_cast<int>(vol.nx()), static_cast<int>(vol.ny()), static_cast<int>(vol.nz()));
  img->SetSpacing(vol.spacing().x, vol.spacing().y, vol.spacing().z);
  img->AllocateScalars(vtkTypeOf(vol.type()), 1);
  std::memcpy(img->GetScalarPointer(), vol.bytes(), vol.byteCount());
  return img;
}

// The data pass of a reader whose information pass gave `dims`: the output image, checked.
template <class Reader>
vtkImageData* runDataPass(Reader* r, const ErrorCatcher& errors, const Dims& dims, const std::string& what) {
  r->Update();
  if (!errors.message.empty()) throw Error(what + errors.message);
  vtkImageData* img = r->GetOutput();
  int got[3] = {0, 0, 0};
  if (img) img->GetDimensions(got);
  if (!img || got[0] != dims[0] || got[1] != dims[1] || got[2] != dims[2])
    throw Error(what + "the data does not match the header (truncated or corrupt)");
  return img;
}

// Bytes of `path` after decompression (a plain file passes through zlib unchanged), counted
// up to `limit`; throws on a zlib error.
std::uint64_t dataBytes(const std::string& path, std::uint64_t limit, const std::string& what) {
  gzFile f = gzopen(path.c_str(), "rb");
  if (!f) throw Error(what + "cannot open it");
  std::vector<char> buf(1 << 20);
  std::uint64_t total = 0;
  while (total < limit) {
    const int n = gzread(f, buf.data(), static_cast<unsigned>(buf.size()));
    if (n < 0) {
      int err = 0;
      const std::string m = gzerror(f, &err);
      gzclose(f);
      throw Error(what + "the compressed data is corrupt (" + m + ")");
    }
    if (n == 0) break;
    total += static_cast<std::uint64_t>(n);
  }
  gzclose(f);
  return total;
}

glm::dvec3 usableSpacing(const double* s) {
  glm::dvec3 out(1.0);
  for (int a = 0; a < 3; ++a) {
    double v = std::fabs(s[a]);
    out[a] = std::isfinite(v) && v > 0 ? v : 1.0;
  }
  return out;
}

}  // namespace

Volume readVti(const std::string& path) {
  io_detail::requireReadableFile(path);
  const std::string what = "cannot read VTK image data '" + path + "': ";
  vtkNew<vtkXMLImageDataReader> r;
  ErrorCatcher errors(r);
  if (!r->CanReadFile(path.c_str())) throw Error(what + "not a VTK XML ImageData file");
  r->SetFileName(path.c_str());
  r->UpdateInformation();
  if (!errors.message.empty()) throw Error(what + errors.message);
  vtkInformation* info = r->GetOutputInformation(0);
  int ext[6] = {0, -1, 0, -1, 0, -1};
  if (!info || !info->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    throw Error(what + "no WholeExtent");
  info->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), ext);
  vtkInformation* scalars = vtkDataObject::GetActiveFieldInformation(
      info, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
  int st = scalars && scalars->Has(vtkDataObject::FIELD_ARRAY_TYPE()) ? scalars->Get(vtkDataObject::FIELD_ARRAY_TYPE())
                                                                     : VTK_VOID;
  if (st == VTK_VOID) throw Error(what + "no point scalars");
  const VoxelType type = typeOfVtk(st, what);
  const Dims dims = extentDims(ext, type, what);
  vtkImageData* img = runDataPass(r.GetPointer(), errors, dims, what);
  Volume vol = volumeFrom(img, dims, type, usableSpacing(img->GetSpacing()), what);
  // Voxel (i, j, k) of the extent lies at Origin + Direction * (Spacing * (i, j, k) + extent start).
  Placement p;
  p.space = PatientSpace::Unlabeled;
  vtkMatrix3x3* dir = img->GetDirectionMatrix();
  for (int c = 0; c < 3; ++c)
    for (int r2 = 0; r2 < 3; ++r2) p.direction[c][r2] = dir ? dir->GetElement(r2, c) : (r2 == c ? 1.0 : 0.0);
  double origin[3];
  img->TransformIndexToPhysicalPoint(ext[0], ext[2], ext[4], origin);
  p.origin = {origin[0], origin[1], origin[2]};
  try {
    vol.setPlacement(p);
  } catch (const Error& e) {
    throw Error(what + e.what());
  }
  vol.updateStatistics();
  return vol;
}

void writeVti(const Volume& vol, const std::string& path) {
  const std::string what = "cannot write VTK image data '" + path + "': ";
  vtkSmartPointer<vtkImageData> img = imageOf(vol, what);
  const Placement& p = vol.placement();
  if (p.space != PatientSpace::None) {
    img->SetOrigin(p.origin.x, p.origin.y, p.origin.z);
    double m[9];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) m[r * 3 + c] = p.direction[c][r];
    img->SetDirectionMatrix(m);
  }
  vtkNew<vtkXMLImageDataWriter> w;
  ErrorCatcher errors(w);
  w->SetInputData(img);
  w->SetFileName(path.c_str());
  w->SetCompressorTypeToZLib();
  w->SetDataModeToAppended();
  if (w->Write() != 1 || !errors.message.empty())
    throw Error(what + (errors.message.empty() ? "the VTK writer failed" : errors.message));
}

// The NIfTI-2 header checked before VTK parses it (VTK's reader trusts it: a 348-byte
// NIfTI-1 size with the NIfTI-2 magic made it fault): the 540-byte size in either byte order,
// the magic, 1..7 dimensions of 1..2^31 voxels, a vox_offset past the header.
void checkNifti2Header(const std::string& path, const std::string& what) {
  gzFile gz = ::gzopen(path.c_str(), "rb");
  if (!gz) throw Error(what + "cannot open it");
  unsigned char h[540];
  const int got = ::gzread(gz, h, sizeof h);
  ::gzclose(gz);
  if (got != static_cast<int>(sizeof h)) throw Error(what + "shorter than the 540-byte NIfTI-2 header");
  std::int32_t size;
  std::memcpy(&size, h, 4);
  const bool swapped = size == 0x1c020000;
  if (size != 540 && !swapped) throw Error(what + "the header size is " + std::to_string(size) + ", not 540");
  if (std::memcmp(h + 4, "n+2\0\r\n\032\n", 8) != 0) throw Error(what + "no NIfTI-2 magic");
  auto i64 = [&](int off) {
    unsigned char b[8];
    std::memcpy(b, h + off, 8);
    if (swapped) std::reverse(b, b + 8);
    std::int64_t v;
    std::memcpy(&v, b, 8);
    return v;
  };
  const std::int64_t nd = i64(16);
  if (nd < 1 || nd > 7) throw Error(what + "dim[0] is " + std::to_string(nd) + ", not 1..7");
  for (int d = 1; d <= nd; ++d) {
    const std::int64_t n = i64(16 + 8 * d);
    if (n < 1 || n > (std::int64_t(1) << 31)) throw Error(what + "dim[" + std::to_string(d) + "] is " + std::to_string(n));
  }
  const std::int64_t off = i64(168);
  if (off < 540) throw Error(what + "vox_offset " + std::to_string(off) + " lies inside the header");
}

Volume readNifti2(const std::string& path) {
  io_detail::requireReadableFile(path);
  const std::string what = "cannot read NIfTI-2 '" + path + "': ";
  checkNifti2Header(path, what);
  vtkNew<vtkNIFTIImageReader> r;
  ErrorCatcher errors(r);
  if (!r->CanReadFile(path.c_str())) throw Error(what + "not a NIfTI file VTK can read");
  r->SetFileName(path.c_str());
  r->UpdateInformation();
  if (!errors.message.empty()) throw Error(what + errors.message);
  vtkNIFTIImageHeader* h = r->GetNIFTIHeader();
  if (!h) throw Error(what + "no header");
  for (int d = 4; d <= 7 && d <= h->GetDim(0); ++d)
    if (h->GetDim(d) > 1)
      throw Error(what + "dimension " + std::to_string(d) + " has size " + std::to_string(h->GetDim(d)) +
                  "; only single 3-D volumes are supported");
  if (h->GetDim(0) < 3) throw Error(what + "it has " + std::to_string(h->GetDim(0)) + " dimensions; a 3-D volume is needed");
  VoxelType type{};
  switch (h->GetDataType()) {
    case 2: type = VoxelType::U8; break;      // DT_UINT8
    case 512: type = VoxelType::U16; break;   // DT_UINT16
    case 4: type = VoxelType::I16; break;     // DT_INT16
    case 16: type = VoxelType::F32; break;    // DT_FLOAT32
    default:
      throw Error(what + "data type " + std::to_string(h->GetDataType()) +
                  " is not supported (use UINT8, UINT16, INT16 or FLOAT32)");
  }
  const Dims dims{h->GetDim(1), h->GetDim(2), h->GetDim(3)};
  std::uint64_t bytes = 0;
  try {
    bytes = checkedVolumeBytes(dims, voxelTypeSize(type));
  } catch (const Error& e) {
    throw Error(what + e.what());
  }
  // VTK reads a short file without complaint: the data must all be there.
  if (h->GetVoxOffset() < 0) throw Error(what + "negative vox_offset");
  const std::uint64_t need = static_cast<std::uint64_t>(h->GetVoxOffset()) + bytes;
  const std::uint64_t got = dataBytes(path, need, what);
  if (got < need)
    throw Error(what + "the header says " + std::to_string(bytes) + " bytes of data at offset " +
                std::to_string(h->GetVoxOffset()) + " but the " + (path.ends_with(".gz") ? "decompressed " : "") +
                "file has only " + std::to_string(got) + " bytes");
  vtkImageData* img = runDataPass(r.GetPointer(), errors, dims, what);
  const glm::dvec3 spacing(std::fabs(h->GetPixDim(1)) > 0 ? std::fabs(h->GetPixDim(1)) : 1.0,
                           std::fabs(h->GetPixDim(2)) > 0 ? std::fabs(h->GetPixDim(2)) : 1.0,
                           std::fabs(h->GetPixDim(3)) > 0 ? std::fabs(h->GetPixDim(3)) : 1.0);
  Volume vol = volumeFrom(img, dims, type, usableSpacing(&spacing.x), what);
  if (r->GetQFac() < 0) {  // VTK reversed the slices: back to the file's order
    const std::size_t slice = static_cast<std::size_t>(dims[0] * dims[1]) * voxelTypeSize(type);
    std::vector<std::uint8_t> tmp(slice);
    for (std::int64_t k = 0; k < dims[2] / 2; ++k) {
      std::uint8_t* a = vol.bytes() + static_cast<std::size_t>(k) * slice;
      std::uint8_t* b = vol.bytes() + static_cast<std::size_t>(dims[2] - 1 - k) * slice;
      std::memcpy(tmp.data(), a, slice);
      std::memcpy(a, b, slice);
      std::memcpy(b, tmp.data(), slice);
    }
  }
  // The file's own affine: sform when given, else qform (NIfTI's RAS+ "world" space).
  double m[4][4] = {};
  bool have = false;
  if (h->GetSFormCode() > 0) {
    double rows[3][4];
    h->GetSRowX(rows[0]);
    h->GetSRowY(rows[1]);
    h->GetSRowZ(rows[2]);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4; ++j) m[i][j] = rows[i][j];
    have = true;
  } else if (h->GetQFormCode() > 0) {
    mat44 q = nifti_quatern_to_mat44(
        static_cast<float>(h->GetQuaternB()), static_cast<float>(h->GetQuaternC()),
        static_cast<float>(h->GetQuaternD()), static_cast<float>(h->GetQOffsetX()),
        static_cast<float>(h->GetQOffsetY()), static_cast<float>(h->GetQOffsetZ()),
        static_cast<float>(h->GetPixDim(1)), static_cast<float>(h->GetPixDim(2)),
        static_cast<float>(h->GetPixDim(3)), static_cast<float>(h->GetPixDim(0) < 0 ? -1 : 1));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 4; ++j) m[i][j] = q.m[i][j];
    have = true;
  }
  if (have) {
    Placement p = io_detail::placementFromAffine(m, spacing, PatientSpace::RAS);
    if (p.space != PatientSpace::None) vol.setPlacement(p);
  }
  vol.updateStatistics();
  return vol;
}

void writeNifti2(const Volume& vol, const std::string& path) {
  const std::string what = "cannot write NIfTI-2 '" + path + "': ";
  vtkSmartPointer<vtkImageData> img = imageOf(vol, what);
  vtkNew<vtkNIFTIImageWriter> w;
  ErrorCatcher errors(w);
  w->SetInputData(img);
  w->SetFileName(path.c_str());
  w->SetNIFTIVersion(2);
  const Placement ras = io_detail::convertSpace(vol.placement(), PatientSpace::RAS);
  if (ras.space == PatientSpace::RAS) {
    // VTK's sform is the file's with the spacing factored out: direction and origin.
    vtkNew<vtkMatrix4x4> m;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) m->SetElement(r, c, ras.direction[c][r]);
      m->SetElement(r, 3, ras.origin[r]);
    }
    w->SetSFormMatrix(m);
    const double det = glm::determinant(ras.direction);
    if (det > 0) w->SetQFormMatrix(m);  // a qform must be a rotation
  }
  w->Write();
  if (!errors.message.empty()) throw Error(what + errors.message);
  if (w->GetErrorCode() != 0) throw Error(what + "the VTK writer failed");
}

}  // namespace tcvol
