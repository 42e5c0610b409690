#include "view/tracker.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace tcvol {

TrackerPose sanitized(const TrackerPose& p) {
  auto bound = [](double v, double lim) { return std::isfinite(v) ? std::clamp(v, -lim, lim) : 0.0; };
  return {bound(p.x, 1), bound(p.y, 1), bound(p.z, 1), bound(p.yaw, kMaxCameraValue), bound(p.pitch, kMaxCameraValue),
          bound(p.roll, kMaxCameraValue)};
}

namespace {
constexpr double kDeg = 3.14159265358979323846 / 180.0;
// Element (row, col) of a column-major glm matrix.
double at(const glm::dmat3& m, int row, int col) { return m[col][row]; }
}  // namespace

glm::dmat3 rotationYXZ(double a, double b, double c) {
  const double ca = std::cos(a * kDeg), sa = std::sin(a * kDeg);
  const double cb = std::cos(b * kDeg), sb = std::sin(b * kDeg);
  const double cc = std::cos(c * kDeg), sc = std::sin(c * kDeg);
  // glm constructors take columns.
  glm::dmat3 ry(glm::dvec3(ca, 0, -sa), glm::dvec3(0, 1, 0), glm::dvec3(sa, 0, ca));
  glm::dmat3 rx(glm::dvec3(1, 0, 0), glm::dvec3(0, cb, sb), glm::dvec3(0, -sb, cb));
  glm::dmat3 rz(glm::dvec3(cc, sc, 0), glm::dvec3(-sc, cc, 0), glm::dvec3(0, 0, 1));
  return ry * rx * rz;
}

void anglesYXZ(const glm::dmat3& m, double& a, double& b, double& c, double cHint) {
  // M(1,2) = -sin b; M(0,2), M(2,2) = sin a cos b, cos a cos b; M(1,0), M(1,1) = cos b (sin c, cos c).
  const double sb = std::clamp(-at(m, 1, 2), -1.0, 1.0);
  b = std::asin(sb) / kDeg;
  const double cb = std::sqrt(std::max(0.0, 1 - sb * sb));
  if (cb > 1e-9) {
    a = std::atan2(at(m, 0, 2), at(m, 2, 2)) / kDeg;
    c = std::atan2(at(m, 1, 0), at(m, 1, 1)) / kDeg;
    return;
  }
  // Gimbal lock: column 0 is (cos(a -+ c), 0, -sin(a -+ c)) for sin b = +-1.
  const double phi = std::atan2(-at(m, 2, 0), at(m, 0, 0)) / kDeg;
  c = cHint;
  a = sb > 0 ? phi + c : phi - c;
}

glm::dmat3 cameraBasis(const CameraParams& p) { return rotationYXZ(p.azimuth, -p.elevation, p.roll); }

CameraParams withBasis(const CameraParams& p, const glm::dmat3& basis) {
  CameraParams q = p;
  double a, b, c;
  anglesYXZ(basis, a, b, c, p.roll);
  q.azimuth = a;
  q.elevation = -b;
  q.roll = c;
  return q;
}

CameraParams applyTracker(const CameraParams& base, const TrackerPose& pose, int width, int height) {
  const glm::dmat3 r = rotationYXZ(pose.yaw, pose.pitch, pose.roll);
  CameraParams q = withBasis(base, cameraBasis(base) * glm::transpose(r));
  q.panX = base.panX + pose.x * width * 0.5;
  q.panY = base.panY - pose.y * height * 0.5;
  q.zoom = base.zoom * std::pow(4.0, pose.z);
  return q;
}

TrackerPose rotatePose(const TrackerPose& pose, const glm::dmat3& delta) {
  TrackerPose q = pose;
  anglesYXZ(delta * rotationYXZ(pose.yaw, pose.pitch, pose.roll), q.yaw, q.pitch, q.roll, pose.roll);
  return q;
}

namespace {
glm::dvec3 onBall(glm::dvec2 p) {
  const double r2 = p.x * p.x + p.y * p.y;
  if (r2 <= 1) return {p.x, p.y, std::sqrt(1 - r2)};
  const double r = std::sqrt(r2);
  return {p.x / r, p.y / r, 0};
}
}  // namespace

glm::dmat3 arcball(glm::dvec2 from, glm::dvec2 to) {
  const glm::dvec3 a = onBall(from), b = onBall(to);
  glm::dvec3 axis = glm::cross(a, b);
  const double s = glm::length(axis), c = std::clamp(glm::dot(a, b), -1.0, 1.0);
  if (s < 1e-12) return glm::dmat3(1.0);
  axis /= s;
  // Rodrigues: R = c I + s [k]x + (1 - c) k k^T.
  const glm::dmat3 k(glm::dvec3(0, axis.z, -axis.y), glm::dvec3(-axis.z, 0, axis.x), glm::dvec3(axis.y, -axis.x, 0));
  return glm::dmat3(c) + s * k + (1 - c) * glm::outerProduct(axis, axis);
}

CameraParams rotateCamera(const CameraParams& p, const glm::dmat3& delta) {
  return withBasis(p, cameraBasis(p) * glm::transpose(delta));
}

}  // namespace tcvol
