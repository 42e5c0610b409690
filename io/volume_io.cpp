#include "io/volume_io.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <vector>

#include "io/builtin_datasets.h"
#include "io/file_util.h"
#include "io/format_registry.h"

namespace tcvol {
namespace {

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

// "PATH#N" -> PATH and series N, when PATH#N itself does not exist and N is a number.
std::string splitSeries(const std::string& spec, int& series) {
  auto hash = spec.rfind('#');
  if (hash == std::string::npos || hash + 1 >= spec.size()) return spec;
  const std::string n = spec.substr(hash + 1);
  if (!std::all_of(n.begin(), n.end(), [](unsigned char c) { return std::isdigit(c) != 0; }) ||
      std::filesystem::exists(spec))
    return spec;
  int v = 0;
  auto [end, ec] = std::from_chars(n.data(), n.data() + n.size(), v);
  if (ec != std::errc() || v < 1) throw Error("invalid series number in '" + spec + "': expected PATH#N with N >= 1");
  series = v;
  return spec.substr(0, hash);
}

}  // namespace

LoadedVolume loadVolumeDetailed(const std::string& spec, const RawOptions& raw) {
  LoadedVolume out;
  if (isBuiltin(spec)) {
    out.volume = makeBuiltin(spec.substr(8));
    out.volume.updateStatistics();
    out.format = "built-in";
  } else {
    LoadOptions opts;
    opts.raw = raw;
    const std::string path = splitSeries(spec, opts.series);
    // Each reader validates the header before allocating and updates the statistics.
    const FormatEntry& f = formatFor(path, opts);  // "cannot open 'PATH': ..." or the format list
    out = f.read(path, opts);
    out.format = f.name;
    const Volume& vol = out.volume;
    // Self-describing formats: --dims / --type, if given, must agree with the file.
    if (raw.dims && *raw.dims != vol.dims())
      throw Error("'" + spec + "' has dimensions " +
                  io_detail::dimsText(vol.nx(), vol.ny(), vol.nz()) + ", not the --dims " +
                  io_detail::dimsText((*raw.dims)[0], (*raw.dims)[1], (*raw.dims)[2]) + " given");
    if (raw.type && *raw.type != vol.type())
      throw Error("'" + spec + "' holds " + voxelTypeName(vol.type()) + " voxels, not the --type " +
                  voxelTypeName(*raw.type) + " given");
  }
  if (raw.spacing) out.volume.setSpacing(*raw.spacing);  // spacing does not touch the statistics
  return out;
}

Volume loadVolume(const std::string& spec, const RawOptions& raw) {
  return std::move(loadVolumeDetailed(spec, raw).volume);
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
