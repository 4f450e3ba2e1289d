// The iris's axis and pupil aperture from its front surface (see
// palpebra/auto_rig/iris_aperture.hpp).
#include "palpebra/auto_rig/iris_aperture.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace palpebra {

IrisAperture measure_iris_aperture(const Mesh& mesh, const Eyeball& eye) {
  IrisAperture out;
  std::vector<char> in_eye(mesh.positions.size(), 0);
  for (uint32_t v : eye.vertices)
    if (v < in_eye.size()) in_eye[v] = 1;
  std::vector<size_t> iris;
  float r_max = 0;
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const uint16_t p = mesh.part_of(f);
    if (p >= mesh.parts.size() || mesh.parts[p].kind != PartKind::iris) continue;
    const Triangle& t = mesh.triangles[f];
    if (t[0] >= in_eye.size() || t[1] >= in_eye.size() || t[2] >= in_eye.size()) continue;
    if (!in_eye[t[0]] || !in_eye[t[1]] || !in_eye[t[2]]) continue;
    iris.push_back(f);
    for (uint32_t v : t) r_max = std::max(r_max, (mesh.positions[v] - eye.centre).norm());
  }
  // Only an iris that is a whole inner globe: it wraps around the centre (the
  // mean unit direction to its vertices is short, as for a shell in
  // eyeball_detection.hpp). A disc or cone iris has its centroid on its axis.
  {
    Vec3 wrap = Vec3::Zero();
    size_t n = 0;
    for (size_t f : iris)
      for (uint32_t v : mesh.triangles[f]) {
        const Vec3 q = mesh.positions[v] - eye.centre;
        if (q.norm() > 0) wrap += q.normalized(), ++n;
      }
    if (n == 0 || wrap.norm() >= 0.5f * float(n)) return out;
  }
  // The front: outward-facing triangles within 1 mm of the outermost iris vertex.
  Vec3 sum = Vec3::Zero();
  std::vector<uint32_t> front;
  for (size_t f : iris) {
    const Triangle& t = mesh.triangles[f];
    const Vec3 a = mesh.positions[t[0]] - eye.centre, b = mesh.positions[t[1]] - eye.centre,
               c = mesh.positions[t[2]] - eye.centre;
    const Vec3 m = (a + b + c) / 3.f;
    const Vec3 n = (b - a).cross(c - a);  // length: twice the area
    if (m.norm() < r_max - 1.f || n.dot(m) <= 0) continue;
    sum += 0.5f * n.norm() * m.normalized();
    front.insert(front.end(), t.begin(), t.end());
  }
  if (front.empty() || sum.norm() < 1e-6f) return out;
  out.found = true;
  out.axis = sum.normalized();
  // Inner and outer edges about the axis, per sector; where the front has an
  // aperture, the axis is moved to its centre (the mean of the sectors'
  // innermost vertices) and the edges measured again.
  constexpr int kSectors = 24;
  for (int pass = 0; pass < 4; ++pass) {
    Vec3 x = eye.up.cross(out.axis);
    if (x.norm() < 1e-4f) x = Vec3::UnitX().cross(out.axis);
    x.normalize();
    const Vec3 y = out.axis.cross(x);
    std::array<float, kSectors> inner;
    std::array<Vec3, kSectors> inner_at;
    inner.fill(-1.f);
    out.front_radius_mm = 0;
    for (uint32_t v : front) {
      const Vec3 q = mesh.positions[v] - eye.centre;
      const Vec3 perp = q - q.dot(out.axis) * out.axis;
      const float rho = perp.norm();
      out.front_radius_mm = std::max(out.front_radius_mm, rho);
      const double phi = std::atan2(double(perp.dot(y)), double(perp.dot(x)));
      const int s = std::clamp(int((phi + kPi) / (2 * kPi) * kSectors), 0, kSectors - 1);
      if (inner[size_t(s)] < 0 || rho < inner[size_t(s)]) inner[size_t(s)] = rho, inner_at[size_t(s)] = q;
    }
    std::vector<float> seen;
    for (int s = 0; s < kSectors; ++s)
      if (inner[size_t(s)] >= 0) seen.push_back(inner[size_t(s)]);
    std::nth_element(seen.begin(), seen.begin() + seen.size() / 2, seen.end());
    const float pupil = seen[seen.size() / 2];
    out.pupil_radius_mm = pupil > 0.3f ? pupil : 0.f;
    // The rim: sectors whose innermost vertex is on the edge (a sector the
    // edge's vertices miss holds a vertex further out).
    Vec3 edge = Vec3::Zero();
    float along = 0;
    int rim = 0;
    for (int s = 0; s < kSectors; ++s)
      if (inner[size_t(s)] >= 0 && inner[size_t(s)] <= 1.5f * pupil) {
        edge += inner_at[size_t(s)];
        along += inner_at[size_t(s)].dot(out.axis);
        ++rim;
      }
    out.pupil_depth_mm = along / float(std::max(rim, 1));
    if (out.pupil_radius_mm <= 0 || 4 * rim < 3 * kSectors || pass == 3) break;
    out.axis = (edge / float(rim)).normalized();
  }
  return out;
}

}  // namespace palpebra
