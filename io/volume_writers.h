#pragma once
// Writing volumes: NRRD (teem), NIfTI-1 (niftilib), VolPack .den and raw. Used by the tests'
// round trips and for export. Every failure is a tcvol::Error.
#include <string>

#include "renderer/volume.h"

namespace tcvol {

struct NrrdWriteOptions {
  bool gzip = false;             // gzip encoding instead of raw
  bool spaceDirections = false;  // record spacing as diagonal space directions, not spacings
};

// .nrrd: attached header; .nhdr: detached header with the data beside it (NAME.raw[.gz]).
// Native byte order.
void writeNrrd(const Volume& vol, const std::string& path, const NrrdWriteOptions& opts = {});
// .nii or .nii.gz (gzip-compressed), pixdim = spacing, no scaling, no orientation, in the
// chosen byte order.
void writeNifti(const Volume& vol, const std::string& path, bool bigEndian = false);
// u8 only, each dimension at most 32767 (the header holds 16-bit sizes).
void writeDen(const Volume& vol, const std::string& path);
// The voxels alone, x fastest, in the chosen byte order.
void writeRaw(const Volume& vol, const std::string& path, bool bigEndian = false);

}  // namespace tcvol
