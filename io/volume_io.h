#pragma once
// Loading volumes: files and folders of every format in io/format_registry.h, and built-in
// datasets.
#include <optional>
#include <string>
#include <vector>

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

// What a reader gets besides the path.
struct LoadOptions {
  RawOptions raw;
  int series = 0;  // a folder holding several DICOM series: which one (1-based); 0: the only one
};

// A volume with what its reader found out about the file.
struct LoadedVolume {
  Volume volume;
  std::string format;                // the registry's name, "NRRD", "DICOM series", ...
  std::vector<std::string> details;  // lines for `tcvol info` (e.g. the DICOM series found)
};

// Loads `spec`: "builtin:NAME", or a file or folder whose format the registry chooses
// (io/format_registry.h). "PATH#N" picks series N of a DICOM folder. Raw files need
// `raw.dims` and `raw.type`. Updates the volume's statistics (default window, NaN count).
// Throws Error.
LoadedVolume loadVolumeDetailed(const std::string& spec, const RawOptions& raw = {});
Volume loadVolume(const std::string& spec, const RawOptions& raw = {});

// Parsers for the CLI's --dims and --spacing.
Dims parseDims(const std::string& text);
glm::dvec3 parseSpacing(const std::string& text);

}  // namespace tcvol
