#pragma once
// The per-format readers behind loadVolume (docs/file-formats.md). Each validates the
// header's dimensions and type before allocating, returns the volume with the file's spacing
// (1 on any axis where the file has none or an unusable one) and with its statistics updated.
// Every failure, including a missing, truncated or corrupt file, is a tcvol::Error.
#include <string>

#include "io/volume_io.h"

namespace tcvol {

Volume readNrrd(const std::string& path);   // .nrrd (attached) or .nhdr (detached), via teem
Volume readNifti(const std::string& path);  // .nii or .nii.gz, NIfTI-1, via niftilib
Volume readDen(const std::string& path);    // VolPack .den (u8)
// Headerless voxels: needs opts.dims and opts.type; the file size must match exactly.
Volume readRaw(const std::string& path, const RawOptions& opts);

}  // namespace tcvol
