#pragma once
// The memory report (renderer/memory_report.h) of a whole hierarchy: every level's codes and
// per-TF structures, the volume, and the LOD renderer's scratch.
#include "lod/lod_renderer.h"
#include "renderer/memory_report.h"

namespace tcvol {

MemoryReport memoryReport(const Volume& vol, const LodRenderer& r);

}  // namespace tcvol
