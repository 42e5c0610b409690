#include "renderer/camera.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/geometric.hpp>

namespace tcvol {

namespace {
double bounded(double v, double lo, double hi, double fallback) { return std::isfinite(v) ? std::clamp(v, lo, hi) : fallback; }
}  // namespace

double sanitizedZoom(double zoom) { return bounded(zoom, kMinZoom, kMaxZoom, 1); }

CameraParams sanitized(const CameraParams& p) {
  CameraParams q;
  q.azimuth = bounded(p.azimuth, -kMaxCameraValue, kMaxCameraValue, 0);
  q.elevation = bounded(p.elevation, -kMaxCameraValue, kMaxCameraValue, 0);
  q.roll = bounded(p.roll, -kMaxCameraValue, kMaxCameraValue, 0);
  q.zoom = sanitizedZoom(p.zoom);
  q.panX = bounded(p.panX, -kMaxCameraValue, kMaxCameraValue, 0);
  q.panY = bounded(p.panY, -kMaxCameraValue, kMaxCameraValue, 0);
  return q;
}

Camera Camera::make(const CameraParams& p, const glm::dvec3& halfExtent, int width, int height) {
  constexpr double kDeg = 3.14159265358979323846 / 180.0;
  const double th = p.azimuth * kDeg, ph = p.elevation * kDeg, ps = p.roll * kDeg;
  Camera c;
  c.width = width;
  c.height = height;
  c.d = {std::sin(th) * std::cos(ph), std::sin(ph), std::cos(th) * std::cos(ph)};
  c.w = -c.d;
  glm::dvec3 u0{std::cos(th), 0, -std::sin(th)};
  glm::dvec3 v0 = glm::cross(c.d, u0);
  c.u = std::cos(ps) * u0 + std::sin(ps) * v0;
  c.v = -std::sin(ps) * u0 + std::cos(ps) * v0;
  double diag = 2 * glm::length(halfExtent);
  if (!(diag > 0)) diag = 1;  // a single voxel: any scale will do
  double zoom = p.zoom > 0 ? p.zoom : 1;
  c.scale = diag / (zoom * std::min(width, height));
  c.panX = p.panX;
  c.panY = p.panY;
  return c;
}

glm::dvec3 Camera::project(const glm::dvec3& p) const {
  double a = glm::dot(p, u) / scale, b = glm::dot(p, v) / scale;
  return {a + width * 0.5 + panX - 0.5, height * 0.5 + panY - b - 0.5, glm::dot(p, w)};
}

bool intersectBox(const glm::dvec3& o, const glm::dvec3& w, const glm::dvec3& h, double& tIn, double& tOut) {
  double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (w[a] == 0) {
      if (o[a] < -h[a] || o[a] > h[a]) return false;
      continue;
    }
    double inv = 1.0 / w[a];
    double ta = (-h[a] - o[a]) * inv, tb = (h[a] - o[a]) * inv;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (!(t0 <= t1)) return false;
  tIn = t0;
  tOut = t1;
  return true;
}

CameraParams orbitView(const CameraParams& start, double degrees, int i, int count) {
  CameraParams p = start;
  p.azimuth = start.azimuth + degrees * i / count;
  return p;
}

}  // namespace tcvol
