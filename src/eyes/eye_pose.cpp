// Rigid eyeball rotation by Listing's law.
#include "palpebra/eyes/eye_pose.hpp"

#include "palpebra/eyes/listing.hpp"

namespace palpebra {

EyeTurn eye_turn(const Eyeball& eye, const EyeAngles& angles) {
  EyeTurn t;
  t.gaze = eye_gaze_direction(eye, angles);
  t.rotation = listing_rotation(eye.primary_direction.normalized(), t.gaze);
  return t;
}

Quat eye_rotation(const Eyeball& eye, const EyeAngles& angles) { return eye_turn(eye, angles).rotation; }

namespace {
// p' = c + R·(p − c) for n consecutive points (and n' = R·n without the
// centre): plain arrays, so the loop vectorises.
void rotate_run(const Eigen::Matrix3f& R, const Vec3& c, const float* src, float* dst, size_t n,
                bool about_centre) {
  const float cx = about_centre ? c.x() : 0.f, cy = about_centre ? c.y() : 0.f, cz = about_centre ? c.z() : 0.f;
  const float r00 = R(0, 0), r01 = R(0, 1), r02 = R(0, 2), r10 = R(1, 0), r11 = R(1, 1), r12 = R(1, 2), r20 = R(2, 0),
              r21 = R(2, 1), r22 = R(2, 2);
  for (size_t j = 0; j < n; ++j) {
    const float x = src[3 * j] - cx, y = src[3 * j + 1] - cy, z = src[3 * j + 2] - cz;
    dst[3 * j] = cx + (r00 * x + r01 * y + r02 * z);
    dst[3 * j + 1] = cy + (r10 * x + r11 * y + r12 * z);
    dst[3 * j + 2] = cz + (r20 * x + r21 * y + r22 * z);
  }
}
}  // namespace

void pose_eyeballs(const Mesh& rest, const std::array<Eyeball, 2>& eyes, const Gaze& gaze, Mesh& out) {
  pose_eyeballs(rest, eyes, {eye_turn(eyes[0], gaze.eye[0]), eye_turn(eyes[1], gaze.eye[1])}, out);
}

void pose_eyeballs(const Mesh& rest, const std::array<Eyeball, 2>& eyes, const std::array<EyeTurn, 2>& turns,
                   Mesh& out) {
  const bool normals = rest.normals.size() == rest.positions.size() && out.normals.size() == out.positions.size();
  for (int i = 0; i < 2; ++i) {
    const Eyeball& e = eyes[i];
    const Eigen::Matrix3f R = turns[size_t(i)].rotation.toRotationMatrix();
    // A globe's vertices are usually stored together: rotate each run of
    // consecutive indices in one loop.
    const std::vector<uint32_t>& vs = e.vertices;
    for (size_t k = 0; k < vs.size();) {
      size_t len = 1;
      while (k + len < vs.size() && vs[k + len] == vs[k] + len) ++len;
      const uint32_t v = vs[k];
      rotate_run(R, e.centre, rest.positions[v].data(), out.positions[v].data(), len, true);
      if (normals) rotate_run(R, e.centre, rest.normals[v].data(), out.normals[v].data(), len, false);
      k += len;
    }
  }
}

}  // namespace palpebra
