// The eye-muscle method: the thesis's eye muscle (thesis §3.4, eqs. 3.5-3.7) on
// each lid, driven by the gaze table (thesis eqs. 3.10, 3.11).
//
// Placement from the rig: a (thesis eq. 3.6) from the geodesic band coordinate
// of lid_regions (1 over the tarsal region, cos(π/2·s) across the band). OUR
// CHOICE: a is also multiplied by the canthal taper, since both lids' muscles
// share the canthus vertices, which the canthal tendons hold still (the thesis
// does not say). v (thesis eq. 3.7, our reading, see eye_muscle.hpp): the
// sliding direction about the eye's horizontal axis (−x, so positive k lifts
// either lid), blended in the band toward the insertion V_i, taken as the skin
// vertex at the tarsal region's edge nearest the eye's vertical mid-plane.
#include <cmath>
#include <limits>

#include "lid_engine_data.hpp"

namespace palpebra::detail {

Result<void> setup_eye_muscle(const Mesh& rest, const EyeRig& rig, EyeLids& lids) {
  const LidRegions& R = lids.regions;
  const EyeFrame& F = R.frame;
  for (int up = 1; up >= 0; --up) {
    EyeMuscle& m = up ? lids.upper_eye_muscle : lids.lower_eye_muscle;
    m.globe_centre = lids.eyeball.centre;
    m.axis = -F.x;
    m.globe_radius_mm = lids.eyeball.radius_mm;
    m.blend_ratio = 0.7;
    const float H = up ? R.upper_region_mm : R.lower_region_mm;
    float best = std::numeric_limits<float>::infinity();
    bool found = false;
    for (size_t i = 0; i < R.vertices.size(); ++i) {
      if (R.upper[i] != up || std::abs(R.distance_mm[i] - H) > 1.0f) continue;
      const Vec3 l = F.to_local(rest.positions[R.vertices[i]]);
      if (std::abs(l.x()) < best) {
        best = std::abs(l.x());
        m.insertion = rest.positions[R.vertices[i]];
        found = true;
      }
    }
    if (!found) m.insertion = margin_midpoint(rest, rig, up).at(rest.positions) + (up ? H : -H) * F.y;
    const Result<void> ok = validate_eye_muscle(m);
    if (!ok) return Error{std::string("eye-muscle placement: ") + ok.error().message};
  }
  lids.unit_upper.resize(R.vertices.size());
  lids.unit_lower.resize(R.vertices.size());
  for (size_t i = 0; i < R.vertices.size(); ++i) {
    const Vec3& p = rest.positions[R.vertices[i]];
    const double a = EyeMuscle::region_weight(R.band[i]) * canthal_taper(R.canthal[i]);  // thesis eq. 3.6 (× taper)
    const double share = R.upper_share[i];
    // thesis eq. 3.5 with k = 1, each lid's muscle weighted by the vertex's share of that lid.
    lids.unit_upper[i] = EyeMuscle::displacement(share, a, lids.upper_eye_muscle.direction(p, R.band[i]));
    lids.unit_lower[i] = EyeMuscle::displacement(1 - share, a, lids.lower_eye_muscle.direction(p, R.band[i]));
  }
  return {};
}

}  // namespace palpebra::detail
