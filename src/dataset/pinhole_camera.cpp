// The recorded pinhole camera (pinhole_camera.hpp).
#include "palpebra/dataset/pinhole_camera.hpp"

#include <cmath>

#include <Eigen/Geometry>

namespace palpebra::dataset {

PinholeCamera PinholeCamera::from_pose(const CameraPose& pose, int width, int height) {
  PinholeCamera c;
  c.width = width;
  c.height = height;
  // The renderer's view: forward f, right s = f x up, image up u = s x f; in
  // OpenCV's frame the rows are x = s, y = -u (down), z = f.
  const Vec3d f = (pose.target - pose.position).normalized();
  const Vec3d s = f.cross(pose.up).normalized();
  const Vec3d u = s.cross(f);
  c.R.row(0) = s.transpose();
  c.R.row(1) = -u.transpose();
  c.R.row(2) = f.transpose();
  c.t = -(c.R * pose.position);
  c.position = pose.position;
  c.fy = 0.5 * height / std::tan(0.5 * deg_to_rad(pose.fov_y_deg));
  c.fx = c.fy;
  c.cx = 0.5 * width;
  c.cy = 0.5 * height;
  return c;
}

Eigen::Vector2d PinholeCamera::project(const Vec3d& head_mm) const {
  const Vec3d p = to_camera(head_mm);
  return {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy};
}

CameraPose varied_camera(const CameraPose& base, const CameraVariation& v) {
  const Vec3d offset = base.position - base.target;
  const Vec3d forward = -offset.normalized();
  const Vec3d right = forward.cross(base.up).normalized();
  const Vec3d up = right.cross(forward);
  const Eigen::AngleAxisd yaw(deg_to_rad(v.yaw_deg), up), pitch(deg_to_rad(v.pitch_deg), -right);
  const Eigen::Matrix3d orbit = (yaw * pitch).toRotationMatrix();
  CameraPose out;
  out.target = base.target + v.target_offset_mm;
  out.position = out.target + v.distance_factor * (orbit * offset);
  const Vec3d line = (out.target - out.position).normalized();
  out.up = Eigen::AngleAxisd(deg_to_rad(v.roll_deg), line) * (orbit * up);
  out.fov_y_deg = base.fov_y_deg * v.fov_factor;
  return out;
}

Vec3d rodrigues(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

}  // namespace palpebra::dataset
