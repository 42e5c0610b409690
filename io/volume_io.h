#pragma once
// Loading volumes: files (NRRD, NIfTI-1, VolPack .den, raw) and built-in datasets.
#include <optional>
#include <string>

#include <glm/vec3.hpp>

#include "renderer/volume.h"

namespace tcvol {

// How to read a headerless raw file (also overrides nothing for other formats).
struct RawOptions {
  std::optional<Dims> dims;               // --dims NXxNYxNZ
  std::optional<VoxelType> type;          // --type u8|u16|i16|f32
  std::optional<glm::dvec3> spacing;      // --spacing SX,SY,SZ
  bool bigEndian = false;                 // --endian big
};

// Loads `spec`: "builtin:NAME", or a path whose format is chosen by its extension
// (.nrrd, .nhdr, .nii, .nii.gz, .den, .raw). Raw files need `raw.dims` and `raw.type`.
// Updates the volume's statistics (default window, NaN count). Throws Error.
Volume loadVolume(const std::string& spec, const RawOptions& raw = {});

// Parsers for the CLI's --dims and --spacing.
Dims parseDims(const std::string& text);
glm::dvec3 parseSpacing(const std::string& text);

}  // namespace tcvol
