#pragma once
// Patient-space placement (renderer/volume.h, docs/file-formats.md) in the terms of each
// format: a 4x4 affine (NIfTI sform/qform, VTK), per-axis space directions (NRRD).
#include "renderer/volume.h"

namespace tcvol::io_detail {

// From a voxel-to-space affine (row-major 4x4, millimetres, voxel indices i, j, k): the
// direction columns are its first three columns divided by the spacing, the origin its last.
// Returns a None placement when the matrix is not finite or a column is zero.
Placement placementFromAffine(const double m[4][4], const glm::dvec3& spacing, PatientSpace space);
// The affine of a placement (None: the axis-aligned grid at 0).
void affineFromPlacement(const Placement& p, const glm::dvec3& spacing, double m[4][4]);
// The placement expressed in `to` (RAS <-> LPS negates x and y); None/Unlabeled unchanged.
Placement convertSpace(const Placement& p, PatientSpace to);

}  // namespace tcvol::io_detail
