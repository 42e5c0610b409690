// NRRD through teem's nrrd library: attached (.nrrd) and detached (.nhdr) headers, every
// encoding teem reads (raw, gzip, ...), either endianness (teem swaps to native).
#include <teem/nrrd.h>

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <sstream>

#include "io/file_util.h"
#include "io/format_readers.h"
#include "io/teem_util.h"
#include "renderer/input_file.h"
#include "renderer/memory_budget.h"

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

// What teem is not asked about: read before teem parses the header, so that a line without
// end, an absurd size or the start of the data are known first.
struct HeaderScan {
  std::uint64_t dataOffset = 0;  // attached data: the byte after the blank line
  bool attached = false;
  bool detached = false;  // a "data file:" line
};

constexpr std::size_t kMaxHeaderLine = 4096, kMaxHeaderBytes = 1 << 20;

HeaderScan scanHeader(const std::string& path, const std::string& what) {
  io_detail::FilePtr f = io_detail::openForReading(path);
  HeaderScan scan;
  std::string line;
  std::uint64_t pos = 0;
  for (int lineNo = 1;; ++lineNo) {
    line.clear();
    int c = 0;
    while ((c = std::fgetc(f.get())) != EOF && c != '\n') {
      if (line.size() >= kMaxHeaderLine)
        throw Error(what + "header line " + std::to_string(lineNo) + " is longer than " + std::to_string(kMaxHeaderLine) + " bytes");
      line.push_back(static_cast<char>(c));
    }
    pos += line.size() + (c == '\n' ? 1 : 0);
    if (pos > kMaxHeaderBytes) throw Error(what + "the header is longer than 1 MiB");
    if (!line.empty() && line.back() == '\r') line.pop_back();
    // The magic exactly (teem leaks memory on some malformed ones, such as "NRRDnan").
    if (lineNo == 1 && !(line.size() == 8 && line.rfind("NRRD000", 0) == 0 && line[7] >= '1' && line[7] <= '5'))
      throw Error(what + "not a NRRD file (the first line must be the magic NRRD0001 .. NRRD0005)");
    if (line.empty()) {
      if (c == '\n') {
        scan.attached = true;
        scan.dataOffset = pos;
      }
      break;
    }
    if (line.find('\0') != std::string::npos) throw Error(what + "a NUL byte in header line " + std::to_string(lineNo));
    if (line.rfind("data file:", 0) == 0 || line.rfind("datafile:", 0) == 0) scan.detached = true;
    if (line.rfind("sizes:", 0) == 0) {
      std::istringstream in(line.substr(6));
      for (std::string w; in >> w;) {
        const bool digits = w.size() <= 18 && std::all_of(w.begin(), w.end(), [](unsigned char ch) { return std::isdigit(ch); });
        if (!digits || std::stoll(w) < 1)
          throw Error(what + "sizes: '" + escapeForMessage(w) + "' is not a whole number from 1 to 10^18");
      }
    }
    if (c == EOF) break;
  }
  if (!scan.attached && !scan.detached)
    throw Error(what + "no blank line ends the header, and no 'data file' names where the data is");
  return scan;
}

// The data's promise checked against the files before teem allocates anything for it: raw
// data must be in the file; gzip data must be gzip and decompress to enough bytes.
void checkDataSize(const Nrrd* hdr, const NrrdIoState* nio, const HeaderScan& scan, const std::string& path,
                   const std::string& what) {
  const std::uint64_t need = static_cast<std::uint64_t>(nrrdElementNumber(hdr)) * nrrdElementSize(hdr);
  try {
    requireMemory(need, "the NRRD data");
  } catch (const Error& e) {
    throw Error(what + e.what());
  }
  std::string dataFile;
  std::uint64_t offset = 0;
  if (nio->dataFNArr && nio->dataFNArr->len == 1 && nio->dataFN && nio->dataFN[0]) {
    dataFile = nio->dataFN[0];
    // Relative to the header's folder, as teem reads it.
    const std::filesystem::path df(dataFile);
    if (df.is_relative()) dataFile = (std::filesystem::path(path).parent_path() / df).string();
  } else if (nio->dataFNArr && nio->dataFNArr->len == 0 && scan.attached) {
    dataFile = path;
    offset = scan.dataOffset;
  } else {
    return;  // several data files or a file list: teem checks them as it reads
  }
  if (dataFile != path) {
    io_detail::requireReadableFile(dataFile);
  }
  if (nio->lineSkip != 0 || nio->byteSkip < 0) return;  // skips teem applies itself
  const std::string enc = nio->encoding && nio->encoding->name ? nio->encoding->name : "";
  const std::uint64_t size = io_detail::fileSize(dataFile);
  if (enc == "raw") {
    const std::uint64_t have = size > offset + nio->byteSkip ? size - offset - nio->byteSkip : 0;
    if (have < need)
      throw Error(what + "the header needs " + std::to_string(need) + " bytes of raw data, the file holds " + std::to_string(have));
  } else if (enc == "gzip") {
    if (nio->byteSkip != 0) return;
    const std::uint64_t compressed = size > offset ? size - offset : 0;
    if (need > io_detail::gzipMaxLength(compressed))
      throw Error(what + "the header needs " + std::to_string(need) + " bytes, more than " + std::to_string(compressed) +
                  " bytes of gzip data can hold");
    const std::uint64_t have = io_detail::gzipLength(dataFile, offset, need + (1u << 20), what);
    if (have < need)
      throw Error(what + "the gzip data holds " + std::to_string(have) + " bytes, the header needs " + std::to_string(need));
  }
}

}  // namespace

Volume readNrrd(const std::string& path) {
  io_detail::requireReadableFile(path);
  nrrdStateVerboseIO = 0;  // teem's own prints ("file not at EOF"): none on the terminal
  const std::string what = "cannot read NRRD '" + path + "': ";

  // Pass 1: the header only (teem allocates nothing for the data), so that dims and type are
  // validated before any allocation, however large the header claims the data to be.
  Layout layout;
  {
    NioPtr nio(nrrdIoStateNew());
    NrrdPtr hdr(nrrdNew());
    if (!nio || !hdr) throw Error(what + "out of memory");
    const HeaderScan scan = scanHeader(path, what);
    nio->skipData = AIR_TRUE;
    if (nrrdLoad(hdr.get(), path.c_str(), nio.get())) throw Error(what + io_detail::takeNrrdError());
    layout = checkLayout(hdr.get(), path);
    checkDataSize(hdr.get(), nio.get(), scan, path, what);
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
