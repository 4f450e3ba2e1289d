// Each eye's shading constants (eye_shading.hpp).
#include "eye_shading.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "palpebra/auto_rig/iris_aperture.hpp"

namespace palpebra::render {
namespace {

// From the rig alone: the eye at rest, the limbus half the corneal diameter.
EyeShade rig_eye_shade(const Eyeball& b) {
  EyeShade s;
  s.centre = b.centre;
  s.radius = b.radius_mm;
  s.axis = b.optical_axis.normalized();
  s.up = b.up.normalized();
  s.limbus_radius = 0.5f * b.cornea_diameter_mm;
  s.iris_radius = s.limbus_radius;
  s.pupil_radius = 0.3f * s.limbus_radius;
  return s;
}

// The vertices of `kind` nearer eye `eye`'s centre than the other's.
std::vector<uint32_t> eye_vertices(const Mesh& mesh, PartKind kind, const Vec3& centre, const Vec3& other) {
  std::vector<uint32_t> out;
  for (uint32_t v : mesh.vertices_of_kind(kind))
    if ((mesh.positions[v] - centre).norm() <= (mesh.positions[v] - other).norm()) out.push_back(v);
  return out;
}

// The mesh may come posed: take the eye's current axis from the centroid of
// its iris and pupil vertices, and measure the radii about that axis.
void measure_on_mesh(const Mesh& mesh, const Eyeball& eyeball, const Vec3& other_centre, EyeShading& out) {
  EyeShade& s = out.shade;
  const std::vector<uint32_t> iris = eye_vertices(mesh, PartKind::iris, s.centre, other_centre);
  const std::vector<uint32_t> pupil = eye_vertices(mesh, PartKind::pupil, s.centre, other_centre);
  Vec3 sum = Vec3::Zero();
  for (uint32_t v : iris) sum += mesh.positions[v] - s.centre;
  for (uint32_t v : pupil) sum += mesh.positions[v] - s.centre;
  const size_t count = iris.size() + pupil.size();
  // A whole-globe iris part has its centroid near the centre: its axis is that
  // of its front, measured on the mesh as given (posed or not), and its pupil
  // is the aperture in that front (iris_aperture.hpp), so the drawn pupil
  // covers the scan's own pupil hole however the eye is turned.
  // (It wraps around the centre: the mean unit direction to its vertices is
  // short, as eyeball_detection.hpp tells a whole shell.)
  Vec3 wrap = Vec3::Zero();
  for (uint32_t v : iris) wrap += (mesh.positions[v] - s.centre).normalized();
  const bool whole_globe_iris =
      !iris.empty() ? wrap.norm() < 0.5f * float(iris.size()) : !(count > 0 && sum.norm() / float(count) > 0.3f * s.radius);
  IrisAperture aperture;
  if (whole_globe_iris && !iris.empty()) aperture = measure_iris_aperture(mesh, eyeball);
  const Vec3 axis = !whole_globe_iris ? Vec3(sum.normalized()) : aperture.found ? aperture.axis : s.axis;
  if (axis != s.axis) {
    const Quat q = Quat::FromTwoVectors(s.axis, axis);
    s.axis = axis;
    s.up = (q * s.up).normalized();
  }
  auto radius = [&](const std::vector<uint32_t>& vs) {
    float r = 0;
    for (uint32_t v : vs) {
      const Vec3 rel = mesh.positions[v] - s.centre;
      if (rel.dot(s.axis) > 0) r = std::max(r, (rel - rel.dot(s.axis) * s.axis).norm());
    }
    return std::round(r * 100) / 100;  // to 0.01 mm: the same whether the mesh came posed or at rest
  };
  // An iris part wider than 0.7 globe radii is a whole textured inner globe:
  // keep the limbus from the rig for its iris.
  if (float r = radius(iris); r > 1.f && r < 0.7f * s.radius) s.iris_radius = r;
  out.plug.radius = 0;
  if (float r = radius(pupil); r > 0.3f) s.pupil_radius = r;
  else if (aperture.pupil_radius_mm > 0.3f) {
    s.pupil_radius = std::round(aperture.pupil_radius_mm * 100) / 100;
    // Just behind the hole's rim and a little wider than it: the iris's front
    // hides the plug's edge, and rays through the hole at any angle meet it.
    out.plug.radius = s.pupil_radius + 0.3f;
    out.plug.depth = std::round(aperture.pupil_depth_mm * 100) / 100 - 0.05f;
  } else s.pupil_radius = 0.29f * s.iris_radius;  // iris parts that carry the pupil in a texture
}

}  // namespace

std::array<EyeShading, 2> measure_eye_shading(const Mesh& mesh, const HeadRig& rig) {
  // Iris and pupil radii are the largest distance of their vertices from the line of sight.
  std::array<EyeShading, 2> eyes;
  for (int e = 0; e < 2; ++e) eyes[e].shade = rig_eye_shade(rig.eyes[e].eyeball);
  for (int e = 0; e < 2; ++e) measure_on_mesh(mesh, rig.eyes[e].eyeball, eyes[1 - e].shade.centre, eyes[e]);
  return eyes;
}

}  // namespace palpebra::render
