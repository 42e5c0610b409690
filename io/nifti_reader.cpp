// NIfTI-1 single-file images (.nii, .nii.gz) through niftilib (nifti1_io + znzlib).
#include <nifti1_io.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>

#include "io/file_util.h"
#include "io/format_readers.h"
#include "io/placement_io.h"
#include "renderer/input_file.h"
#include "renderer/memory_budget.h"

namespace tcvol {
namespace {

struct NiftiFreer {
  void operator()(nifti_image* nim) const { if (nim) nifti_image_free(nim); }
};
using NiftiPtr = std::unique_ptr<nifti_image, NiftiFreer>;

double pixdimSpacing(float d) {
  double s = std::fabs(static_cast<double>(d));
  return std::isfinite(s) && s > 0 ? s : 1.0;  // 0 or garbage: unknown, use 1
}

VoxelType checkDatatype(int datatype, const std::string& what) {
  switch (datatype) {
    case DT_UINT8: return VoxelType::U8;
    case DT_UINT16: return VoxelType::U16;
    case DT_INT16: return VoxelType::I16;
    case DT_FLOAT32: return VoxelType::F32;
    default:
      throw Error(what + "data type " + nifti_datatype_string(datatype) + " (" +
                  std::to_string(datatype) + ") is not supported (use UINT8, UINT16, INT16 or FLOAT32)");
  }
}

// The file's placement: sform when given, else qform (niftilib has computed both), RAS.
Placement niftiPlacement(const nifti_image* nim) {
  const mat44* m = nim->sform_code > 0 ? &nim->sto_xyz : nim->qform_code > 0 ? &nim->qto_xyz : nullptr;
  if (!m) return {};
  double a[4][4];
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) a[i][j] = m->m[i][j];
  return io_detail::placementFromAffine(a, {1, 1, 1}, PatientSpace::RAS);
}

}  // namespace

