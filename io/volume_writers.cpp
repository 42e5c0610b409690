#include "io/volume_writers.h"

#include <nifti1_io.h>
#include <teem/nrrd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "io/den_format.h"
#include "io/file_util.h"
#include "io/placement_io.h"
#include "io/teem_util.h"

namespace tcvol {
namespace {

int nrrdTypeOf(VoxelType t) {
  switch (t) {
    case VoxelType::U8: return nrrdTypeUChar;
    case VoxelType::U16: return nrrdTypeUShort;
    case VoxelType::I16: return nrrdTypeShort;
    case VoxelType::F32: return nrrdTypeFloat;
  }
  return nrrdTypeUnknown;
}

int niftiTypeOf(VoxelType t) {
  switch (t) {
    case VoxelType::U8: return DT_UINT8;
    case VoxelType::U16: return DT_UINT16;
    case VoxelType::I16: return DT_INT16;
    case VoxelType::F32: return DT_FLOAT32;
  }
  return DT_UNKNOWN;
}

void requireData(const Volume& vol, const std::string& path) {
  if (vol.voxelCount() == 0 || vol.byteCount() == 0)
    throw Error("cannot write '" + path + "': the volume is empty");
}

void requireShortDims(const Volume& vol, const std::string& path, const char* format) {
  for (auto n : vol.dims())
    if (n > 32767)
      throw Error("cannot write " + std::string(format) + " '" + path +
                  "': dimensions above 32767 do not fit its header");
}

}  // namespace

void writeNrrd(const Volume& vol, const std::string& path, const NrrdWriteOptions& opts) {
  requireData(vol, path);
  const std::string what = "cannot write NRRD '" + path + "': ";
  // nrrdNix frees the struct only: the data stays the volume's. teem does not write to it.
  struct Nixer { void operator()(Nrrd* n) const { nrrdNix(n); } };
  struct NioNixer { void operator()(NrrdIoState* n) const { nrrdIoStateNix(n); } };
  std::unique_ptr<Nrrd, Nixer> n(nrrdNew());
  std::unique_ptr<NrrdIoState, NioNixer> nio(nrrdIoStateNew());
  if (!n || !nio) throw Error(what + "out of memory");

  size_t sizes[3] = {static_cast<size_t>(vol.nx()), static_cast<size_t>(vol.ny()),
                     static_cast<size_t>(vol.nz())};
  if (nrrdWrap_nva(n.get(), const_cast<std::uint8_t*>(vol.bytes()), nrrdTypeOf(vol.type()), 3, sizes))
    throw Error(what + io_detail::takeNrrdError());
  const auto& s = vol.spacing();
  const Placement& pl = vol.placement();
  if (pl.space == PatientSpace::RAS || pl.space == PatientSpace::LPS || pl.space == PatientSpace::Unlabeled) {
    // The placement as NRRD's space, space directions (spacing times direction) and origin.
    if (nrrdSpaceSet(n.get(), pl.space == PatientSpace::RAS   ? nrrdSpaceRightAnteriorSuperior
                              : pl.space == PatientSpace::LPS ? nrrdSpaceLeftPosteriorSuperior
                                                              : nrrdSpace3DRightHanded))
      throw Error(what + io_detail::takeNrrdError());
    double dirs[NRRD_DIM_MAX][NRRD_SPACE_DIM_MAX] = {};
    for (int a = 0; a < 3; ++a)
      for (int r = 0; r < 3; ++r) dirs[a][r] = pl.direction[a][r] * s[a];
    nrrdAxisInfoSet_nva(n.get(), nrrdAxisInfoSpaceDirection, dirs);
    double origin[NRRD_SPACE_DIM_MAX] = {pl.origin.x, pl.origin.y, pl.origin.z};
    nrrdSpaceOriginSet(n.get(), origin);
  } else if (opts.spaceDirections) {
    if (nrrdSpaceDimensionSet(n.get(), 3)) throw Error(what + io_detail::takeNrrdError());
    double dirs[NRRD_DIM_MAX][NRRD_SPACE_DIM_MAX] = {};
    for (int a = 0; a < 3; ++a) dirs[a][a] = s[a];
    nrrdAxisInfoSet_nva(n.get(), nrrdAxisInfoSpaceDirection, dirs);
    double origin[NRRD_SPACE_DIM_MAX] = {0, 0, 0};
    nrrdSpaceOriginSet(n.get(), origin);
  } else {
    double spacings[NRRD_DIM_MAX] = {s.x, s.y, s.z};
    nrrdAxisInfoSet_nva(n.get(), nrrdAxisInfoSpacing, spacings);
  }
  if (opts.gzip) {
    if (!nrrdEncodingGzip->available()) throw Error(what + "this teem has no gzip support");
    nio->encoding = nrrdEncodingGzip;
  } else {
    nio->encoding = nrrdEncodingRaw;
  }
  if (nrrdSave(path.c_str(), n.get(), nio.get())) throw Error(what + io_detail::takeNrrdError());
}

void writeNifti(const Volume& vol, const std::string& path, bool bigEndian) {
  requireData(vol, path);
  requireShortDims(vol, path, "NIfTI-1");
  const std::string what = "cannot write NIfTI '" + path + "': ";
  int dims[8] = {3, static_cast<int>(vol.nx()), static_cast<int>(vol.ny()),
                 static_cast<int>(vol.nz()), 1, 1, 1, 1};
  nifti_image* nim = nifti_make_new_nim(dims, niftiTypeOf(vol.type()), 0);
  if (!nim) throw Error(what + "niftilib could not create the image");
  struct Freer {
    // The data is the volume's: detach it before niftilib frees the image.
    void operator()(nifti_image* p) const { p->data = nullptr; nifti_image_free(p); }
  };
  std::unique_ptr<nifti_image, Freer> guard(nim);
  nim->nifti_type = NIFTI_FTYPE_NIFTI1_1;
  const auto& s = vol.spacing();
  nim->dx = nim->pixdim[1] = static_cast<float>(s.x);
  nim->dy = nim->pixdim[2] = static_cast<float>(s.y);
  nim->dz = nim->pixdim[3] = static_cast<float>(s.z);
  nim->xyz_units = NIFTI_UNITS_MM;
  const Placement ras = io_detail::convertSpace(vol.placement(), PatientSpace::RAS);
  if (ras.space == PatientSpace::RAS) {  // sform and, for a rotation, qform (docs/file-formats.md)
    double a[4][4];
    io_detail::affineFromPlacement(ras, s, a);
    nim->sform_code = NIFTI_XFORM_SCANNER_ANAT;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) nim->sto_xyz.m[i][j] = static_cast<float>(a[i][j]);
    nim->qform_code = NIFTI_XFORM_SCANNER_ANAT;
    nim->qto_xyz = nim->sto_xyz;
    nifti_mat44_to_quatern(nim->qto_xyz, &nim->quatern_b, &nim->quatern_c, &nim->quatern_d, &nim->qoffset_x,
                           &nim->qoffset_y, &nim->qoffset_z, nullptr, nullptr, nullptr, &nim->qfac);
    nim->pixdim[0] = nim->qfac;
  }
  if (nifti_set_filenames(nim, path.c_str(), 0, 1) != 0)
    throw Error(what + "niftilib does not accept this file name (use .nii or .nii.gz)");
  std::remove(path.c_str());
  if (bigEndian == io_detail::hostIsBigEndian()) {
    nim->data = const_cast<std::uint8_t*>(vol.bytes());  // niftilib only reads it
    nifti_image_write(nim);  // reports failure on stderr only: check the result below
  } else {
    // niftilib writes the host's byte order only: swap its header and the data here.
    nifti_set_iname_offset(nim);
    nifti_1_header h = nifti_convert_nim2nhdr(nim);
    swap_nifti_header(&h, 1);
    std::vector<std::uint8_t> data(vol.bytes(), vol.bytes() + vol.byteCount());
    io_detail::swapBytes(data.data(), vol.voxelCount(), voxelTypeSize(vol.type()));
    const std::size_t pad = static_cast<std::size_t>(nim->iname_offset) - sizeof h;  // ext. flag
    const std::vector<std::uint8_t> zeros(pad, 0);
    znzFile fp = znzopen(path.c_str(), "wb", nifti_is_gzfile(path.c_str()));
    if (znz_isnull(fp)) throw Error(what + "cannot open it for writing");
    bool ok = znzwrite(&h, 1, sizeof h, fp) == sizeof h &&
              znzwrite(zeros.data(), 1, pad, fp) == pad &&
              znzwrite(data.data(), 1, data.size(), fp) == data.size();
    if (znzclose(fp) != 0 || !ok) throw Error(what + "write failed");
  }
  std::uint64_t size = 0;
  try {
    size = io_detail::fileSize(path);
  } catch (const Error&) {
    throw Error(what + "niftilib did not write the file");
  }
  if (!nifti_is_gzfile(path.c_str()) && size < 352 + vol.byteCount())
    throw Error(what + "niftilib wrote an incomplete file");
}

