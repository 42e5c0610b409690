// The tracker pose -> camera mapping (view/tracker.h) against the camera of docs/rendering-model.md section 4.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "view/tracker.h"

namespace tcvol {
namespace {

void expectNear(const glm::dvec3& a, const glm::dvec3& b, double tol = 1e-9) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(Tracker, CameraBasisIsTheContractCamera) {
  for (double az : {0.0, 37.0, -120.0})
    for (double el : {0.0, 25.0, -80.0})
      for (double roll : {0.0, 15.0, -170.0}) {
        CameraParams p;
        p.azimuth = az;
        p.elevation = el;
        p.roll = roll;
        const Camera cam = Camera::make(p, glm::dvec3(10, 10, 10), 64, 64);
        const glm::dmat3 c = cameraBasis(p);
        expectNear(c[0], cam.u);
        expectNear(c[1], cam.v);
        expectNear(c[2], cam.d);
      }
}

TEST(Tracker, AnglesRoundTrip) {
  for (double a : {0.0, 30.0, -150.0})
    for (double b : {0.0, 45.0, -89.0})
      for (double c : {0.0, 60.0, 179.0}) {
        double a2, b2, c2;
        anglesYXZ(rotationYXZ(a, b, c), a2, b2, c2);
        EXPECT_NEAR(a2, a, 1e-7);
        EXPECT_NEAR(b2, b, 1e-7);
        EXPECT_NEAR(c2, c, 1e-7);
      }
  // Gimbal lock: the matrix, not the angles, comes back.
  double a2, b2, c2;
  const glm::dmat3 m = rotationYXZ(40, 90, 10);
  anglesYXZ(m, a2, b2, c2, 10);
  EXPECT_NEAR(b2, 90, 1e-6);
  const glm::dmat3 back = rotationYXZ(a2, b2, c2);
  for (int i = 0; i < 3; ++i) expectNear(back[i], m[i], 1e-6);
}

TEST(Tracker, IdentityPoseKeepsTheCamera) {
  CameraParams base;
  base.azimuth = 20;
  base.elevation = 10;
  base.roll = 5;
  base.zoom = 1.5;
  base.panX = 3;
  const CameraParams q = applyTracker(base, TrackerPose{}, 200, 100);
  EXPECT_NEAR(q.azimuth, 20, 1e-9);
  EXPECT_NEAR(q.elevation, 10, 1e-9);
  EXPECT_NEAR(q.roll, 5, 1e-9);
  EXPECT_DOUBLE_EQ(q.zoom, 1.5);
  EXPECT_DOUBLE_EQ(q.panX, 3);
}

TEST(Tracker, PositionPansAndZooms) {
  TrackerPose pose;
  pose.x = 0.5;   // right: the image moves right by a quarter of the width
  pose.y = 0.5;   // up: the image moves up (panY is "down")
  pose.z = 0.5;   // toward the viewer: twice the zoom
  const CameraParams q = applyTracker(CameraParams{}, pose, 200, 100);
  EXPECT_DOUBLE_EQ(q.panX, 50);
  EXPECT_DOUBLE_EQ(q.panY, -25);
  EXPECT_DOUBLE_EQ(q.zoom, 2);
}

TEST(Tracker, YawAloneIsMinusAzimuth) {
  TrackerPose pose;
  pose.yaw = 30;
  const CameraParams q = applyTracker(CameraParams{}, pose, 100, 100);
  EXPECT_NEAR(q.azimuth, -30, 1e-9);
  EXPECT_NEAR(q.elevation, 0, 1e-9);
  EXPECT_NEAR(q.roll, 0, 1e-9);
}

// The volume turns by R in camera coordinates: a world point's camera coordinates
// (u'.p, v'.p, d.p) are R times those under the base camera.
TEST(Tracker, PoseTurnsTheVolumeInCameraCoordinates) {
  CameraParams base;
  base.azimuth = 35;
  base.elevation = -20;
  base.roll = 12;
  TrackerPose pose;
  pose.yaw = 25;
  pose.pitch = -40;
  pose.roll = 70;
  const glm::dmat3 r = rotationYXZ(pose.yaw, pose.pitch, pose.roll);
  const Camera c0 = Camera::make(base, glm::dvec3(1), 64, 64);
  const Camera c1 = Camera::make(applyTracker(base, pose, 64, 64), glm::dvec3(1), 64, 64);
  for (const glm::dvec3 p : {glm::dvec3(1, 0, 0), glm::dvec3(0.3, -2, 0.7), glm::dvec3(-1, 1, 1)}) {
    const glm::dvec3 before(glm::dot(c0.u, p), glm::dot(c0.v, p), glm::dot(c0.d, p));
    const glm::dvec3 after(glm::dot(c1.u, p), glm::dot(c1.v, p), glm::dot(c1.d, p));
    expectNear(after, r * before, 1e-9);
  }
}

TEST(Tracker, ArcballFollowsTheDrag) {
  // Dragging right turns the front of the ball (+z toward the viewer) toward +x.
  const glm::dmat3 q = arcball({0, 0}, {0.5, 0});
  const glm::dvec3 front = q * glm::dvec3(0, 0, 1);
  EXPECT_GT(front.x, 0.4);
  EXPECT_NEAR(front.y, 0, 1e-12);
  // It maps the start point on the ball onto the end point.
  const glm::dvec3 a(0.3, 0.2, std::sqrt(1 - 0.13)), b(-0.1, 0.5, std::sqrt(1 - 0.26));
  expectNear(arcball({0.3, 0.2}, {-0.1, 0.5}) * a, b, 1e-12);
  // No motion, no turn; a rotation stays orthonormal.
  const glm::dmat3 id = arcball({0.2, 0.2}, {0.2, 0.2});
  for (int i = 0; i < 3; ++i) expectNear(id[i], glm::dmat3(1.0)[i]);
  EXPECT_NEAR(glm::determinant(q), 1, 1e-12);
}

TEST(Tracker, RotatePoseComposesInCameraSpace) {
  TrackerPose pose;
  pose.yaw = 10;
  const glm::dmat3 delta = rotationYXZ(0, 20, 0);
  const TrackerPose q = rotatePose(pose, delta);
  const glm::dmat3 expect = delta * rotationYXZ(10, 0, 0), got = rotationYXZ(q.yaw, q.pitch, q.roll);
  for (int i = 0; i < 3; ++i) expectNear(got[i], expect[i], 1e-9);
}

TEST(Tracker, SanitizedPoseIsAlwaysFinite) {
  const double nan = std::nan(""), inf = HUGE_VAL;
  const TrackerPose p = sanitized(TrackerPose{nan, 5, -inf, nan, 1e300, -7});
  EXPECT_EQ(p.x, 0);
  EXPECT_EQ(p.y, 1);
  EXPECT_EQ(p.z, 0);
  EXPECT_EQ(p.yaw, 0);
  EXPECT_EQ(p.pitch, kMaxCameraValue);
  EXPECT_EQ(p.roll, -7);
  const CameraParams c = applyTracker(CameraParams{}, p, 320, 240);
  for (double v : {c.azimuth, c.elevation, c.roll, c.zoom, c.panX, c.panY}) EXPECT_TRUE(std::isfinite(v));
}

}  // namespace
}  // namespace tcvol