// niftilib's own loader (nifti_image_load) zero-fills a short read and reports success, so
// the data is read here through niftilib's file layer (nifti_image_open + znzread), where a
// short read or a zlib error is visible.
Volume readNifti(const std::string& path) {
  io_detail::requireReadableFile(path);
  nifti_set_debug_level(0);  // niftilib's "** ERROR" prints: the one-line message says it
  const std::string what = "cannot read NIfTI '" + path + "': ";
  {
    std::string lower = path;
    for (auto& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    std::size_t n = lower.ends_with(".nii.gz") ? 7 : lower.ends_with(".nii") ? 4 : 0;
    std::string ext = path.substr(path.size() - n);
    if (ext != lower.substr(lower.size() - n) && std::any_of(ext.begin(), ext.end(), [](unsigned char c) {
          return std::islower(c) != 0;
        }))
      throw Error(what + "niftilib accepts the extension in one case only (.nii, .nii.gz, "
                         ".NII or .NII.GZ)");
  }

  // The raw header first: niftilib silently turns dims < 1 into 1 when it builds its image.
  {
    int swapped = 0;
    std::unique_ptr<nifti_1_header, decltype(&std::free)> hdr(
        nifti_read_header(path.c_str(), &swapped, 0), &std::free);
    if (!hdr) throw Error(what + "not a readable NIfTI-1 header (truncated, corrupt or not NIfTI)");
    if (hdr->sizeof_hdr != 348 || std::memcmp(hdr->magic, "n+1", 4) != 0)
      throw Error(what + "not a single-file NIfTI-1 image (header size 348 and magic 'n+1' expected)");
    // A single file keeps its data after the 348-byte header and the 4-byte extension flag;
    // niftilib would read a smaller vox_offset from byte 348 and shift every voxel.
    if (!(hdr->vox_offset >= 352) || !(hdr->vox_offset <= 1e15) || hdr->vox_offset != std::floor(hdr->vox_offset))
      throw Error(what + "vox_offset " + shortNumber(hdr->vox_offset) +
                  " is not a whole number >= 352 (a single-file NIfTI-1 image keeps its data after byte 352)");
    checkDatatype(hdr->datatype, what);
    const int ndim = hdr->dim[0];
    if (ndim < 3 || ndim > 7)
      throw Error(what + "it has " + std::to_string(ndim) + " dimensions; a 3-D volume is needed");
    for (int d = 1; d <= 3; ++d)
      if (hdr->dim[d] < 1)
        throw Error(what + "invalid dimensions " +
                    io_detail::dimsText(hdr->dim[1], hdr->dim[2], hdr->dim[3]) + " in the header");
    for (int d = 4; d <= ndim; ++d)
      if (hdr->dim[d] != 1)
        throw Error(what + "dimension " + std::to_string(d) + " has size " +
                    std::to_string(hdr->dim[d]) + "; only single 3-D volumes are supported");
  }

  // The header as niftilib interprets it, and the data file opened.
  nifti_image* rawNim = nullptr;
  znzFile fp = nifti_image_open(path.c_str(), "rb", &rawNim);
  NiftiPtr nim(rawNim);
  struct ZnzCloser {
    znzFile& f;
    ~ZnzCloser() { if (!znz_isnull(f)) znzclose(f); }
  } closer{fp};
  if (!nim || znz_isnull(fp))
    throw Error(what + "not a readable NIfTI-1 file (truncated, corrupt or not NIfTI)");
  if (nim->nifti_type != NIFTI_FTYPE_NIFTI1_1)
    throw Error(what + "not a single-file NIfTI-1 image (magic 'n+1' expected)");

  const VoxelType type = checkDatatype(nim->datatype, what);
  if (nim->nbyper != static_cast<int>(voxelTypeSize(type)))
    throw Error(what + "inconsistent bytes per voxel in the header");

  Dims dims{nim->nx, nim->ny, nim->nz};
  std::size_t bytes = 0;
  try {
    bytes = checkedVolumeBytes(dims, voxelTypeSize(type));
  } catch (const Error& e) {
    throw Error(what + e.what());
  }
  if (nim->nvox != bytes / voxelTypeSize(type))
    throw Error(what + "inconsistent voxel count in the header");

  const bool compressed = nim->iname && nifti_is_gzfile(nim->iname);
  if (compressed) {  // the size is known only after decompressing: bounded before allocating
    const std::uint64_t most = io_detail::gzipMaxLength(io_detail::fileSize(nim->iname));
    if (static_cast<std::uint64_t>(nim->iname_offset) + bytes > most)
      throw Error(what + "the header says " + std::to_string(bytes) + " bytes of data, more than a " +
                  std::to_string(io_detail::fileSize(nim->iname)) + "-byte gzip file can hold");
    try {
      requireMemory(bytes, "the NIfTI data");
    } catch (const Error& e) {
      throw Error(what + e.what());
    }
  }
  if (nim->iname && !compressed) {  // uncompressed: the data must lie inside the file
    std::uint64_t have = io_detail::fileSize(nim->iname);
    if (nim->iname_offset < 0 || have < static_cast<std::uint64_t>(nim->iname_offset) + bytes)
      throw Error(what + "the header says " + std::to_string(bytes) + " bytes of data at offset " +
                  std::to_string(nim->iname_offset) + " (" +
                  std::to_string(static_cast<std::uint64_t>(nim->iname_offset) + bytes) +
                  " bytes in all) but the file has only " + std::to_string(have) + " bytes");
  }

  Volume vol(type, dims,
             {pixdimSpacing(nim->dx), pixdimSpacing(nim->dy), pixdimSpacing(nim->dz)});
  // nifti_image_open leaves the file after the header: go to the data (vox_offset).
  if (znzseek(fp, static_cast<znz_off_t>(nim->iname_offset), SEEK_SET) < 0)
    throw Error(what + "cannot seek to the voxel data at offset " + std::to_string(nim->iname_offset));
  const std::size_t got = znzread(vol.bytes(), 1, bytes, fp);
  if (got != bytes)
    throw Error(what + "could not read the voxel data (" +
                (got > bytes ? std::string("decompression error") :
                               "got " + std::to_string(got) + " of " + std::to_string(bytes) + " bytes") +
                "): truncated or corrupt file");
  if (compressed) {
    // Reading past the data makes zlib check the gzip trailer (CRC, length).
    unsigned char extra[1];
    // (zlib accepts a stream cut inside its 8-byte trailer: all the data is there.)
    if (znzread(extra, 1, 1, fp) > 1)  // (size_t)-1 on a zlib error
      throw Error(what + "the gzip stream is corrupt after the voxel data");
  }
  if (nim->byteorder != nifti_short_order() && nim->swapsize > 1)
    nifti_swap_Nbytes(vol.voxelCount(), nim->swapsize, vol.bytes());
  vol.setPlacement(niftiPlacement(nim.get()));
  vol.updateStatistics();
  return vol;
}

}  // namespace tcvol
