#include "io/placement_io.h"

#include <cmath>

namespace tcvol::io_detail {

Placement placementFromAffine(const double m[4][4], const glm::dvec3& spacing, PatientSpace space) {
  Placement p;
  for (int c = 0; c < 3; ++c) {
    glm::dvec3 col(m[0][c], m[1][c], m[2][c]);
    const double len = std::sqrt(col.x * col.x + col.y * col.y + col.z * col.z);
    if (!std::isfinite(len) || !(len > 0)) return {};
    p.direction[c] = col / len;
    p.origin[c] = m[c][3];
    if (!std::isfinite(p.origin[c])) return {};
  }
  (void)spacing;  // the column lengths are the file's own spacing
  p.space = space;
  return p;
}

void affineFromPlacement(const Placement& p, const glm::dvec3& spacing, double m[4][4]) {
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m[r][c] = r == c ? 1.0 : 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m[r][c] = p.direction[c][r] * spacing[c];
  for (int r = 0; r < 3; ++r) m[r][3] = p.origin[r];
}

Placement convertSpace(const Placement& p, PatientSpace to) {
  const bool anatomical = p.space == PatientSpace::RAS || p.space == PatientSpace::LPS;
  if (!anatomical || (to != PatientSpace::RAS && to != PatientSpace::LPS) || p.space == to) return p;
  Placement q = p;
  for (int c = 0; c < 3; ++c) {
    q.direction[c].x = -p.direction[c].x;
    q.direction[c].y = -p.direction[c].y;
  }
  q.origin.x = -p.origin.x;
  q.origin.y = -p.origin.y;
  q.space = to;
  return q;
}

}  // namespace tcvol::io_detail
