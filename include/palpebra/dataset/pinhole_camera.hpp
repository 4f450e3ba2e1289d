// palpebra/dataset/pinhole_camera.hpp: the recorded camera of a dataset sample.
//
// Frames and conventions (docs/dataset.md):
//   head frame    mm, +Y up, the face looks along +Z, +X the head's own left
//   camera frame  OpenCV: x right, y down, z forward (along the line of sight), mm
//   pixels        origin at the top-left corner of the top-left pixel, x right,
//                 y down; the centre of pixel (i, j) is (i + 0.5, j + 0.5)
//   x_cam = R x_head + t                 (extrinsics: the head's pose in the camera)
//   u = fx x_cam/z_cam + cx,  v = fy y_cam/z_cam + cy   (intrinsics, no distortion)
// This is the same pinhole the renderer draws with: a vertical field of view
// fov_y over the image height, square pixels, the principal point at the image
// centre (fy = (H / 2) / tan(fov_y / 2), fx = fy, cx = W / 2, cy = H / 2).
#pragma once

#include <Eigen/Core>

#include "palpebra/dataset/sample_variation.hpp"
#include "palpebra/geometry/vec.hpp"

namespace palpebra::dataset {

// Where a camera is and where it looks, in the head frame (mm, degrees).
struct CameraPose {
  Vec3d position = Vec3d(0, 0, 500);
  Vec3d target = Vec3d::Zero();  // at the image centre
  Vec3d up = Vec3d::UnitY();     // the image's up, projected
  double fov_y_deg = 25;
};

struct PinholeCamera {
  int width = 0, height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;              // pixels
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();   // head -> camera rotation
  Vec3d t = Vec3d::Zero();                            // mm
  Vec3d position = Vec3d::Zero();                     // the camera centre in the head frame, mm

  static PinholeCamera from_pose(const CameraPose& pose, int width, int height);
  Vec3d to_camera(const Vec3d& head_mm) const { return R * head_mm + t; }
  Eigen::Vector2d project(const Vec3d& head_mm) const;
  bool in_image(const Eigen::Vector2d& px) const { return px.x() >= 0 && px.y() >= 0 && px.x() < width && px.y() < height; }
};

// The named camera's pose moved by a sample's camera variation: orbited about
// its target by yaw (about the pose's up) and pitch (about its right), the
// distance scaled, rolled about the new line of sight, the field of view scaled
// and the aim point offset.
CameraPose varied_camera(const CameraPose& base, const CameraVariation& v);

// R as an axis-angle (Rodrigues) vector, radians, as OpenCV's rvec.
Vec3d rodrigues(const Eigen::Matrix3d& R);

}  // namespace palpebra::dataset
