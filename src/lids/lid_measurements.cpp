// Lid margin displacement, aperture, fissure width and globe clearance.
#include "palpebra/lids/lid_measurements.hpp"

#include <algorithm>
#include <limits>

namespace palpebra {

std::vector<uint32_t> clearance_vertices(const Mesh& rest, const EyeRig& eye, float reach_mm) {
  std::vector<char> excluded(rest.positions.size(), 0);
  for (uint32_t v : eye.eyeball.vertices) excluded[v] = 1;
  std::vector<char> skin(rest.positions.size(), 0);
  for (size_t f = 0; f < rest.triangles.size(); ++f) {
    const uint16_t p = rest.part_of(f);
    const bool is_skin = p < rest.parts.size() && (rest.parts[p].kind == PartKind::skin ||
                                                   rest.parts[p].kind == PartKind::lid_margin);
    if (is_skin)
      for (uint32_t v : rest.triangles[f]) skin[v] = 1;
  }
  const Vec3 g = eye.eyeball.primary_direction.normalized();
  std::vector<uint32_t> out;
  for (uint32_t v = 0; v < rest.positions.size(); ++v)
    if (skin[v] && !excluded[v] && eyeball_signed_distance(eye.eyeball, g, rest.positions[v]) < reach_mm)
      out.push_back(v);
  return out;
}

EyeMeasurement measure_eye(const Mesh& rest, const Mesh& posed, const EyeRig& eye, const EyeAngles& applied,
                           const std::vector<uint32_t>& clearance_set) {
  EyeMeasurement m;
  m.yaw_deg = applied.yaw_deg;
  m.pitch_deg = applied.pitch_deg;
  const MarginPoint up = visible_margin_midpoint(rest, eye, true);
  const MarginPoint lo = visible_margin_midpoint(rest, eye, false);
  m.margin_loop = eye.visible_margin_loop();
  const Vec3 up_rest = up.at(rest.positions), up_now = up.at(posed.positions);
  const Vec3 lo_rest = lo.at(rest.positions), lo_now = lo.at(posed.positions);
  m.upper_lid_mm = double(up_now.y()) - double(up_rest.y());
  m.lower_lid_mm = double(lo_now.y()) - double(lo_rest.y());
  m.aperture_mm = double(up_now.y()) - double(lo_now.y());
  m.fissure_width_mm = (posed.positions[eye.lateral_canthus()] - posed.positions[eye.medial_canthus()]).norm();
  const Vec3 gaze = eye_gaze_direction(eye.eyeball, applied);
  const EyeballSurface globe = eyeball_surface(eye.eyeball, gaze);  // = eyeball_signed_distance, set up once
  // Measured from each vertex's rest depth where the skin starts inside the
  // globe (the contact rule of lid_globe_contact.cpp): now − min(0, rest).
  const EyeballSurface at_rest = eyeball_surface(eye.eyeball, eye.eyeball.primary_direction.normalized());
  float mind = std::numeric_limits<float>::infinity();
  for (uint32_t v : clearance_set) {
    const float rest_depth = std::min(0.f, at_rest.signed_distance(rest.positions[v] - eye.eyeball.centre));
    mind = std::min(mind, globe.signed_distance(posed.positions[v] - eye.eyeball.centre) - rest_depth);
  }
  m.min_clearance_mm = clearance_set.empty() ? 0.0 : double(mind);
  return m;
}

}  // namespace palpebra
