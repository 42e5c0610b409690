#include "io/volume_part.h"

#include <fcntl.h>
#include <nifti1_io.h>
#include <teem/nrrd.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>

#include "io/builtin_datasets.h"
#include "io/file_util.h"
#include "io/format_registry.h"
#include "io/teem_util.h"

namespace tcvol {

namespace {

bool tryFileSize(const std::string& path, std::uint64_t& size) {
  try {
    size = io_detail::fileSize(path);
    return true;
  } catch (const Error&) {
    return false;
  }
}

bool dataInFile(const VoxelLayout& l) {
  std::uint64_t size = 0;
  if (!tryFileSize(l.dataFile, size)) return false;
  const std::uint64_t bytes = static_cast<std::uint64_t>(l.dims[0]) * l.dims[1] * l.dims[2] * voxelTypeSize(l.type);
  return l.offset <= size && bytes <= size - l.offset;
}

// Raw: exactly what readRaw (io/raw_reader.cpp) accepts: --dims and --type, the file's size
// exactly theirs, the byte order of --endian.
std::optional<VoxelLayout> rawLayout(const std::string& path, const RawOptions& raw) {
  if (!raw.dims || !raw.type) return std::nullopt;
  VoxelLayout l;
  l.dataFile = path;
  l.dims = *raw.dims;
  l.type = *raw.type;
  l.bigEndian = raw.bigEndian;
  l.spacing = raw.spacing.value_or(glm::dvec3(1, 1, 1));
  std::uint64_t size = 0;
  try {
    if (!tryFileSize(path, size) || size != checkedVolumeBytes(l.dims, voxelTypeSize(l.type))) return std::nullopt;
  } catch (const Error&) {
    return std::nullopt;
  }
  return l;
}

// NRRD: teem parses the header (nothing read of the data), as readNrrd's first pass does.
struct NrrdNuker {
  void operator()(Nrrd* n) const { if (n) nrrdNuke(n); }
};
struct NioNixer {
  void operator()(NrrdIoState* n) const { if (n) nrrdIoStateNix(n); }
};

// The spacing of one axis as readNrrd takes it (io/nrrd_reader.cpp): teem's spacing or the
// norm of the space direction, 1 where there is none usable.
double nrrdAxisSpacing(const Nrrd* n, unsigned axis) {
  double spacing = AIR_NAN;
  double dir[NRRD_SPACE_DIM_MAX];
  switch (nrrdSpacingCalculate(n, axis, &spacing, dir)) {
    case nrrdSpacingStatusScalarNoSpace:
    case nrrdSpacingStatusScalarWithSpace:
    case nrrdSpacingStatusDirection: break;
    default: return 1.0;
  }
  spacing = std::fabs(spacing);
  return std::isfinite(spacing) && spacing > 0 ? spacing : 1.0;
}

// The byte after the blank line that ends an attached header (a line of "\r" counts as blank,
// as readNrrd has it); nullopt when none within 1 MiB.
std::optional<std::uint64_t> attachedDataOffset(const std::string& path) {
  io_detail::FilePtr f = io_detail::openForReading(path);
  std::uint64_t pos = 0;
  std::size_t lineLength = 0;  // of the current line, a final '\r' not counted
  bool carriageReturn = false;
  for (int c; (c = std::fgetc(f.get())) != EOF;) {
    if (++pos > (1u << 20)) return std::nullopt;
    if (c == '\n') {
      if (lineLength == 0) return pos;
      lineLength = 0;
      carriageReturn = false;
    } else if (c == '\r' && !carriageReturn) {
      carriageReturn = true;
    } else {
      lineLength += carriageReturn ? 2 : 1;
      carriageReturn = false;
    }
  }
  return std::nullopt;
}

std::optional<VoxelLayout> nrrdLayout(const std::string& path) {
  nrrdStateVerboseIO = 0;
  std::unique_ptr<NrrdIoState, NioNixer> nio(nrrdIoStateNew());
  std::unique_ptr<Nrrd, NrrdNuker> hdr(nrrdNew());
  if (!nio || !hdr) return std::nullopt;
  nio->skipData = AIR_TRUE;
  if (nrrdLoad(hdr.get(), path.c_str(), nio.get())) {
    io_detail::takeNrrdError();  // readNrrd reads it again and says why
    return std::nullopt;
  }
  const Nrrd* n = hdr.get();
  unsigned first = 0;
  if (n->dim == 4 && n->axis[0].size == 1) first = 1;
  else if (n->dim != 3) return std::nullopt;
  VoxelLayout l;
  for (unsigned a = 0; a < 3; ++a) l.dims[a] = static_cast<std::int64_t>(n->axis[first + a].size);
  switch (n->type) {
    case nrrdTypeUChar: l.type = VoxelType::U8; break;
    case nrrdTypeUShort: l.type = VoxelType::U16; break;
    case nrrdTypeShort: l.type = VoxelType::I16; break;
    case nrrdTypeFloat: l.type = VoxelType::F32; break;
    default: return std::nullopt;  // double: readNrrd converts it
  }
  const std::string enc = nio->encoding && nio->encoding->name ? nio->encoding->name : "";
  if (enc != "raw" || nio->lineSkip != 0 || nio->byteSkip < 0 || nio->dataFSkip) return std::nullopt;
  if (!nio->dataFNArr) return std::nullopt;
  if (nio->dataFNArr->len == 1 && nio->dataFN && nio->dataFN[0]) {
    std::filesystem::path df(nio->dataFN[0]);
    if (df.is_relative()) df = std::filesystem::path(path).parent_path() / df;  // as teem reads it
    l.dataFile = df.string();
    l.offset = static_cast<std::uint64_t>(nio->byteSkip);
  } else if (nio->dataFNArr->len == 0) {
    const auto off = attachedDataOffset(path);
    if (!off) return std::nullopt;
    l.dataFile = path;
    l.offset = *off + static_cast<std::uint64_t>(nio->byteSkip);
  } else {
    return std::nullopt;
  }
  l.bigEndian = voxelTypeSize(l.type) > 1 && nio->endian == airEndianBig;
  if (voxelTypeSize(l.type) > 1 && nio->endian != airEndianBig && nio->endian != airEndianLittle) return std::nullopt;
  for (unsigned a = 0; a < 3; ++a) l.spacing[static_cast<int>(a)] = nrrdAxisSpacing(n, first + a);
  return l;
}

// NIfTI-1: the checks readNifti (io/nifti_reader.cpp) makes of the raw header, then niftilib's
// reading of it without the data.
std::optional<VoxelLayout> niftiLayout(const std::string& path) {
  if (!path.ends_with(".nii") && !path.ends_with(".NII")) return std::nullopt;  // not .nii.gz
  nifti_set_debug_level(0);
  int swapped = 0;
  std::unique_ptr<nifti_1_header, decltype(&std::free)> raw(nifti_read_header(path.c_str(), &swapped, 0), &std::free);
  if (!raw || raw->sizeof_hdr != 348 || std::memcmp(raw->magic, "n+1", 4) != 0) return std::nullopt;
  if (!(raw->vox_offset >= 352) || !(raw->vox_offset <= 1e15) || raw->vox_offset != std::floor(raw->vox_offset))
    return std::nullopt;
  const int ndim = raw->dim[0];
  if (ndim < 3 || ndim > 7) return std::nullopt;
  for (int d = 1; d <= 3; ++d)
    if (raw->dim[d] < 1) return std::nullopt;
  for (int d = 4; d <= ndim; ++d)
    if (raw->dim[d] != 1) return std::nullopt;
  struct Freer {
    void operator()(nifti_image* n) const { if (n) nifti_image_free(n); }
  };
  std::unique_ptr<nifti_image, Freer> nim(nifti_image_read(path.c_str(), 0));
  if (!nim || nim->nifti_type != NIFTI_FTYPE_NIFTI1_1 || !nim->iname || nifti_is_gzfile(nim->iname)) return std::nullopt;
  VoxelLayout l;
  switch (nim->datatype) {
    case DT_UINT8: l.type = VoxelType::U8; break;
    case DT_UINT16: l.type = VoxelType::U16; break;
    case DT_INT16: l.type = VoxelType::I16; break;
    case DT_FLOAT32: l.type = VoxelType::F32; break;
    default: return std::nullopt;
  }
  if (nim->nbyper != static_cast<int>(voxelTypeSize(l.type)) || nim->iname_offset < 0) return std::nullopt;
  l.dims = {nim->nx, nim->ny, nim->nz};
  if (static_cast<std::int64_t>(nim->nvox) != l.dims[0] * l.dims[1] * l.dims[2]) return std::nullopt;
  l.dataFile = nim->iname;
  l.offset = static_cast<std::uint64_t>(nim->iname_offset);
  const bool swap = nim->byteorder != nifti_short_order() && nim->swapsize > 1;
  l.bigEndian = swap != io_detail::hostIsBigEndian();
  auto pixdim = [](float d) {  // as readNifti takes it
    const double s = std::fabs(static_cast<double>(d));
    return std::isfinite(s) && s > 0 ? s : 1.0;
  };
  l.spacing = {pixdim(nim->dx), pixdim(nim->dy), pixdim(nim->dz)};
  return l;
}

void checkBox(const Dims& dims, const VoxelBox& box, const char* what) {
  for (int a = 0; a < 3; ++a)
    if (box.lo[a] < 0 || box.hi[a] > dims[a] || box.lo[a] >= box.hi[a])
      throw Error(std::string("internal: ") + what + ": the box lies outside the volume or is empty");
}

}  // namespace

std::optional<VoxelLayout> voxelLayout(const std::string& spec, const RawOptions& raw) {
  if (isBuiltin(spec) || spec.find('#') != std::string::npos) return std::nullopt;
  LoadOptions opts;
  opts.raw = raw;
  const FormatEntry& f = formatFor(spec, opts);  // "cannot open 'PATH': ..." or the format list
  std::optional<VoxelLayout> l;
  if (f.name == "raw") l = rawLayout(spec, raw);
  else if (f.name == "NRRD") l = nrrdLayout(spec);
  else if (f.name == "NIfTI") l = niftiLayout(spec);
  if (!l) return l;
  l->format = f.name;
  try {
    checkedVolumeBytes(l->dims, voxelTypeSize(l->type));
  } catch (const Error&) {
    return std::nullopt;
  }
  // --dims / --type that disagree with the file: loadVolume's message.
  if ((raw.dims && *raw.dims != l->dims) || (raw.type && *raw.type != l->type) || !dataInFile(*l)) return std::nullopt;
  if (raw.spacing) l->spacing = *raw.spacing;
  return l;
}

Volume readVoxelBox(const VoxelLayout& l, const VoxelBox& box) {
  checkBox(l.dims, box, "readVoxelBox");
  const std::string what = "cannot read '" + l.dataFile + "': ";
  const int fd = ::open(l.dataFile.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw Error(what + std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  const std::size_t vb = voxelTypeSize(l.type);
  const Dims s = box.size();
  Volume vol(l.type, s, l.spacing);
  std::uint8_t* out = vol.bytes();
  auto readAt = [&](std::uint8_t* dst, std::size_t n, std::uint64_t at) {
    while (n > 0) {
      const ssize_t got = ::pread(fd, dst, n, static_cast<off_t>(at));
      if (got < 0 && errno == EINTR) continue;
      if (got < 0) throw Error(what + std::strerror(errno));
      if (got == 0) throw Error(what + "short read of the voxel data (the file changed while it was read?)");
      dst += got;
      n -= static_cast<std::size_t>(got);
      at += static_cast<std::uint64_t>(got);
    }
  };
  const std::uint64_t nx = static_cast<std::uint64_t>(l.dims[0]), ny = static_cast<std::uint64_t>(l.dims[1]);
  // Whole rows: each z slab of the box is one run of bytes.
  const bool wholeRows = s[0] == l.dims[0];
  const std::size_t row = static_cast<std::size_t>(s[0]) * vb;
  for (std::int64_t k = 0; k < s[2]; ++k) {
    const std::uint64_t z = static_cast<std::uint64_t>(box.lo[2] + k);
    std::uint8_t* slab = out + static_cast<std::size_t>(k) * static_cast<std::size_t>(s[1]) * row;
    if (wholeRows) {
      readAt(slab, row * static_cast<std::size_t>(s[1]), l.offset + (z * ny + static_cast<std::uint64_t>(box.lo[1])) * nx * vb);
      continue;
    }
    for (std::int64_t j = 0; j < s[1]; ++j) {
      const std::uint64_t y = static_cast<std::uint64_t>(box.lo[1] + j);
      readAt(slab + static_cast<std::size_t>(j) * row, row,
             l.offset + ((z * ny + y) * nx + static_cast<std::uint64_t>(box.lo[0])) * vb);
    }
  }
  if (l.bigEndian != io_detail::hostIsBigEndian()) io_detail::swapBytes(out, vol.voxelCount(), vb);
  vol.updateStatistics();
  return vol;
}

Volume cropVolume(const Volume& vol, const VoxelBox& box) {
  checkBox(vol.dims(), box, "cropVolume");
  const std::size_t vb = voxelTypeSize(vol.type());
  const Dims s = box.size();
  Volume out(vol.type(), s, vol.spacing());
  std::uint8_t* dst = out.bytes();
  const std::uint8_t* src = vol.bytes();
  const std::size_t row = static_cast<std::size_t>(s[0]) * vb;
  for (std::int64_t k = 0; k < s[2]; ++k)
    for (std::int64_t j = 0; j < s[1]; ++j)
      std::memcpy(dst + (static_cast<std::size_t>(k * s[1] + j)) * row,
                  src + vol.index(box.lo[0], box.lo[1] + j, box.lo[2] + k) * vb, row);
  out.updateStatistics();
  return out;
}

VolumePart readVolumePart(const std::string& spec, const RawOptions& raw,
                          const std::function<VoxelBox(const Dims& whole)>& choose) {
  VolumePart p;
  if (const auto l = voxelLayout(spec, raw)) {
    p.whole = l->dims;
    p.spacing = l->spacing;
    p.box = choose(p.whole);
    p.atOffsets = true;
    if (!p.box.empty()) p.volume = readVoxelBox(*l, p.box);
    return p;
  }
  Volume whole = loadVolume(spec, raw);
  p.whole = whole.dims();
  p.spacing = whole.spacing();
  p.box = choose(p.whole);
  if (!p.box.empty()) p.volume = cropVolume(whole, p.box);
  return p;
}

}  // namespace tcvol
