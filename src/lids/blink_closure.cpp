// Blink closure, composed with whatever the gaze left the lids at.
//
// The margins are taken in cylindrical coordinates about the eye's horizontal
// axis (x along it, ρ the distance from it, φ the elevation). At each canthal
// coordinate u the upper margin is at U(u), the lower at L(u), as the gaze left
// them; they are to meet at M(u) = L + λ·(U − L). At blink b an upper-lid vertex
// with closure weight w moves by b·w·(M − U) in (x, ρ, φ), a lower-lid vertex by
// b·w·(M − L): at b = 1 both margins reach M at every u, so the fissure closes
// along its whole length from wherever the gaze put it, and the margins never
// cross (they approach each other monotonically and meet). λ =
// kLowerLidClosureShare: the upper lid does nearly all the travel, the lower lid
// a little, and it also moves nasally by up to kLowerLidNasalMm (Doane 1980);
// the upper margin, where it meets the lower, is carried along with it, so the
// closed margins stay together (the skin above the upper margin does not shift).
// The motion is mostly a turn in φ, on arcs about the eye's centre, so the
// closing lid slides over the globe instead of cutting through it.
//
// w, the closure weight: palpebra and eyeball-only use the geodesic band
// falloff of lid_regions. The muscle methods use the orbicularis oculi as
// Waters' elliptical sphincter (sphincter_muscle.hpp) around the fissure: its
// weight f, scaled so that every margin vertex gets 1, is the closure's
// activation. OUR CHOICE: the displacement follows the globe rather than
// Waters' straight pull toward the sphincter's centre, which would draw the
// margins toward one point and through the cornea.
#include <algorithm>
#include <cmath>
#include <limits>

#include "lid_engine_data.hpp"

namespace palpebra::detail {

namespace {
constexpr float kUpperNasalReachMm = 3.0f;
float smooth01(float t) {
  t = std::clamp(t, 0.f, 1.f);
  return t * t * (3 - 2 * t);
}
}  // namespace

// Away from the margin, the closure fades toward the canthi with the canthal
// taper (full at the margin, fully tapered kCornerEaseMm along the skin from
// it). Near a canthus the gap to close falls steeply to 0; without the ease the
// skin above the corner would shear across it and fold.
constexpr float kCornerEaseMm = 4.0f;
// The closure fades over this fraction of the gaze band: the skin under the
// brow hardly moves in a blink.
constexpr float kClosureBandShare = 0.6f;
float corner_ease(const LidRegions& R, size_t i) {
  const float s = smooth01(R.edge_distance_mm[i] / kCornerEaseMm);
  return (1 - s) + s * canthal_taper(R.canthal[i]);
}

// The nasal shift's per-vertex constants (see apply_blink_closure), computed
// once at create() instead of every frame.
void nasal_shift_weights(EyeLids& lids) {
  const LidRegions& R = lids.regions;
  const size_t n = R.vertices.size();
  lids.nasal_reach.resize(n);
  lids.nasal_taper.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const float share = R.edge_share[i];
    lids.nasal_reach[i] = (1 - share) + share * band_falloff(R.edge_distance_mm[i] / kUpperNasalReachMm);
    lids.nasal_taper[i] = canthal_taper(R.canthal[i]);
  }
}

void closure_weights_geodesic(EyeLids& lids) {
  const LidRegions& R = lids.regions;
  lids.closure_weight.resize(R.vertices.size());
  for (size_t i = 0; i < R.vertices.size(); ++i)
    lids.closure_weight[i] = band_falloff(R.band[i] / kClosureBandShare) * corner_ease(R, i) * arc_arm(lids, i);
  nasal_shift_weights(lids);
}

