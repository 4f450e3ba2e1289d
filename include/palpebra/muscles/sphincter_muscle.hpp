// palpebra/muscles/sphincter_muscle.hpp: Waters' elliptical sphincter muscle.
//
// The orbicularis oculi is modelled as an elliptical sphincter (Waters 1987;
// Parke & Waters, Computer Facial Animation, 2nd ed.): centre c, semi-axes l_x
// and l_y along the in-plane unit axes e_x and e_y. With P's in-plane coordinates
// (p_x, p_y) relative to c,
//
//   f = 1 − sqrt(l_y² p_x² + l_x² p_y²) / (l_x · l_y)      (1 at c, 0 on the ellipse)
//
// clamped to [0, 1] and multiplied by a depth falloff along the plane's normal
// n = e_x × e_y (1 within depth_start_mm of the plane, a cosine down to 0 at
// depth_finish_mm). A contraction k moves P toward the centre in the plane by
// k · f · |P − c|_plane (k in [0, 1]: k = 1 would bring the centre's
// neighbourhood onto c). Used for closure, squint and lid tightening.
#pragma once

#include <string>

#include "palpebra/error.hpp"
#include "palpebra/geometry/vec.hpp"

namespace palpebra {

struct SphincterMuscle {
  Vec3 centre = Vec3::Zero();
  Vec3 axis_x = Vec3::UnitX();  // unit, along the semi-axis l_x
  Vec3 axis_y = Vec3::UnitY();  // unit, orthogonal to axis_x, along l_y
  double semi_x_mm = 20;        // l_x > 0
  double semi_y_mm = 12;        // l_y > 0
  double depth_start_mm = 8;    // |depth| up to here: full strength
  double depth_finish_mm = 16;  // |depth| from here on: no effect (> depth_start_mm)

  // The weight f in [0, 1] of p (Waters' elliptical falloff times the depth falloff).
  double weight(const Vec3& p) const;
  // Displacement of p for contraction k: toward the centre in the muscle's plane
  // by k·f·|P − c| (mm).
  Vec3 displacement(const Vec3& p, double k) const;
};

// Checks the parameters (finite, unit orthogonal axes, positive semi-axes,
// depth_start < depth_finish); the error says what is wrong.
Result<void> validate_sphincter_muscle(const SphincterMuscle& m);

}  // namespace palpebra
