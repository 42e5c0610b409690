#include "io/volume_io.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <vector>

#include "io/builtin_datasets.h"
#include "io/file_util.h"
#include "io/format_readers.h"

namespace tcvol {
namespace {

enum class Format { Nrrd, Nifti, Den, Raw, Unknown };

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

Format formatOf(const std::string& path, const RawOptions& raw) {
  std::string lower = path;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (endsWith(lower, ".nrrd") || endsWith(lower, ".nhdr")) return Format::Nrrd;
  if (endsWith(lower, ".nii") || endsWith(lower, ".nii.gz")) return Format::Nifti;
  if (endsWith(lower, ".den")) return Format::Den;
  if (endsWith(lower, ".raw") || raw.dims) return Format::Raw;
  return Format::Unknown;
}

std::string trim(const std::string& s) {
  auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split(const std::string& s, const std::string& seps) {
  std::vector<std::string> parts(1);
  for (char c : s) {
    if (seps.find(c) != std::string::npos) parts.emplace_back();
    else parts.back() += c;
  }
  return parts;
}

}  // namespace

Volume loadVolume(const std::string& spec, const RawOptions& raw) {
  Volume vol;
  if (isBuiltin(spec)) {
    vol = makeBuiltin(spec.substr(8));
    vol.updateStatistics();
  } else {
    // Each reader validates the header before allocating and updates the statistics.
    io_detail::requireReadableFile(spec);  // "cannot open 'PATH': No such file or directory"
    switch (formatOf(spec, raw)) {
      case Format::Nrrd: vol = readNrrd(spec); break;
      case Format::Nifti: vol = readNifti(spec); break;
      case Format::Den: vol = readDen(spec); break;
      case Format::Raw: vol = readRaw(spec, raw); break;
      case Format::Unknown:
        throw Error("cannot read '" + spec +
                    "': unknown file format (expected .nrrd, .nhdr, .nii, .nii.gz, .den, .raw, "
                    "or a raw file with --dims and --type)");
    }
    // Self-describing formats: --dims / --type, if given, must agree with the file.
    if (raw.dims && *raw.dims != vol.dims())
      throw Error("'" + spec + "' has dimensions " +
                  io_detail::dimsText(vol.nx(), vol.ny(), vol.nz()) + ", not the --dims " +
                  io_detail::dimsText((*raw.dims)[0], (*raw.dims)[1], (*raw.dims)[2]) + " given");
    if (raw.type && *raw.type != vol.type())
      throw Error("'" + spec + "' holds " + voxelTypeName(vol.type()) + " voxels, not the --type " +
                  voxelTypeName(*raw.type) + " given");
  }
  if (raw.spacing) vol.setSpacing(*raw.spacing);  // spacing does not touch the statistics
  return vol;
}

Dims parseDims(const std::string& text) {
  const std::string bad = "invalid dimensions '" + text +
                          "': expected three positive integers NXxNYxNZ, e.g. 181x217x181";
  auto parts = split(trim(text), "xX");
  if (parts.size() != 3) throw Error(bad);
  Dims d{};
  for (int a = 0; a < 3; ++a) {
    const std::string& p = parts[a];
    if (p.empty() || !std::isdigit(static_cast<unsigned char>(p[0]))) throw Error(bad);
    auto [end, ec] = std::from_chars(p.data(), p.data() + p.size(), d[a]);
    if (ec == std::errc::result_out_of_range) throw Error(bad + " (a value is too large)");
    if (ec != std::errc() || end != p.data() + p.size() || d[a] < 1) throw Error(bad);
  }
  return d;
}

glm::dvec3 parseSpacing(const std::string& text) {
  const std::string bad = "invalid spacing '" + text +
                          "': expected SX,SY,SZ (or one value for all axes), each finite and > 0";
  auto parts = split(trim(text), ",");
  if (parts.size() != 1 && parts.size() != 3) throw Error(bad);
  double v[3];
  for (std::size_t a = 0; a < parts.size(); ++a) {
    std::string p = trim(parts[a]);
    if (p.empty()) throw Error(bad);
    auto [end, ec] = std::from_chars(p.data(), p.data() + p.size(), v[a]);
    if (ec != std::errc() || end != p.data() + p.size() || !std::isfinite(v[a]) || !(v[a] > 0))
      throw Error(bad);
  }
  if (parts.size() == 1) v[1] = v[2] = v[0];
  return {v[0], v[1], v[2]};
}

}  // namespace tcvol
