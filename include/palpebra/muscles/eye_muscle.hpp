// palpebra/muscles/eye_muscle.hpp: the thesis's eye muscle (thesis eqs. 3.5-3.8).
//
// One eye muscle per lid. A lid vertex P moves by (thesis eq. 3.5)
//
//   d = k · a · v
//
// a (thesis eq. 3.6) is the lid-region weight: 1 inside the lid (palpebral,
// tarsal) region, cos(π/2 · s) across the surrounding band (s from 0 at the
// region's edge to 1 at the band's outer edge), 0 beyond.
//
// v (thesis eq. 3.7) is the direction the lid moves. The thesis's line is
// unreadable in our copy; we follow thesis-model.md's reading: the levator (or
// the lower lid retractors) runs over the globe, so inside the lid region v is
// the lid's sliding direction at P, tangent to the globe: the first-order
// rotation about the eye's horizontal axis,
//
//   v_slide(P) = axis × (P − c) / R          (|v| = 1 on the globe's surface)
//
// In the band v is blended, with ratio R, toward the direction of the insertion:
//
//   v = R_s · v_slide + (1 − R_s) · |v_slide| · (V_i − P)/|V_i − P|,
//   R_s = 1 − (1 − R) · s
//
// OUR CHOICE: the thesis blends with a constant R; we let the blend reach R only
// at the band's outer edge (R_s = 1 at the region's edge) so v is continuous
// across the region's boundary.
//
// Inverse (thesis eq. 3.8): k_t = |d_t| / (|v_t| · a_t) for a target vertex P_t.
#pragma once

#include "palpebra/error.hpp"
#include "palpebra/geometry/vec.hpp"

namespace palpebra {

struct EyeMuscle {
  Vec3 globe_centre = Vec3::Zero();  // c, the eyeball centre (mm)
  Vec3 axis = -Vec3::UnitX();        // unit rotation axis; positive k lifts the front of the globe's surface
  double globe_radius_mm = 12;       // R in v_slide's normalisation
  Vec3 insertion = Vec3::Zero();     // V_i, where the muscle inserts into the lid (mm)
  double blend_ratio = 0.7;          // R of thesis eq. 3.7, in [0, 1]

  // Lid-region weight a (thesis eq. 3.6) for band coordinate s: 1 for s <= 0
  // (inside the region), cos(π/2·s) for 0 < s < 1, 0 for s >= 1.
  static double region_weight(double s);
  // v_slide: the tangent sliding direction at p (first-order rotation about axis).
  Vec3 sliding_direction(const Vec3& p) const;
  // v (thesis eq. 3.7, our reading) at p with band coordinate s (<= 0 inside the region).
  Vec3 direction(const Vec3& p, double s) const;
  // d = k · a · v (thesis eq. 3.5), mm.
  static Vec3 displacement(double k, double a, const Vec3& v) { return (float(k * a) * v); }
};

// Checks the parameters; the error says what is wrong.
Result<void> validate_eye_muscle(const EyeMuscle& m);

// Contraction k_t = |d_t| / (|v_t| · a_t) (thesis eq. 3.8) that moves a target
// vertex with weight a_t and direction v_t by `distance_mm` (signed: negative
// moves it against v). Errors when a_t·|v_t| is 0.
Result<double> eye_muscle_contraction_for(double distance_mm, double a_t, const Vec3& v_t);

}  // namespace palpebra
