// palpebra/muscles/linear_muscle.hpp: Waters' linear (vector) muscle.
//
// A linear muscle has a fixed end V1 (its bone attachment) and a skin end V2
// (its insertion). A skin vertex P inside the muscle's zone of influence (the
// cone of half-angle Ω about V1→V2 and the sphere of radius Rf about V1) is
// pulled straight toward V1 (thesis eq. 3.1):
//
//   P' = P + a · k · r · (V1 − P)/|V1 − P|
//   a  = cos((α/Ω)·π/2)                      α ≤ Ω, else 0     (thesis eq. 3.2)
//      = cos α                                 (Waters 1987; option)
//   r  = cos((1 − D/Rs)·π/2)                   D ≤ Rs            (thesis eq. 3.3)
//      = cos((D − Rs)/(Rf − Rs)·π/2)           Rs < D ≤ Rf, else 0
//
// with α the angle between V1→V2 and V1→P, D = |V1P| and k the contraction
// (mm; negative k pushes away from V1). Inverse (thesis eq. 3.4): the
// contraction that moves a target vertex by d is k = d / (a·r).
#pragma once

#include "palpebra/error.hpp"
#include "palpebra/geometry/vec.hpp"

namespace palpebra {

// How the weight falls off with the angle α from the muscle's axis.
enum class AngularFalloff {
  thesis_scaled,  // a = cos((α/Ω)·π/2): reaches 0 at the zone's edge (thesis eq. 3.2, default)
  waters_cos,     // a = cos α inside the zone (Waters 1987)
};

struct LinearMuscle {
  Vec3 attachment = Vec3::Zero();  // V1, the fixed (bone) end, mm
  Vec3 insertion = Vec3::UnitZ();  // V2, the skin end, mm
  double zone_deg = 45;            // Ω, half-angle of the zone of influence, (0, 90]
  double falloff_start_mm = 1;     // Rs, measured from V1, > 0
  double falloff_finish_mm = 2;    // Rf, > Rs
  AngularFalloff angular = AngularFalloff::thesis_scaled;

  // Angular weight a (thesis eq. 3.2) of point p: in [0, 1], 0 outside the zone.
  double angular_weight(const Vec3& p) const;
  // Radial weight r (thesis eq. 3.3) of point p: 1 at D = Rs, 0 at V1 and beyond Rf.
  double radial_weight(const Vec3& p) const;
  // a·r: the fraction of k by which p moves.
  double weight(const Vec3& p) const { return angular_weight(p) * radial_weight(p); }
  // Displacement of p for contraction k (thesis eq. 3.1): a·k·r toward V1 (mm).
  Vec3 displacement(const Vec3& p, double k) const;
};

// Checks the muscle's parameters (finite, Ω in (0, 90], 0 < Rs < Rf, V1 ≠ V2).
// The error says what is wrong.
Result<void> validate_linear_muscle(const LinearMuscle& m);

// Contraction that moves `target` by `distance_mm` toward V1 (thesis eq. 3.4:
// k = d / (a·r)); negative distances move it away. Errors when the target lies
// outside the zone of influence (a·r = 0).
Result<double> linear_muscle_contraction_for(const LinearMuscle& m, const Vec3& target, double distance_mm);

}  // namespace palpebra