Result<void> closure_weights_sphincter(const Mesh& rest, const EyeRig& rig, EyeLids& lids) {
  const LidRegions& R = lids.regions;
  const EyeFrame& F = R.frame;
  const Vec3 med = F.to_local(rest.positions[rig.medial_canthus()]);
  const Vec3 lat = F.to_local(rest.positions[rig.lateral_canthus()]);
  const Vec3 up = F.to_local(margin_midpoint(rest, rig, true).at(rest.positions));
  const Vec3 lo = F.to_local(margin_midpoint(rest, rig, false).at(rest.positions));
  SphincterMuscle& s = lids.orbicularis;
  s.centre = F.to_world(Vec3(0.5f * (med.x() + lat.x()), 0.5f * (up.y() + lo.y()), 0.5f * (up.z() + lo.z())));
  s.axis_x = F.x;
  s.axis_y = F.y;
  s.semi_x_mm = 0.5 * std::abs(lat.x() - med.x()) + 10.0;
  s.semi_y_mm = 0.5 * std::abs(up.y() - lo.y()) + 12.0;
  s.depth_start_mm = 10;
  s.depth_finish_mm = 18;
  if (const Result<void> ok = validate_sphincter_muscle(s); !ok)
    return Error{"orbicularis placement: " + ok.error().message};
  // Scale so every margin vertex but the canthi has weight >= 1.
  double f_ref = std::numeric_limits<double>::infinity();
  for (const auto* m : {&rig.upper_margin, &rig.lower_margin, &rig.visible_margin(true), &rig.visible_margin(false)})
    for (size_t i = 1; i + 1 < m->size(); ++i) f_ref = std::min(f_ref, s.weight(rest.positions[(*m)[i]]));
  if (!(f_ref > 1e-6))
    return Error{"orbicularis placement: the sphincter does not cover the whole lid margin (weight 0 on a margin vertex)"};
  lids.closure_weight.resize(R.vertices.size());
  for (size_t i = 0; i < R.vertices.size(); ++i)
    lids.closure_weight[i] =
        smooth01(float(s.weight(rest.positions[R.vertices[i]]) / f_ref)) * corner_ease(R, i) * arc_arm(lids, i);
  nasal_shift_weights(lids);
  return {};
}

void apply_blink_closure(const EyeLids& lids, double blink, Mesh& out) {
  const LidRegions& R = lids.regions;
  const EyeFrame& F = R.frame;
  // The margins as the gaze stage left them, in cylindrical coordinates about
  // the eye's horizontal axis: x along it, ρ the distance from it, φ the
  // elevation. (No allocation: the margin count is bounded at create().)
  std::array<float, EyeLids::kMaxMarginVertices> mx, mr, mphi;
  const size_t nm = lids.margin_vertices.size();
  for (size_t j = 0; j < nm; ++j) {
    const Vec3 l = F.to_local(out.positions[lids.margin_vertices[j]]);
    mx[j] = l.x();
    mr[j] = std::sqrt(l.y() * l.y() + l.z() * l.z());
    mphi[j] = std::atan2(l.y(), l.z());
  }
  auto at = [](const std::array<float, EyeLids::kMaxMarginVertices>& a, const EyeLids::SlotLerp& s) {
    return double((1 - s.t) * a[s.a] + s.t * a[s.b]);
  };
  const double lam = kLowerLidClosureShare;
  for (size_t i = 0; i < R.vertices.size(); ++i) {
    const float w = lids.closure_weight[i];
    if (w <= 0) continue;
    const auto& su = lids.upper_slot[i];
    const auto& sl = lids.lower_slot[i];
    // The margins meet at M = L + λ·(U − L); this lid's margin point travels to
    // M. Where the two lids' skin meets beyond the canthi, the two targets are
    // blended by the vertex's share of the upper lid (edge_share: by its distances
    // to the two visible edges) so the closure stays continuous.
    const float share = R.edge_share[i];
    const double gap = std::max(0.0, at(mphi, su) - at(mphi, sl));
    const double dphi = (lam - share) * gap;
    const double ddx = at(mx, su) - at(mx, sl), ddr = at(mr, su) - at(mr, sl);
    const double dx = (lam - share) * ddx;
    const double dr = (lam - share) * ddr;
    const float bw = float(blink) * w;
    const uint32_t v = R.vertices[i];
    const Vec3 l = F.to_local(out.positions[v]);
    // Turn by b·w·Δφ about the eye's horizontal axis, then move b·w·Δρ off it
    // and b·w·Δx along it.
    const float rho = std::sqrt(l.y() * l.y() + l.z() * l.z());
    const float ca = std::cos(bw * float(dphi)), sa = std::sin(bw * float(dphi));
    const float scale = rho > 1e-6f ? (rho + bw * float(dr)) / rho : 1.f;
    float x = l.x() + bw * float(dx);
    const float y = scale * (l.y() * ca + l.z() * sa);
    float z = scale * (-l.y() * sa + l.z() * ca);
    // Nasal shift: a turn about the eye's vertical axis. The whole lower lid
    // takes it; on the upper lid only the skin within kUpperNasalReachMm of the
    // margin does, so the closed margins stay together.
    const float reach = lids.nasal_reach[i];
    if (reach > 0) {
      const float rxz = std::max(1.f, std::sqrt(x * x + z * z));
      const float b = R.medial_sign * bw * reach * lids.nasal_taper[i] * float(kLowerLidNasalMm) / rxz;
      const float cb = std::cos(b), sb = std::sin(b);
      const float nx = x * cb + z * sb;
      z = -x * sb + z * cb;
      x = nx;
    }
    out.positions[v] = F.to_world(Vec3(x, y, z));
  }
}

}  // namespace palpebra::detail
