// Pinhole camera matrices and the named views, framed from the head.
#include "palpebra/render/camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace palpebra::render {

Eigen::Matrix4f Camera::view() const {
  const Vec3 f = (target - position).normalized();
  const Vec3 s = f.cross(up).normalized();
  const Vec3 u = s.cross(f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m(0, 3) = -s.dot(position);
  m(1, 3) = -u.dot(position);
  m(2, 3) = f.dot(position);
  return m;
}

Eigen::Matrix4f Camera::projection(float aspect) const {
  const float t = 1.0f / std::tan(float(deg_to_rad(fov_y_deg)) * 0.5f);
  Eigen::Matrix4f m = Eigen::Matrix4f::Zero();
  m(0, 0) = t / aspect;
  m(1, 1) = t;
  m(2, 2) = (far_mm + near_mm) / (near_mm - far_mm);
  m(2, 3) = 2 * far_mm * near_mm / (near_mm - far_mm);
  m(3, 2) = -1;
  return m;
}

std::vector<std::string> camera_names() { return {"face", "eyes", "left-eye", "right-eye", "three-quarter"}; }

Camera orbit_camera(const Vec3& target, float yaw_deg, float pitch_deg, float distance_mm, float fov_y_deg) {
  const float y = float(deg_to_rad(yaw_deg)), p = float(deg_to_rad(pitch_deg));
  Camera c;
  c.target = target;
  c.position = target + distance_mm * Vec3(std::sin(y) * std::cos(p), std::sin(p), std::cos(y) * std::cos(p));
  c.up = Vec3::UnitY();
  c.fov_y_deg = fov_y_deg;
  c.near_mm = std::max(1.0f, distance_mm * 0.05f);
  c.far_mm = distance_mm * 10 + 1000;
  return c;
}

Result<Camera> named_camera(std::string_view name, const Mesh& mesh, const HeadRig& rig, float aspect) {
  if (!(aspect > 0)) return Error{"camera: aspect must be positive"};
  const Vec3 left = rig.eyes[0].eyeball.centre, right = rig.eyes[1].eyeball.centre;
  const Vec3 mid = 0.5f * (left + right);
  float ipd = (left - right).norm();
  if (!(ipd > 1)) ipd = 63;  // a rig without two eyes: frame as for an average adult
  Vec3 forward = (rig.eyes[0].eyeball.primary_direction + rig.eyes[1].eyeball.primary_direction);
  forward = forward.norm() > 1e-3f ? forward.normalized() : Vec3::UnitZ();
  // The head's bounding box limits how far the face extends (scans may be cut).
  Vec3 lo = Vec3::Constant(std::numeric_limits<float>::max()), hi = -lo;
  for (const Vec3& p : mesh.positions) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
  if (mesh.positions.empty()) { lo = mid - Vec3::Constant(100); hi = mid + Vec3::Constant(100); }
  const float front = std::max(hi.z(), mid.z() + 20);  // nose tip side

  // Region to frame (width, height in mm) centred at `centre`, seen along -view_dir.
  Vec3 centre = mid;
  float w = 0, h = 0, fov = 22;
  float yaw = 0, pitch = 0;
  const float apex = mid.z() + rig.eyes[0].eyeball.apex_distance_mm();
  if (name == "face" || name == "three-quarter") {
    // Hairline to chin is about 3 IPD; the eyes sit a little above the middle.
    const float top = std::min(hi.y(), mid.y() + 1.25f * ipd);
    const float bottom = std::max(lo.y(), mid.y() - 1.95f * ipd);
    h = top - bottom;
    w = std::min(hi.x() - lo.x(), 2.5f * ipd);
    centre = Vec3(mid.x(), 0.5f * (top + bottom), apex);
    fov = 22;
    if (name == "three-quarter") { yaw = 35; pitch = 6; }
  } else if (name == "eyes") {
    w = 1.75f * ipd;
    h = 0.55f * ipd;
    centre = Vec3(mid.x(), mid.y() + 0.05f * ipd, apex);
    fov = 18;
  } else if (name == "left-eye" || name == "right-eye") {
    const int e = name == "left-eye" ? 0 : 1;
    const Vec3 eye = rig.eyes[e].eyeball.centre;
    w = 0.8f * ipd;
    h = 0.5f * ipd;
    centre = Vec3(eye.x(), eye.y() + 0.03f * ipd, eye.z() + rig.eyes[e].eyeball.apex_distance_mm());
    fov = 18;
  } else {
    std::string known;
    for (const std::string& n : camera_names()) known += (known.empty() ? "" : ", ") + n;
    return Error{"unknown camera '" + std::string(name) + "': expected one of " + known};
  }
  const float half = float(deg_to_rad(fov)) * 0.5f;
  const float distance = std::max(0.5f * h / std::tan(half), 0.5f * w / (std::tan(half) * aspect)) * 1.08f;
  // Orbit about the framed centre in the head's frame (forward = +Z for most heads).
  const float yr = float(deg_to_rad(yaw)), pr = float(deg_to_rad(pitch));
  const Vec3 side = Vec3::UnitY().cross(forward).normalized();  // +X for a +Z-facing head
  const Vec3 dir = (std::cos(pr) * (std::cos(yr) * forward + std::sin(yr) * side) + std::sin(pr) * Vec3::UnitY()).normalized();
  Camera c;
  c.target = centre;
  c.position = centre + distance * dir;
  c.up = Vec3::UnitY();
  c.fov_y_deg = fov;
  const float depth = std::max(front - lo.z(), 50.f);
  c.near_mm = std::max(1.0f, distance - depth * 2);
  c.near_mm = std::min(c.near_mm, distance * 0.5f);
  c.far_mm = distance + 2 * depth + 100;
  return c;
}

}  // namespace palpebra::render
