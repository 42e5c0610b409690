#pragma once
// Reading a box of a volume's voxels (docs/parallel-ranks.md, "What each rank holds"): a rank
// of `tcvol render` under mpirun reads only its part of the file. Where a file keeps its
// voxels uncompressed at a byte offset of one file (raw, NRRD with raw encoding, single-file
// NIfTI-1 .nii), the box is read row by row at offsets (pread); every other volume (gzip,
// other formats, built-ins) is read whole by the format's reader and cropped.
#include <functional>
#include <optional>
#include <string>

#include "io/volume_io.h"
#include "renderer/volume.h"

namespace tcvol {

// Voxels [lo, hi) on each axis.
struct VoxelBox {
  Dims lo{0, 0, 0}, hi{0, 0, 0};
  bool empty() const { return lo[0] >= hi[0] || lo[1] >= hi[1] || lo[2] >= hi[2]; }
  Dims size() const { return {hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]}; }
};

// Where a file keeps its voxels: x fastest, uncompressed, from byte `offset` of `dataFile`.
struct VoxelLayout {
  std::string dataFile;
  std::uint64_t offset = 0;
  Dims dims{0, 0, 0};
  VoxelType type = VoxelType::U8;
  glm::dvec3 spacing{1, 1, 1};
  bool bigEndian = false;
  std::string format;  // the registry's name (io/format_registry.h)
};

// The layout of `spec` when its voxels can be read at offsets exactly as its reader would
// give them (the same type, spacing and bytes): a raw file, a NRRD with raw encoding in one
// data file of a u8, u16, i16 or f32 type, a single-file NIfTI-1 .nii of those types. nullopt
// for everything else, and for any header the format's reader would refuse or read otherwise
// (so that reader runs and gives its own message).
std::optional<VoxelLayout> voxelLayout(const std::string& spec, const RawOptions& raw = {});

// The voxels of `box` (inside layout.dims) read at offsets, one read per row (per slab when
// the box spans whole rows), in native byte order; statistics updated (the part's own).
Volume readVoxelBox(const VoxelLayout& layout, const VoxelBox& box);

// A copy of the voxels of `box` (inside vol's dims) with vol's spacing, type and window (when
// one was set); statistics updated (the part's own).
Volume cropVolume(const Volume& vol, const VoxelBox& box);

struct VolumePart {
  Volume volume;        // the box's voxels; none (dims 0) for an empty box
  Dims whole{0, 0, 0};  // the whole volume's dims
  VoxelBox box;         // where volume lies in the whole
  glm::dvec3 spacing{1, 1, 1};  // the whole volume's (also for an empty box)
  bool atOffsets = false;       // read at offsets, not whole and cropped
};

// The box `choose(whole dims)` of `spec`: read at offsets when voxelLayout() gives a layout,
// else the whole volume loaded (loadVolume) and cropped. --spacing overrides as loadVolume
// does; the placement is not carried (the renderer does not use it). Throws Error.
VolumePart readVolumePart(const std::string& spec, const RawOptions& raw,
                          const std::function<VoxelBox(const Dims& whole)>& choose);

}  // namespace tcvol
