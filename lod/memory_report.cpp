#include "lod/memory_report.h"

#include <cstdio>

namespace tcvol {

std::size_t MemoryReport::total() const {
  std::size_t t = 0;
  for (const Entry& e : entries) t += e.bytes;
  return t;
}

double MemoryReport::perVoxel(const std::string& name) const {
  if (voxelCount == 0) return 0;
  std::size_t b = 0;
  for (const Entry& e : entries)
    if (name.empty() || e.name == name) b += e.bytes;
  return static_cast<double>(b) / static_cast<double>(voxelCount);
}

std::string MemoryReport::text() const {
  std::string out;
  char line[160];
  for (const Entry& e : entries) {
    std::snprintf(line, sizeof line, "  %-28s %12.1f MiB  %6.3f B/voxel\n", e.name.c_str(), e.bytes / 1048576.0, perVoxel(e.name));
    out += line;
  }
  std::snprintf(line, sizeof line, "  %-28s %12.1f MiB  %6.3f B/voxel\n", "total", total() / 1048576.0, perVoxel());
  out += line;
  return out;
}

MemoryReport memoryReport(const Volume& vol, const LodRenderer& r) {
  MemoryReport m;
  const LodHierarchy& h = r.hierarchy();
  const FastRenderer::Memory lm = r.levelMemory();
  m.voxelCount = vol.voxelCount();
  m.level0Shared = h.grid(0).sharesVolumeBytes();
  const std::size_t level0Codes = h.grid(0).voxelBytes();
  m.entries.push_back({"volume (as read)", vol.byteCount()});
  m.entries.push_back({"level 0 codes", m.level0Shared ? 0 : level0Codes});
  m.entries.push_back({"levels >= 1 codes", lm.voxels - level0Codes});
  m.entries.push_back({"brick ranges", lm.bricks});
  m.entries.push_back({"boundary cells", lm.boundaryCells});
  m.entries.push_back({"empty distances", lm.emptyDistance});
  m.entries.push_back({"TF tables", lm.tfTable});
  m.entries.push_back({"depth buffers and scratch", lm.depthBuffers + r.scratchBytes()});
  return m;
}

}  // namespace tcvol
