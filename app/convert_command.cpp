// tcvol convert IN OUT: reads any format of the registry (io/format_registry.h) and writes
// the one OUT's name asks for, keeping the voxels, spacing and patient-space placement.
// Nothing that exists is overwritten: a single-file output is written under a temporary
// name beside OUT and renamed onto it only when complete.
#include <cstdio>
#include <filesystem>
#include <system_error>
#include <unistd.h>

#include "app/commands.h"
#include "io/format_registry.h"
#include "io/volume_io.h"

namespace tcvol {
namespace fs = std::filesystem;

namespace {

struct ConvertOptions {
  SceneOptions scene;
  std::string out;
};

// The files a writer makes for `out` besides `out` itself (detached data).
std::vector<std::string> sideFiles(const std::string& out) {
  std::string lower = out;
  for (auto& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const fs::path p(out);
  if (lower.ends_with(".mhd")) return {(p.parent_path() / (p.stem().string() + ".zraw")).string()};
  if (lower.ends_with(".nhdr")) return {(p.parent_path() / (p.stem().string() + ".raw.gz")).string()};
  return {};
}

int runConvert(const ConvertOptions& opt) {
  const FormatEntry& writer = writerFor(opt.out);
  std::error_code ec;
  if (fs::exists(opt.out, ec))
    throw Error("cannot write '" + opt.out + "': it exists (nothing is overwritten; remove it first)");
  for (const auto& side : sideFiles(opt.out))
    if (fs::exists(side, ec)) throw Error("cannot write '" + opt.out + "': '" + side + "' exists (nothing is overwritten)");
  LoadedVolume in = loadVolumeDetailed(opt.scene.volume, opt.scene.raw());
  const bool singleFile = writer.name != "DICOM series" && sideFiles(opt.out).empty();
  if (singleFile) {
    // Same folder and same ending, so that the writer picks the same variant.
    const fs::path p(opt.out);
    const std::string tmp = (p.parent_path() / (".tcvol-convert-" + std::to_string(::getpid()) + "-" +
                                                p.filename().string())).string();
    try {
      writer.write(in.volume, tmp);
    } catch (...) {
      fs::remove(tmp, ec);
      throw;
    }
    fs::rename(tmp, opt.out, ec);
    if (ec) {
      fs::remove(tmp, ec);
      throw Error("cannot write '" + opt.out + "': " + ec.message());
    }
  } else {
    try {
      writer.write(in.volume, opt.out);
    } catch (...) {  // OUT did not exist before: remove what was begun
      fs::remove_all(opt.out, ec);
      for (const auto& side : sideFiles(opt.out)) fs::remove(side, ec);
      throw;
    }
  }
  std::printf("wrote %s (%s) from %s (%s): %lldx%lldx%lld %s\n", opt.out.c_str(), writer.name.c_str(),
              opt.scene.volume.c_str(), in.format.c_str(), static_cast<long long>(in.volume.nx()),
              static_cast<long long>(in.volume.ny()), static_cast<long long>(in.volume.nz()),
              voxelTypeName(in.volume.type()));
  return 0;
}

}  // namespace

Command addConvertCommand(CLI::App& app) {
  auto opt = std::make_shared<ConvertOptions>();
  auto* c = app.add_subcommand("convert", "convert a volume between formats (voxels, spacing, placement kept)");
  c->add_option("in", opt->scene.volume, "volume file or folder, PATH#N (DICOM series N) or builtin:NAME")->required();
  c->add_option("out", opt->out, "output file by extension (" + writableFormatListText() +
                                     "), or a new folder name without extension for a DICOM series")->required();
  c->add_option("--dims", opt->scene.dims, "raw input: NXxNYxNZ");
  c->add_option("--type", opt->scene.type, "raw input: u8|u16|i16|f32");
  c->add_option("--spacing", opt->scene.spacing, "voxel spacing SX,SY,SZ (overrides the input's)");
  c->add_option("--endian", opt->scene.endian, "raw input: little|big");
  return {c, [opt] { return runConvert(*opt); }};
}

}  // namespace tcvol
