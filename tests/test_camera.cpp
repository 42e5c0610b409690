// The camera against the contract's formulas (docs/rendering-model.md section 4).
#include <cmath>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "renderer/camera.h"

using namespace tcvol;

namespace {
void expectVec(const glm::dvec3& a, const glm::dvec3& b, double tol = 1e-12) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}
// std::clamp passes NaN on; sanitized() never does.
TEST(Camera, SanitizedParamsAreFiniteAndBounded) {
  CameraParams p;
  p.azimuth = std::nan("");
  p.zoom = std::nan("");
  p.panX = HUGE_VAL;
  p.panY = -3;
  p.roll = 1e9;
  const CameraParams q = sanitized(p);
  EXPECT_EQ(q.azimuth, 0);
  EXPECT_EQ(q.zoom, 1);
  EXPECT_EQ(q.panX, 0);
  EXPECT_EQ(q.panY, -3);
  EXPECT_EQ(q.roll, kMaxCameraValue);
  EXPECT_EQ(sanitizedZoom(1e-9), kMinZoom);
  EXPECT_EQ(sanitizedZoom(1e9), kMaxZoom);
  EXPECT_EQ(sanitizedZoom(2.5), 2.5);
}

}  // namespace

TEST(Camera, DefaultLooksDownMinusZ) {
  Camera c = Camera::make({}, {10, 10, 10}, 100, 100);
  expectVec(c.w, {0, 0, -1});
  expectVec(c.u, {1, 0, 0});
  expectVec(c.v, {0, 1, 0});
  EXPECT_NEAR(c.scale, 2 * std::sqrt(300.0) / 100, 1e-12);
}

TEST(Camera, FollowsTheFormulas) {
  const double th = 0.7, ph = -0.4, ps = 1.1;
  constexpr double deg = 180 / 3.14159265358979323846;
  Camera c = Camera::make({th * deg, ph * deg, ps * deg, 2, 0, 0}, {3, 4, 5}, 64, 48);
  glm::dvec3 d(std::sin(th) * std::cos(ph), std::sin(ph), std::cos(th) * std::cos(ph));
  glm::dvec3 u(std::cos(th), 0, -std::sin(th));
  glm::dvec3 v = glm::cross(d, u);
  expectVec(c.d, d);
  expectVec(c.u, std::cos(ps) * u + std::sin(ps) * v);
  expectVec(c.v, -std::sin(ps) * u + std::cos(ps) * v);
  EXPECT_NEAR(c.scale, 2 * std::sqrt(50.0) / (2 * 48), 1e-12);
  // An orthonormal, right-handed frame.
  EXPECT_NEAR(glm::dot(c.u, c.v), 0, 1e-12);
  expectVec(glm::cross(c.u, c.v), c.d);
}

TEST(Camera, RightVectorIsDefinedStraightUp) {
  Camera c = Camera::make({30, 90, 0, 1, 0, 0}, {1, 1, 1}, 10, 10);
  expectVec(c.w, {0, -1, 0}, 1e-12);
  EXPECT_NEAR(glm::length(c.u), 1, 1e-12);
  EXPECT_NEAR(glm::length(c.v), 1, 1e-12);
}

TEST(Camera, PixelRaysAndProjectionAreInverse) {
  Camera c = Camera::make({20, 10, 5, 1.5, 3, -2}, {5, 6, 7}, 40, 30);
  // Top-left pixel centre goes through ((0.5 - W/2 - px) s, (H/2 - 0.5 + py) s).
  glm::dvec3 o = c.rayOrigin(0.5, 0.5);
  EXPECT_NEAR(glm::dot(o, c.u), (0.5 - 20 - 3) * c.scale, 1e-12);
  EXPECT_NEAR(glm::dot(o, c.v), (15 - 0.5 - 2) * c.scale, 1e-12);
  glm::dvec3 p = c.project(o + 3.0 * c.w);
  EXPECT_NEAR(p.x, 0, 1e-9);
  EXPECT_NEAR(p.y, 0, 1e-9);
  EXPECT_NEAR(p.z, 3, 1e-9);
}

TEST(Camera, BoxIntersectionHandlesAxisAlignedRays) {
  double t0, t1;
  ASSERT_TRUE(intersectBox({0.5, 1, 10}, {0, 0, -1}, {1, 1, 1}, t0, t1));  // touching the y face
  EXPECT_DOUBLE_EQ(t0, 9);
  EXPECT_DOUBLE_EQ(t1, 11);
  EXPECT_FALSE(intersectBox({0.5, 1.0001, 10}, {0, 0, -1}, {1, 1, 1}, t0, t1));
  ASSERT_TRUE(intersectBox({-5, 0, 0}, glm::normalize(glm::dvec3(1, 1, 0)), {1, 1, 1}, t0, t1) == false);
}

TEST(Camera, OrbitViewSpreadsTheAzimuthAndKeepsTheRest) {
  CameraParams start;
  start.azimuth = 30;
  start.elevation = 20;
  start.zoom = 2;
  const CameraParams v = orbitView(start, 360, 3, 12);
  EXPECT_EQ(v.azimuth, 30 + 360.0 * 3 / 12);
  EXPECT_EQ(v.elevation, 20);
  EXPECT_EQ(v.zoom, 2);
  // count 1: `degrees` per view, the same double as start + i * degrees.
  for (int i = 0; i < 50; ++i) EXPECT_EQ(orbitView(start, 0.1, i, 1).azimuth, 30 + i * 0.1);
  EXPECT_EQ(orbitView(start, 360, 0, 36), start);
}
