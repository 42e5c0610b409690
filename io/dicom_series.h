#pragma once
// DICOM series through GDCM (docs/file-formats.md, "DICOM series"): a folder of slice files,
// or one file of a series, read into a volume placed in patient space (LPS); and a writer of
// a volume as a series of CT slices (one file per z slice).
#include <string>
#include <vector>

#include "io/volume_io.h"

namespace tcvol {

struct DicomSeriesInfo {
  std::string uid;          // SeriesInstanceUID
  std::string description;  // SeriesDescription (may be empty)
  std::string modality;
  std::size_t files = 0;
};

// The series among the DICOM files of a folder (or of the folder holding `path`), ordered by
// SeriesInstanceUID; the numbers `PATH#N` picks are their 1-based positions.
std::vector<DicomSeriesInfo> listDicomSeries(const std::string& path);

// Reads series `series` (1-based; 0: the only series, or the one `path` belongs to when it
// is a file). Slices are sorted by position along the slice normal, spacing along it comes
// from the positions, rescale slope/intercept are applied (u8/u16/i16 kept when there is no
// rescale, i16 when the rescaled values are integers in its range, else f32). Missing,
// duplicate or unevenly spaced slices, gantry tilt, differing orientations or sizes: Error.
LoadedVolume readDicomSeries(const std::string& path, int series);

struct DicomWriteOptions {
  double slope = 1, intercept = 0;  // stored = (value - intercept) / slope, rounded
  std::string description = "tcvol";
  std::string seriesUid;            // empty: a new UID
};

// Writes `vol` (u8, u16 or i16) as files `folder`/slice0000.dcm ... (explicit VR little
// endian, CT Image Storage), with the volume's placement (LPS) or an axis-aligned one at the
// origin. `folder` is created; it must not hold any file yet. Throws Error.
void writeDicomSeries(const Volume& vol, const std::string& folder, const DicomWriteOptions& opts = {});

}  // namespace tcvol
