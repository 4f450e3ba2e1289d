// The recorded camera (palpebra/dataset/pinhole_camera.hpp) is the renderer's
// pinhole in OpenCV's convention, and the varied camera keeps its aim.
#include <gtest/gtest.h>

#include "palpebra/dataset/pinhole_camera.hpp"
#include "palpebra/render/camera.hpp"

namespace palpebra::dataset {
namespace {

// Equation: the renderer maps a point through projection * view to NDC, then to
// window pixels (x = (ndc_x + 1) W / 2 from the left, y = (1 - ndc_y) H / 2 from
// the top, the image's rows running top to bottom); the recorded K [R | t] must
// land on the same pixel, and the camera frame must be x right, y down, z forward.
TEST(PinholeCamera, ProjectsAsTheRendererDoes) {
  render::Camera c;
  c.position = Vec3(40, 25, 300);
  c.target = Vec3(30, 2, 10);
  c.up = Vec3(0.1f, 1, 0).normalized();
  c.fov_y_deg = 17;
  const int W = 160, H = 96;
  const PinholeCamera p = PinholeCamera::from_pose(
      {c.position.cast<double>(), c.target.cast<double>(), c.up.cast<double>(), c.fov_y_deg}, W, H);
  const Eigen::Matrix4f m = c.projection(float(W) / H) * c.view();
  for (const Vec3& x : {Vec3(30, 2, 10), Vec3(45, 10, 20), Vec3(10, -8, 0), Vec3(33, 4, 14)}) {
    const Eigen::Vector4f clip = m * Eigen::Vector4f(x.x(), x.y(), x.z(), 1);
    const double u = (clip.x() / clip.w() + 1) * 0.5 * W, v = (1 - clip.y() / clip.w()) * 0.5 * H;
    const Eigen::Vector2d px = p.project(x.cast<double>());
    EXPECT_NEAR(px.x(), u, 2e-3);
    EXPECT_NEAR(px.y(), v, 2e-3);
  }
  // The target is at the image centre, in front of the camera (z > 0).
  const Vec3d t = p.to_camera(c.target.cast<double>());
  EXPECT_NEAR(t.x(), 0, 1e-9);
  EXPECT_NEAR(t.y(), 0, 1e-9);
  EXPECT_GT(t.z(), 0);
  // Up in the head frame is up in the image: smaller v.
  EXPECT_LT(p.project(c.target.cast<double>() + Vec3d(0, 5, 0)).y(), 0.5 * H);
  // R is a rotation.
  EXPECT_NEAR((p.R * p.R.transpose() - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
  EXPECT_NEAR(p.R.determinant(), 1, 1e-12);
}

// Contract: the orbit keeps the distance (times its factor), aims at the offset
// target, turns the line of sight by the yaw and pitch, and rolls the up vector
// by the roll about the line of sight.
TEST(PinholeCamera, VariedCameraOrbitsAboutTheTarget) {
  const CameraPose base{Vec3d(0, 0, 400), Vec3d(0, 0, 0), Vec3d::UnitY(), 20};
  CameraVariation v;
  v.yaw_deg = 15;
  v.pitch_deg = -10;
  v.roll_deg = 8;
  v.distance_factor = 1.1;
  v.fov_factor = 0.9;
  v.target_offset_mm = Vec3d(1, -2, 0.5);
  const CameraPose out = varied_camera(base, v);
  EXPECT_NEAR((out.position - out.target).norm(), 440, 1e-9);
  EXPECT_EQ(out.target, v.target_offset_mm);
  EXPECT_NEAR(out.fov_y_deg, 18, 1e-12);
  const Vec3d d0 = (base.position - base.target).normalized(), d1 = (out.position - out.target).normalized();
  EXPECT_NEAR(rad_to_deg(std::acos(d0.dot(d1))), std::hypot(15.0, 10.0), 0.6);  // small-angle composition
  EXPECT_GT(d1.x(), 0);  // yaw + : toward +X (the head's left, seen from the front)
  EXPECT_LT(d1.y(), 0);  // pitch - : from below
  const double roll = rad_to_deg(std::asin(std::abs(out.up.dot((d1.cross(Vec3d::UnitY())).normalized()))));
  EXPECT_NEAR(roll, 8, 1.5);
}

}  // namespace
}  // namespace palpebra::dataset
