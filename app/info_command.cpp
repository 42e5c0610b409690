// tcvol info: what a volume holds.
#include <cstdio>

#include "app/commands.h"
#include "io/volume_info.h"
#include "io/volume_io.h"

namespace tcvol {

namespace {
int runInfo(const SceneOptions& opt) {
  LoadedVolume v = loadVolumeDetailed(opt.volume, opt.raw());
  std::string text = describeVolume(v.volume, opt.volume);
  // The format and what its reader found (e.g. the DICOM series) after the source line.
  std::string extra = "format:      " + v.format + "\n";
  for (const auto& d : v.details) extra += d + "\n";
  text.insert(text.find('\n') + 1, extra);
  std::fputs(text.c_str(), stdout);
  return 0;
}

}  // namespace

Command addInfoCommand(CLI::App& app) {
  auto opt = std::make_shared<SceneOptions>();
  auto* info = app.add_subcommand("info", "print a volume's dims, type, spacing, value range and histogram");
  info->add_option("file", opt->volume, "volume file or folder, PATH#N (series N of a DICOM folder) or builtin:NAME")->required();
  info->add_option("--dims", opt->dims, "raw files: NXxNYxNZ");
  info->add_option("--type", opt->type, "raw files: u8|u16|i16|f32");
  info->add_option("--spacing", opt->spacing, "voxel spacing SX,SY,SZ");
  info->add_option("--endian", opt->endian, "raw files: little|big");
  return {info, [opt] { return runInfo(*opt); }};
}

}  // namespace tcvol
