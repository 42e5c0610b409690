#include "lod/lod_memory_report.h"

namespace tcvol {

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
