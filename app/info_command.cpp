// tcvol info: what a volume holds; with --memory, what rendering it holds in memory and how
// long each preparation takes.
#include <chrono>
#include <cstdio>

#include "app/commands.h"
#include "io/volume_info.h"
#include "io/volume_io.h"
#include "lod/lod_session.h"
#include "lod/lod_memory_report.h"
#include "renderer/clock.h"
#include "renderer/process_memory.h"
#include "view/scene.h"

namespace tcvol {

namespace {

// Reads the volume, builds every level and the per-TF structures of the scene's TF, renders
// one default frame at level 0 (shaded when asked), then prints the time of each step, the
// bytes of each structure and the resident memory the OS counts.
int runMemory(const SceneOptions& opt, bool shading) {
  const std::size_t baseline = residentBytes();
  const auto t0 = Clock::now();
  Scene scene = loadScene(opt);
  const double readMs = msSince(t0);
  auto t = Clock::now();
  LodOptions lo;
  auto lod = std::make_shared<LodHierarchy>(LodHierarchy::fromVolume(scene.volume, lo));
  const double levelsMs = msSince(t);
  LodRenderer renderer(lod, LodRenderer::Empty);
  const double tfMs = renderer.setTransferFunction(scene.tf);
  LodFrame f;
  f.settings.shading = shading;
  Image img;
  t = Clock::now();
  renderer.render(f, img);
  const double frameMs = msSince(t);
  const MemoryReport m = memoryReport(scene.volume, renderer);
  const std::size_t rss = residentBytes();
  std::printf("%s: %lldx%lldx%lld %s, %d levels\n", opt.volume.c_str(), static_cast<long long>(scene.volume.nx()),
              static_cast<long long>(scene.volume.ny()), static_cast<long long>(scene.volume.nz()),
              voxelTypeName(scene.volume.type()), lod->levelCount());
  std::printf("times: read %.0f ms, levels %.0f ms, TF structures (all levels) %.0f ms, first frame %dx%d %.0f ms\n", readMs,
              levelsMs, tfMs, f.settings.width, f.settings.height, frameMs);
  std::printf("memory by structure (level 0 codes %s):\n%s", m.level0Shared ? "shared with the volume" : "own",
              m.text().c_str());
  std::printf("resident: %.1f MiB now, %.1f MiB peak, %.1f MiB before reading; report + that baseline = %.1f MiB\n",
              rss / 1048576.0, peakResidentBytes() / 1048576.0, baseline / 1048576.0, (m.total() + baseline) / 1048576.0);
  // A TF change at level 0 alone, the structures rebuilt from the brick ranges.
  FastRenderer level0(lod->gridPtr(0));
  const double tf0Ms = level0.setTransferFunction(scene.tf);
  std::printf("TF structures of level 0 alone: %.0f ms\n", tf0Ms);
  return 0;
}

int runInfo(const SceneOptions& opt, bool memory, bool shading) {
  if (memory) return runMemory(opt, shading);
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
  auto memory = std::make_shared<bool>(false);
  auto shading = std::make_shared<bool>(false);
  auto* info = app.add_subcommand("info", "print a volume's dims, type, spacing, value range and histogram");
  info->add_option("file", opt->volume, "volume file or folder, PATH#N (series N of a DICOM folder) or builtin:NAME")->required();
  info->add_option("--dims", opt->dims, "raw files: NXxNYxNZ");
  info->add_option("--type", opt->type, "raw files: u8|u16|i16|f32");
  info->add_option("--spacing", opt->spacing, "voxel spacing SX,SY,SZ");
  info->add_option("--endian", opt->endian, "raw files: little|big");
  info->add_option("--tf", opt->tf, "transfer function (file or preset) for --memory");
  info->add_flag("--memory", *memory, "build every level and the TF's structures, render one frame, report bytes and times");
  info->add_flag("--shading", *shading, "with --memory: shade the frame");
  return {info, [opt, memory, shading] { return runInfo(*opt, *memory, *shading); }};
}

}  // namespace tcvol