void writeDen(const Volume& vol, const std::string& path) {
  requireData(vol, path);
  if (vol.type() != VoxelType::U8)
    throw Error("cannot write VolPack .den '" + path + "': the format holds u8 voxels only");
  requireShortDims(vol, path, "VolPack .den");
  io_detail::DenHeader h;
  for (int a = 0; a < 3; ++a) {
    auto len = static_cast<std::int16_t>(vol.dims()[a]);
    auto max = static_cast<std::int16_t>(len - 1);
    h.origLen[a] = h.extrLen[a] = h.mapLen[a] = len;
    h.origMax[a] = h.extrMax[a] = h.mapMax[a] = max;
  }
  h.length = static_cast<std::int32_t>(vol.voxelCount());  // <= 32767^3 < 2^45: see below
  if (vol.voxelCount() > 0x7fffffffu)
    throw Error("cannot write VolPack .den '" + path + "': more than 2^31-1 voxels");
  unsigned char header[io_detail::kDenHeaderBytes];
  io_detail::encodeDenHeader(h, header);
  auto f = io_detail::openForWriting(path);
  if (std::fwrite(header, 1, sizeof header, f.get()) != sizeof header ||
      std::fwrite(vol.bytes(), 1, vol.byteCount(), f.get()) != vol.byteCount() ||
      std::fclose(f.release()) != 0)
    throw Error("cannot write VolPack .den '" + path + "': write failed");
}

void writeRaw(const Volume& vol, const std::string& path, bool bigEndian) {
  requireData(vol, path);
  auto f = io_detail::openForWriting(path);
  const std::size_t es = voxelTypeSize(vol.type());
  const bool swap = es > 1 && bigEndian != io_detail::hostIsBigEndian();
  bool ok = true;
  if (!swap) {
    ok = std::fwrite(vol.bytes(), 1, vol.byteCount(), f.get()) == vol.byteCount();
  } else {
    constexpr std::size_t kChunk = 1 << 20;  // voxels per write
    std::vector<std::uint8_t> buf;
    for (std::size_t v = 0; ok && v < vol.voxelCount(); v += kChunk) {
      std::size_t n = std::min(kChunk, vol.voxelCount() - v);
      buf.assign(vol.bytes() + v * es, vol.bytes() + (v + n) * es);
      io_detail::swapBytes(buf.data(), n, es);
      ok = std::fwrite(buf.data(), 1, buf.size(), f.get()) == buf.size();
    }
  }
  if (!ok || std::fclose(f.release()) != 0) throw Error("cannot write raw '" + path + "': write failed");
}

}  // namespace tcvol
