// Patient orientation in the viewer (view/orientation.h): the front view from a placement,
// the mirror of a left-handed grid, the axis labels, and a NIfTI head with a known sform
// opening upright with its left on the image's right.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "io/volume_writers.h"
#include "tests/viewer_run.h"
#include "view/orientation.h"
#include "view/tracker.h"

namespace tcvol {
namespace {

void expectNear(const glm::dvec3& a, const glm::dvec3& b) {
  EXPECT_NEAR(glm::length(a - b), 0, 1e-9) << a.x << " " << a.y << " " << a.z;
}

TEST(Orientation, RasIdentityFacesTheViewerUpright) {
  Placement p;
  p.space = PatientSpace::RAS;
  const PatientAxes axes = patientAxes(p);
  ASSERT_TRUE(axes.known);
  const glm::dmat3 c = frontViewBasis(axes);
  expectNear(c[0], {-1, 0, 0});  // image right: the patient's left (-x in RAS)
  expectNear(c[1], {0, 0, 1});   // image up: superior
  expectNear(c[2], {0, 1, 0});   // toward the eye: anterior
  // The camera parameters give that basis back, and an azimuth turns about superior.
  const CameraParams cam = anatomicalCamera(CameraParams{}, axes);
  const glm::dmat3 back = cameraBasis(cam);
  for (int i = 0; i < 3; ++i) expectNear(back[i], c[i]);
  CameraParams turned;
  turned.azimuth = 90;
  expectNear(cameraBasis(anatomicalCamera(turned, axes))[1], {0, 0, 1});
}

TEST(Orientation, LpsAndNoneAndLabels) {
  Placement p;
  p.space = PatientSpace::LPS;
  const PatientAxes lps = patientAxes(p);
  expectNear(lps.left, {1, 0, 0});
  expectNear(lps.posterior, {0, 1, 0});
  EXPECT_FALSE(patientAxes(Placement{}).known);
  const CameraParams user{30, 10, 0, 2, 5, 6};
  EXPECT_EQ(anatomicalCamera(user, patientAxes(Placement{})), user);
  // In the front view L is to the right, S up, A toward the viewer.
  for (const AxisLabel& l : axisLabels(lps, frontViewBasis(lps))) {
    if (l.letter == 'L') EXPECT_NEAR(l.x, 1, 1e-9);
    if (l.letter == 'S') EXPECT_NEAR(l.y, -1, 1e-9);
    if (l.letter == 'A') EXPECT_TRUE(l.towardViewer);
    if (l.letter == 'P') EXPECT_FALSE(l.towardViewer);
  }
  EXPECT_EQ(niceLength(37), 50);
  EXPECT_EQ(niceLength(140), 100);
  EXPECT_EQ(niceLength(0.3), 0.2);
}

TEST(Orientation, ALeftHandedGridIsMirroredToTheSameAnatomy) {
  Volume v(VoxelType::U8, {3, 2, 1}, {2, 1, 1});
  for (std::size_t i = 0; i < v.voxelCount(); ++i) v.setRaw(i, static_cast<double>(i));
  Placement p;
  p.space = PatientSpace::RAS;
  p.direction = glm::dmat3(glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1));  // det -1
  p.origin = {10, 0, 0};
  v.setPlacement(p);
  const glm::dvec3 before = p.origin + p.direction * glm::dvec3(2 * 2, 1, 0);  // voxel (2, 1, 0)
  ASSERT_TRUE(mirrorToRightHanded(v));
  EXPECT_GT(glm::determinant(v.placement().direction), 0);
  // Voxel (2, 1, 0) is now voxel (0, 1, 0), at the same patient position.
  EXPECT_EQ(v.raw(v.index(0, 1, 0)), 5.0);
  const Placement& q = v.placement();
  expectNear(q.origin + q.direction * glm::dvec3(0, 1, 0), before);
  EXPECT_FALSE(mirrorToRightHanded(v));
}

#ifdef TCVOL_HAVE_UI

// Brightness of the part [fx0, fx1) x [fy0, fy1) of an image (fractions).
double brightness(const Image& img, double fx0, double fx1, double fy0, double fy1) {
  double s = 0;
  for (int y = static_cast<int>(fy0 * img.height); y < static_cast<int>(fy1 * img.height); ++y)
    for (int x = static_cast<int>(fx0 * img.width); x < static_cast<int>(fx1 * img.width); ++x) s += img.pixel(x, y)[0];
  return s;
}

// A "head" stored with its superior axis along i and its left along j (a left-handed sform,
// as many scanners write): a marker at the top of the head and one on its left side.
TEST(Orientation, ANiftiHeadWithAKnownSformOpensUpright) {
  Volume v(VoxelType::U8, {32, 32, 32});
  auto blob = [&](int i0, int j0, int k0) {
    for (int k = k0; k < k0 + 5; ++k)
      for (int j = j0; j < j0 + 5; ++j)
        for (int i = i0; i < i0 + 5; ++i) v.setRaw(v.index(i, j, k), 255);
  };
  blob(26, 14, 14);  // superior (high i)
  blob(14, 26, 14);  // the patient's left (high j)
  v.updateStatistics();
  Placement p;
  p.space = PatientSpace::RAS;
  // i -> superior (0, 0, 1), j -> left (-1, 0, 0), k -> anterior (0, 1, 0).
  p.direction = glm::dmat3(glm::dvec3(0, 0, 1), glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0));
  v.setPlacement(p);
  const std::filesystem::path file = test::outputDir() / "head-sform.nii.gz";
  writeNifti(v, file.string());
  const test::ViewRun r = test::runView("view-head-upright", "2 key o\n", "'" + file.string() + "' --frames 5 --tf grey-ramp", "600x400");
  ASSERT_EQ(r.rc, 0) << r.log;
  EXPECT_EQ(r.state["patient_space"], "RAS");
  const Image img = test::crop(r.shot, r.state["widgets"]["image"]);
  const double top = brightness(img, 0.35, 0.65, 0, 0.4), bottom = brightness(img, 0.35, 0.65, 0.6, 1);
  const double right = brightness(img, 0.6, 1, 0.35, 0.65), left = brightness(img, 0, 0.4, 0.35, 0.65);
  EXPECT_GT(top, 10 * (bottom + 1)) << "the superior marker is not at the top";
  EXPECT_GT(right, 10 * (left + 1)) << "the patient's left is not on the image's right";
}

#endif

}  // namespace
}  // namespace tcvol
