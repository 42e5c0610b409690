// NRRD through teem's nrrd library: attached (.nrrd) and detached (.nhdr) headers, every
// encoding teem reads (raw, gzip, ...), either endianness (teem swaps to native).
#include <teem/nrrd.h>

#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "io/file_util.h"
#include "io/format_readers.h"
#include "io/teem_util.h"

namespace tcvol {
namespace {

struct NrrdNuker {
  void operator()(Nrrd* n) const { if (n) nrrdNuke(n); }
};
struct NioNixer {
  void operator()(NrrdIoState* n) const { if (n) nrrdIoStateNix(n); }
};
using NrrdPtr = std::unique_ptr<Nrrd, NrrdNuker>;
using NioPtr = std::unique_ptr<NrrdIoState, NioNixer>;

struct Layout {
  Dims dims{};
  VoxelType type = VoxelType::U8;
  unsigned firstAxis = 0;  // 1 when a leading axis of size 1 was squeezed
};

Layout checkLayout(const Nrrd* n, const std::string& path) {
  const std::string what = "cannot read NRRD '" + path + "': ";
  Layout l;
  if (n->dim == 4 && n->axis[0].size == 1) {
    l.firstAxis = 1;
  } else if (n->dim != 3) {
    throw Error(what + "it has " + std::to_string(n->dim) +
                " axes; only 3-D volumes are supported (or 4-D with a first axis of size 1)");
  }
  for (unsigned a = 0; a < 3; ++a) {
    size_t s = n->axis[l.firstAxis + a].size;
    if (s > static_cast<size_t>(INT64_MAX)) throw Error(what + "axis size out of range");
    l.dims[a] = static_cast<std::int64_t>(s);
  }
  switch (n->type) {
    case nrrdTypeUChar: l.type = VoxelType::U8; break;
    case nrrdTypeUShort: l.type = VoxelType::U16; break;
    case nrrdTypeShort: l.type = VoxelType::I16; break;
    case nrrdTypeFloat: l.type = VoxelType::F32; break;
    case nrrdTypeDouble: l.type = VoxelType::F32; break;  // converted, range-checked
    default: {
      const char* name = airEnumStr(nrrdType, n->type);
      throw Error(what + "voxel type '" + std::string(name ? name : "?") +
                  "' is not supported (use uchar, ushort, short, float or double)");
    }
  }
  // Dims >= 1, no overflow, fits in memory: checked before anything is allocated.
  try {
    checkedVolumeBytes(l.dims, voxelTypeSize(l.type));
  } catch (const Error& e) {
    throw Error(what + e.what());
  }
  return l;
}

double axisSpacing(const Nrrd* n, unsigned axis) {
  double spacing = AIR_NAN;
  double dir[NRRD_SPACE_DIM_MAX];
  int status = nrrdSpacingCalculate(n, axis, &spacing, dir);
  switch (status) {
    case nrrdSpacingStatusScalarNoSpace:
    case nrrdSpacingStatusScalarWithSpace:
    case nrrdSpacingStatusDirection:  // spacing is the norm of the space direction
      break;
    default:
      return 1.0;
  }
  spacing = std::fabs(spacing);
  return std::isfinite(spacing) && spacing > 0 ? spacing : 1.0;
}

// The file's placement: its space (RAS, LAS and LPS kinds; LAS as RAS with x negated;
// other spaces with directions as "unlabeled"), the unit space directions and the origin.
Placement nrrdPlacement(const Nrrd* n, unsigned firstAxis) {
  if (n->spaceDim != 3) return {};
  Placement p;
  double flipX = 1;
  switch (n->space) {
    case nrrdSpaceRightAnteriorSuperior: case nrrdSpaceRightAnteriorSuperiorTime: p.space = PatientSpace::RAS; break;
    case nrrdSpaceLeftPosteriorSuperior: case nrrdSpaceLeftPosteriorSuperiorTime: p.space = PatientSpace::LPS; break;
    case nrrdSpaceLeftAnteriorSuperior: case nrrdSpaceLeftAnteriorSuperiorTime: p.space = PatientSpace::RAS; flipX = -1; break;
    default: p.space = PatientSpace::Unlabeled; break;
  }
  for (unsigned a = 0; a < 3; ++a) {
    const double* d = n->axis[firstAxis + a].spaceDirection;
    glm::dvec3 v(d[0] * flipX, d[1], d[2]);
    const double len = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
    if (!std::isfinite(len) || !(len > 0)) return {};
    p.direction[static_cast<int>(a)] = v / len;
  }
  for (int r = 0; r < 3; ++r) {
    double o = n->spaceOrigin[r];
    p.origin[r] = std::isfinite(o) ? o * (r == 0 ? flipX : 1.0) : 0.0;
  }
  return p;
}

}  // namespace

Volume readNrrd(const std::string& path) {
  io_detail::requireReadableFile(path);
  const std::string what = "cannot read NRRD '" + path + "': ";

  // Pass 1: the header only (teem allocates nothing for the data), so that dims and type are
  // validated before any allocation, however large the header claims the data to be.
  Layout layout;
  {
    NioPtr nio(nrrdIoStateNew());
    NrrdPtr hdr(nrrdNew());
    if (!nio || !hdr) throw Error(what + "out of memory");
    nio->skipData = AIR_TRUE;
    if (nrrdLoad(hdr.get(), path.c_str(), nio.get())) throw Error(what + io_detail::takeNrrdError());
    layout = checkLayout(hdr.get(), path);
  }

  // Pass 2: the data.
  NrrdPtr n(nrrdNew());
  if (!n) throw Error(what + "out of memory");
  if (nrrdLoad(n.get(), path.c_str(), nullptr)) throw Error(what + io_detail::takeNrrdError());
  Layout again = checkLayout(n.get(), path);
  if (again.dims != layout.dims || again.type != layout.type || !n->data)
    throw Error(what + "the file changed while it was read");

  glm::dvec3 spacing;
  for (unsigned a = 0; a < 3; ++a) spacing[a] = axisSpacing(n.get(), layout.firstAxis + a);

  Volume vol(layout.type, layout.dims, spacing);
  const std::size_t count = vol.voxelCount();
  if (n->type == nrrdTypeDouble) {
    const auto* src = static_cast<const double*>(n->data);
    for (std::size_t i = 0; i < count; ++i) {
      double x = src[i];
      if (std::isfinite(x) && std::fabs(x) > FLT_MAX) {
        char buf[40];
        std::snprintf(buf, sizeof buf, "%g", x);
        throw Error(what + "the double value " + buf + " (voxel " + std::to_string(i) +
                    ") exceeds the float range");
      }
      vol.setRaw(i, x);
    }
  } else {
    if (nrrdElementNumber(n.get()) * nrrdElementSize(n.get()) != vol.byteCount())
      throw Error(what + "data size does not match its header");
    std::memcpy(vol.bytes(), n->data, vol.byteCount());
  }
  vol.setPlacement(nrrdPlacement(n.get(), layout.firstAxis));
  vol.updateStatistics();
  return vol;
}

}  // namespace tcvol
