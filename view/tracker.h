#pragma once
// A simulated 6-DOF tracker held in the hand, and how its pose moves our parallel-projection
// camera (docs/rendering-model.md section 4). docs/viewer.md, "Tracker mapping", explains it.
//
// Orientation: the camera's basis [u' v' d] is the matrix C = Ry(azimuth) Rx(-elevation)
// Rz(roll) (columns in world coordinates). The tracker turns the volume by
// R = Ry(yaw) Rx(pitch) Rz(roll) about the camera's own axes (yaw about image up, pitch
// about image right, roll about the view axis), which is the camera C' = C R^T with the
// volume fixed. Position: x, y in [-1, 1] move the image of the volume by half the image
// width / height (panX += x W/2, panY -= y H/2, +y up); z in [-1, 1] toward the viewer
// scales: zoom *= 4^z.
#include <glm/mat3x3.hpp>
#include <glm/vec2.hpp>

#include "renderer/camera.h"

namespace tcvol {

struct TrackerPose {
  double x = 0, y = 0, z = 0;            // [-1, 1]
  double yaw = 0, pitch = 0, roll = 0;   // degrees
};

// The pose with x, y, z clamped to [-1, 1] and angles to +-kMaxCameraValue; a non-finite
// value becomes 0 (whatever the input did, the pose stays drawable and renderable).
TrackerPose sanitized(const TrackerPose& pose);

// Rotation Ry(a) Rx(b) Rz(c), angles in degrees, and back (b in [-90, 90]; at b = +-90
// only a + c or a - c is defined: c is set to `cHint` and a absorbs the rest).
glm::dmat3 rotationYXZ(double a, double b, double c);
void anglesYXZ(const glm::dmat3& m, double& a, double& b, double& c, double cHint = 0);

// The camera basis matrix C of `p` and the parameters that give a basis matrix back
// (azimuth, elevation, roll; zoom and pan kept from `p`).
glm::dmat3 cameraBasis(const CameraParams& p);
CameraParams withBasis(const CameraParams& p, const glm::dmat3& basis);

// The camera the tracker pose gives, from the base camera the mouse controls, for an image
// of width x height pixels.
CameraParams applyTracker(const CameraParams& base, const TrackerPose& pose, int width, int height);
// The pose turned by `delta`, a rotation in camera coordinates (R' = delta R).
TrackerPose rotatePose(const TrackerPose& pose, const glm::dmat3& delta);

// Arcball (Shoemake): the rotation taking the sphere point under `from` to the one under
// `to`, both in a unit disc: x right, y up, |p| <= 1 on the ball, outside it the rim.
glm::dmat3 arcball(glm::dvec2 from, glm::dvec2 to);
// The base camera turned so the volume follows an arcball drag (C' = C delta^T).
CameraParams rotateCamera(const CameraParams& p, const glm::dmat3& delta);

}  // namespace tcvol
