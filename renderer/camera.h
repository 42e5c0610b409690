#pragma once
// The parallel-projection camera of docs/rendering-model.md section 4.
#include <glm/vec3.hpp>

namespace tcvol {

struct CameraParams {
  double azimuth = 0;    // theta, degrees
  double elevation = 0;  // phi, degrees
  double roll = 0;       // psi, degrees
  double zoom = 1;
  double panX = 0, panY = 0;  // pixels: the image of the volume moves right / down
  bool operator==(const CameraParams&) const = default;
};

// View i of an orbit: `start` turned in azimuth by degrees * i / count (count views spread
// over `degrees`; count 1: `degrees` per view). The one orbit of the CLI, the bench and the
// camera paths, so that they all compute the same angles to the last bit.
CameraParams orbitView(const CameraParams& start, double degrees, int i, int count);
// What a camera may be asked for (flags, camera paths, the viewer's input): zoom in
// [kMinZoom, kMaxZoom], angles (degrees) and pan (pixels) within +-kMaxCameraValue.
constexpr double kMinZoom = 1e-3, kMaxZoom = 1e3, kMaxCameraValue = 1e6;
// Keeps a pose well defined whatever the input did to it: a non-finite value becomes the
// default's (std::clamp would pass NaN on), a finite one is clamped to the bounds above.
CameraParams sanitized(const CameraParams& p);
double sanitizedZoom(double zoom);

struct Camera {
  int width = 0, height = 0;
  glm::dvec3 d{0, 0, 1};  // toward the eye
  glm::dvec3 w{0, 0, -1}; // ray direction, -d
  glm::dvec3 u{1, 0, 0};  // image right (after roll)
  glm::dvec3 v{0, 1, 0};  // image up (after roll)
  double scale = 1;       // world units per pixel
  double panX = 0, panY = 0;

  // halfExtent: half the box spanned by the voxel centres (its diagonal is D = 2|halfExtent|).
  static Camera make(const CameraParams& p, const glm::dvec3& halfExtent, int width, int height);

  // Ray origin in the (u, v) plane through the world origin for pixel coordinates (px, py),
  // where pixel (x, y)'s centre is (x + 0.5, y + 0.5) and y = 0 is the top row.
  glm::dvec3 rayOrigin(double px, double py) const {
    double a = (px - width * 0.5 - panX) * scale;
    double b = (height * 0.5 - py + panY) * scale;
    return u * a + v * b;
  }
  // World point -> continuous pixel coordinates such that pixel (x, y)'s centre is (x, y),
  // and the ray parameter t of the point (p = origin + t w).
  glm::dvec3 project(const glm::dvec3& p) const;
};

// Ray/box intersection for the box [-h, h]: [tIn, tOut] of the ray o + t w, false if it
// misses. Robust for w components that are exactly zero (axis-aligned views); a ray
// touching a face counts as crossing it.
bool intersectBox(const glm::dvec3& o, const glm::dvec3& w, const glm::dvec3& h, double& tIn, double& tOut);

}  // namespace tcvol
