#pragma once
// What a renderer holds in memory, by structure (docs/renderer.md, "Memory"): the volume as
// read, every level's voxel codes (level 0 may be the volume's own bytes), brick ranges,
// boundary cells, empty-space distances, TF tables, depth buffers and scratch images.
// `tcvol info --memory` prints it and the stats JSON carries it; a test checks that it adds
// up to the resident memory the OS measures.
#include <cstddef>
#include <string>
#include <vector>

#include "renderer/fast_renderer.h"
#include "renderer/volume.h"

namespace tcvol {

struct MemoryReport {
  struct Entry {
    std::string name;
    std::size_t bytes = 0;
  };
  std::vector<Entry> entries;
  std::size_t voxelCount = 0;  // of level 0
  bool level0Shared = false;   // level 0's codes are the volume's bytes
  std::size_t total() const;
  // Bytes per level-0 voxel of one entry (by name) or of all (name empty).
  double perVoxel(const std::string& name = {}) const;
  std::string text() const;  // one line an entry, then the total
};

// The volume and one fast renderer's structures (level 0 only).
MemoryReport memoryReport(const Volume& vol, const FastRenderer& r);

}  // namespace tcvol
