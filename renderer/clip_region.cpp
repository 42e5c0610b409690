#include "renderer/clip_region.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "renderer/error.h"

namespace tcvol {

namespace {

// The world coordinate of fraction f of the axis [-h, h]: the one formula every region uses.
inline double faceAt(double f, double h) { return -h + f * (2 * h); }

// Narrows [lo, hi] (indices, as doubles) to the n with A + n B >= 0 (keep) or to those
// without (keep false: the complement, so that a face splits the lattice in two exactly).
inline void narrow(double A, double B, bool keep, double& lo, double& hi) {
  if (B > 0) {
    const double c = std::ceil(-A / B);  // first n on the >= side
    if (keep) lo = std::max(lo, c);
    else hi = std::min(hi, c - 1);
  } else if (B < 0) {
    const double c = std::floor(-A / B);  // last n on the >= side
    if (keep) hi = std::min(hi, c);
    else lo = std::max(lo, c + 1);
  } else if ((A >= 0) != keep) {
    hi = lo - 1;  // the ray runs along the face, on the wrong side
  }
}

}  // namespace

bool ClipRegion::contains(const glm::dvec3& p, const glm::dvec3& h) const {
  for (int a = 0; a < 3; ++a) {
    if (lo[a] > 0 && !(p[a] >= faceAt(lo[a], h[a]))) return false;
    if (hi[a] < 1 && !(p[a] < faceAt(hi[a], h[a]))) return false;
  }
  for (int k = 0; k < planeCount; ++k)
    if (!(glm::dot(planes[k].normal, p) + planes[k].d >= 0)) return false;
  return true;
}

bool ClipRegion::operator==(const ClipRegion& o) const {
  if (lo != o.lo || hi != o.hi || planeCount != o.planeCount) return false;
  for (int k = 0; k < planeCount; ++k)
    if (!(planes[k] == o.planes[k])) return false;
  return true;
}

SampleSpan keptSamples(const ClipRegion& r, const glm::dvec3& h, const glm::dvec3& o, const glm::dvec3& w, double t0,
                       double delta, SampleSpan span) {
  if (span.empty()) return span;
  double lo = static_cast<double>(span.first), hi = static_cast<double>(span.last);
  const glm::dvec3 p0 = o + t0 * w;  // the position of sample 0
  for (int a = 0; a < 3; ++a) {
    const double B = delta * w[a];
    if (r.lo[a] > 0) narrow(p0[a] - faceAt(r.lo[a], h[a]), B, true, lo, hi);
    if (r.hi[a] < 1) narrow(p0[a] - faceAt(r.hi[a], h[a]), B, false, lo, hi);
  }
  for (int k = 0; k < r.planeCount; ++k) {
    const ClipPlane& pl = r.planes[k];
    narrow(glm::dot(pl.normal, p0) + pl.d, delta * glm::dot(pl.normal, w), true, lo, hi);
  }
  if (!(lo <= hi)) return {span.first, span.first - 1};
  return {static_cast<long>(lo), static_cast<long>(hi)};  // within span: no overflow
}

glm::dvec3 unitNormal(const glm::dvec3& n) {
  const double len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
  if (!std::isfinite(len) || !(len > 0)) throw Error("a clip plane's normal must be a finite, non-zero vector");
  if (std::abs(len - 1) <= 1e-12) return n;
  return n / len;
}

void validateClipRegion(const ClipRegion& r, const char* what) {
  const std::string w(what);
  for (int a = 0; a < 3; ++a) {
    if (!(r.lo[a] >= 0 && r.hi[a] <= 1 && r.lo[a] < r.hi[a]))
      throw Error(w + ": the crop box must have 0 <= lo < hi <= 1 on every axis (fractions of the volume's extent)");
  }
  if (r.planeCount < 0 || r.planeCount > ClipRegion::kMaxPlanes)
    throw Error(w + ": at most " + std::to_string(ClipRegion::kMaxPlanes) + " clip planes");
  for (int k = 0; k < r.planeCount; ++k) {
    const ClipPlane& p = r.planes[k];
    const double len = glm::length(p.normal);
    if (!std::isfinite(len) || std::abs(len - 1) > 1e-9 || !std::isfinite(p.d) || std::abs(p.d) > 1e12)
      throw Error(w + ": clip plane " + std::to_string(k + 1) + " needs a unit normal and a finite offset");
  }
}

}  // namespace tcvol
