#include "renderer/memory_report.h"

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

MemoryReport memoryReport(const Volume& vol, const FastRenderer& r) {
  const FastRenderer::Memory fm = r.memory();
  MemoryReport m;
  m.voxelCount = vol.voxelCount();
  m.level0Shared = fm.voxelsShared;
  m.entries = {{"volume (as read)", vol.byteCount()},
               {"level 0 codes", fm.voxelsShared ? 0 : fm.voxels},
               {"brick ranges", fm.bricks},
               {"boundary cells", fm.boundaryCells},
               {"empty distances", fm.emptyDistance},
               {"TF tables", fm.tfTable},
               {"depth buffers and scratch", fm.depthBuffers}};
  return m;
}

}  // namespace tcvol
