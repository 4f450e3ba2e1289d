// The waters-linear method: one Waters linear muscle per lid (thesis §3.3,
// eqs. 3.1-3.3), driven by the gaze table. Straight-line displacement toward
// the attachment: the lids may enter the globe, which is what the thesis's
// comparison shows and what we report.
//
// Placement, from the rig alone (eye frame: x the eye's horizontal axis, y up,
// z its primary direction, R the globe radius):
//   upper (levator-like): V1 above the globe toward the orbit roof, at
//     (0, R + 6, R/4); V2 the upper margin midpoint at rest.
//   lower (retractor-like): V1 below the globe, at (0, −(R + 4), R/4); V2 the
//     lower margin midpoint.
//   Rs = |V1V2| (the margin midpoint gets r = 1), Rf halfway from Rs to the
//   other lid's midpoint (so one lid's muscle leaves the other lid alone), Ω the
//   larger angle from V1 to either canthus (the canthi get a = 0 and stay put).
// Positive k lifts either lid (the lower muscle's contraction is negated: its
// V1 is below), so k has the sign of the lid's displacement.
#include <algorithm>
#include <cmath>

#include "lid_engine_data.hpp"

namespace palpebra::detail {

namespace {
double angle_deg(const Vec3& a, const Vec3& b) {
  return rad_to_deg(std::acos(std::clamp(double(a.normalized().dot(b.normalized())), -1.0, 1.0)));
}
}  // namespace

Result<void> setup_waters_linear(const Mesh& rest, const EyeRig& rig, EyeLids& lids) {
  const LidRegions& R = lids.regions;
  const EyeFrame& F = R.frame;
  const float r = lids.eyeball.radius_mm;
  // V2, the thesis's lid margin midpoint: on the visible lid edge (the lash
  // line), the margin the thesis measures; on ICT-FaceKit the skin's boundary
  // loop lies 2.3 mm behind it, in the socket.
  const Vec3 up_mid = visible_margin_midpoint(rest, rig, true).at(rest.positions);
  const Vec3 lo_mid = visible_margin_midpoint(rest, rig, false).at(rest.positions);
  const Vec3 med = rest.positions[rig.medial_canthus()], lat = rest.positions[rig.lateral_canthus()];
  auto place = [&](LinearMuscle& m, const Vec3& v1, const Vec3& v2, const Vec3& other) -> Result<void> {
    m.attachment = v1;
    m.insertion = v2;
    m.falloff_start_mm = (v2 - v1).norm();
    m.falloff_finish_mm = std::max(m.falloff_start_mm + 1.0, 0.5 * (m.falloff_start_mm + (other - v1).norm()));
    m.zone_deg = std::min(89.0, std::max(angle_deg(v2 - v1, med - v1), angle_deg(v2 - v1, lat - v1)));
    m.angular = AngularFalloff::thesis_scaled;
    const Result<void> ok = validate_linear_muscle(m);
    if (!ok) return Error{std::string("waters-linear placement: ") + ok.error().message};
    return {};
  };
  if (auto e = place(lids.upper_linear, F.to_world(Vec3(0, r + 6, r / 4)), up_mid, lo_mid); !e) return e;
  if (auto e = place(lids.lower_linear, F.to_world(Vec3(0, -(r + 4), r / 4)), lo_mid, up_mid); !e) return e;
  lids.unit_upper.resize(R.vertices.size());
  lids.unit_lower.resize(R.vertices.size());
  for (size_t i = 0; i < R.vertices.size(); ++i) {
    // Each lid's muscle acts on its own lid's skin (weighted by the vertex's
    // share of that lid, so the two fields join smoothly beyond the canthi).
    const Vec3& p = rest.positions[R.vertices[i]];
    const float share = R.upper_share[i];
    lids.unit_upper[i] = share * lids.upper_linear.displacement(p, 1.0);
    lids.unit_lower[i] = -(1 - share) * lids.lower_linear.displacement(p, 1.0);
  }
  return {};
}

}  // namespace palpebra::detail
