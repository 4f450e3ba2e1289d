// palpebra/render/camera.hpp: a pinhole camera in the head frame, and the named views.
//
// Named cameras are framed from the head itself (the eye centres from the rig,
// the mesh's bounding box), so they suit any head and any image aspect:
//   face           the whole face from the front
//   eyes           both eyes, close up, from the front
//   left-eye       the head's left eye (+X) close up
//   right-eye      the head's right eye (-X) close up
//   three-quarter  the face from 35° toward the head's left, slightly above
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "palpebra/error.hpp"
#include "palpebra/geometry/mesh.hpp"
#include "palpebra/head/head_rig.hpp"

namespace palpebra::render {

struct Camera {
  Vec3 position{0, 0, 500};  // mm, head frame
  Vec3 target{0, 0, 0};      // mm, the point at the image centre
  Vec3 up{0, 1, 0};
  float fov_y_deg = 25;      // vertical field of view
  float near_mm = 10;
  float far_mm = 3000;

  Eigen::Matrix4f view() const;
  // OpenGL clip-space projection for width/height `aspect`.
  Eigen::Matrix4f projection(float aspect) const;
};

// "face, eyes, left-eye, right-eye, three-quarter"
std::vector<std::string> camera_names();
// The named camera for `head`, framed for an image of width/height `aspect`.
// Unknown names give an Error listing the known ones.
Result<Camera> named_camera(std::string_view name, const Mesh& mesh, const HeadRig& rig, float aspect);

// Orbit parameters (the viewer's mouse camera): yaw/pitch in degrees about
// `target`, at `distance_mm`, yaw + toward the head's left, pitch + from above.
Camera orbit_camera(const Vec3& target, float yaw_deg, float pitch_deg, float distance_mm, float fov_y_deg = 25);

}  // namespace palpebra::render
