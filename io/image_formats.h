#pragma once
// Readers and writers of the image formats that came with VTK and libtiff
// (docs/file-formats.md): MetaImage (.mhd/.mha, VTK's MetaIO), VTK XML image data (.vti),
// NIfTI-2 (VTK's NIfTI reader) and TIFF (libtiff: multi-page files and folders of slices).
// Each validates dims and type before allocating, fills the volume's placement and
// statistics, and throws Error on every failure.
#include <string>

#include "renderer/volume.h"

namespace tcvol {

Volume readMetaImage(const std::string& path);  // .mhd (data beside it) or .mha, raw or compressed
// .mha: one file; .mhd: header + NAME.raw (or NAME.zraw when compressed). Placement: LPS.
void writeMetaImage(const Volume& vol, const std::string& path, bool compressed = false);

Volume readVti(const std::string& path);
void writeVti(const Volume& vol, const std::string& path);  // zlib-compressed appended data

// NIfTI-2 (.nii, .nii.gz with the 540-byte header); placement from sform, else qform (RAS).
Volume readNifti2(const std::string& path);
void writeNifti2(const Volume& vol, const std::string& path);

// A multi-page TIFF (one page per z slice) or, for a folder, its .tif/.tiff files in name
// order (one page each). 8/16-bit unsigned, 16-bit signed, 32-bit float grey pages.
Volume readTiff(const std::string& path);
// One page per z slice, uncompressed (or deflate), with the x/y spacing as resolution (mm).
void writeTiff(const Volume& vol, const std::string& path, bool deflate = false);

}  // namespace tcvol
