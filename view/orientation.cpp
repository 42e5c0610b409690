#include "view/orientation.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "view/tracker.h"

namespace tcvol {

PatientAxes patientAxes(const Placement& p) {
  PatientAxes a;
  if (p.space != PatientSpace::RAS && p.space != PatientSpace::LPS) return a;
  const glm::dmat3 inv = glm::inverse(p.direction);  // patient vector -> world (grid) vector
  // RAS: +x right, +y anterior; LPS: +x left, +y posterior; +z superior in both.
  const double s = p.space == PatientSpace::RAS ? -1 : 1;
  a.left = glm::normalize(inv * glm::dvec3(s, 0, 0));
  a.posterior = glm::normalize(inv * glm::dvec3(0, s, 0));
  a.superior = glm::normalize(inv * glm::dvec3(0, 0, 1));
  a.known = true;
  return a;
}

glm::dmat3 frontViewBasis(const PatientAxes& axes) {
  if (!axes.known) return glm::dmat3(1.0);
  // Gram-Schmidt from up (superior) and toward the eye (anterior), then right = up x eye.
  const glm::dvec3 v = axes.superior;
  glm::dvec3 d = -axes.posterior - glm::dot(-axes.posterior, v) * v;
  if (glm::length(d) < 1e-9) d = glm::abs(v.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0);
  d = glm::normalize(d - glm::dot(d, v) * v);
  const glm::dvec3 u = glm::cross(v, d);
  return glm::dmat3(u, v, d);
}

CameraParams anatomicalCamera(const CameraParams& user, const PatientAxes& axes) {
  if (!axes.known) return user;
  return withBasis(user, frontViewBasis(axes) * cameraBasis(user));
}

bool mirrorToRightHanded(Volume& vol) {
  Placement p = vol.placement();
  if (p.space == PatientSpace::None || glm::determinant(p.direction) >= 0) return false;
  const std::size_t bpv = voxelTypeSize(vol.type());
  const std::int64_t nx = vol.nx();
  std::uint8_t* b = vol.bytes();
  std::vector<std::uint8_t> row(static_cast<std::size_t>(nx) * bpv);
  for (std::int64_t k = 0; k < vol.nz(); ++k)
    for (std::int64_t j = 0; j < vol.ny(); ++j) {
      std::uint8_t* r = b + vol.index(0, j, k) * bpv;
      std::memcpy(row.data(), r, row.size());
      for (std::int64_t i = 0; i < nx; ++i)
        std::memcpy(r + static_cast<std::size_t>(i) * bpv, row.data() + static_cast<std::size_t>(nx - 1 - i) * bpv, bpv);
    }
  p.origin += p.direction[0] * (vol.spacing().x * static_cast<double>(nx - 1));
  p.direction[0] = -p.direction[0];
  vol.setPlacement(p);
  return true;
}

std::array<AxisLabel, 6> axisLabels(const PatientAxes& axes, const glm::dmat3& c) {
  const glm::dvec3 dirs[3] = {axes.left, axes.posterior, axes.superior};
  const char pos[3] = {'L', 'P', 'S'}, neg[3] = {'R', 'A', 'I'};
  std::array<AxisLabel, 6> out{};
  for (int a = 0; a < 3; ++a)
    for (int sgn = 0; sgn < 2; ++sgn) {
      const glm::dvec3 w = sgn == 0 ? dirs[a] : -dirs[a];
      out[static_cast<std::size_t>(2 * a + sgn)] = {sgn == 0 ? pos[a] : neg[a], glm::dot(w, c[0]), -glm::dot(w, c[1]),
                                                    glm::dot(w, c[2]) > 0};
    }
  return out;
}

double niceLength(double target) {
  if (!(target > 0) || !std::isfinite(target)) return 1;
  const double p = std::pow(10.0, std::floor(std::log10(target)));
  double best = p;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (std::abs(m * p - target) < std::abs(best - target)) best = m * p;
  return best;
}

}  // namespace tcvol
