#pragma once
// Patient orientation in the viewer: the renderer's world is the grid centred on the origin,
// axis-aligned, in millimetres (renderer/volume.h); the file's Placement says which patient
// direction each grid axis points to (docs/file-formats.md). From it the viewer opens a head
// upright and face to the viewer, and labels the patient axes on screen (docs/viewer.md,
// "Orientation").
#include <array>

#include <glm/mat3x3.hpp>
#include <glm/vec3.hpp>

#include "renderer/camera.h"
#include "renderer/volume.h"

namespace tcvol {

// The unit vectors, in world coordinates, of the patient's left, posterior and superior
// directions (whatever the file's convention, RAS or LPS). Only for a placement with an
// anatomical space (RAS, LPS); identity columns otherwise.
struct PatientAxes {
  bool known = false;
  glm::dvec3 left{1, 0, 0}, posterior{0, 1, 0}, superior{0, 0, 1};
};
PatientAxes patientAxes(const Placement& p);

// The camera basis [u v d] (image right, image up, toward the eye; world columns) of the
// front view: superior up, anterior toward the viewer, so the patient's left is on the
// image's right. Identity without a known anatomy.
glm::dmat3 frontViewBasis(const PatientAxes& axes);
// `user`'s angles taken relative to the front view (azimuth turns about the patient's
// superior axis); zoom and pan kept. Without a known anatomy: `user` itself.
CameraParams anatomicalCamera(const CameraParams& user, const PatientAxes& axes);

// A placement whose directions form a left-handed frame cannot be shown by turning the
// camera: the grid is a mirror image of the patient. The volume mirrored along i (its
// direction column negated, the origin at the old last voxel) is the same anatomy in a
// right-handed frame. Returns whether it mirrored.
bool mirrorToRightHanded(Volume& vol);

// The six labels of the patient axes on screen for a camera basis: each direction's image
// position as (right, down) in [-1, 1] and whether it points toward the viewer.
struct AxisLabel {
  char letter;       // L R P A S I
  double x, y;       // image right / down of the unit vector
  bool towardViewer;
};
std::array<AxisLabel, 6> axisLabels(const PatientAxes& axes, const glm::dmat3& cameraBasis);

// A round scale-bar length (1, 2 or 5 times a power of ten, in mm) near `targetMm`.
double niceLength(double targetMm);

}  // namespace tcvol
