// Waters' linear muscle as written in the thesis (thesis eqs. 3.1-3.4).
//
// Based on: K. Waters, "A muscle model for animating three-dimensional facial
// expression", SIGGRAPH 1987; H. Harada, NAIST master's thesis 2009, §3.3.
// The thesis's eq. 3.2 (a = cos((α/Ω)·π/2)) is read from a damaged line; Waters'
// own a = cos α is offered as AngularFalloff::waters_cos.
#include "palpebra/muscles/linear_muscle.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace palpebra {

double LinearMuscle::angular_weight(const Vec3& p) const {
  const Vec3d axis = (insertion - attachment).cast<double>();
  const Vec3d to_p = (p - attachment).cast<double>();
  const double na = axis.norm(), np = to_p.norm();
  if (na == 0 || np == 0) return 0;
  const double alpha = std::acos(std::clamp(axis.dot(to_p) / (na * np), -1.0, 1.0));
  const double omega = deg_to_rad(zone_deg);
  if (alpha > omega) return 0;
  if (angular == AngularFalloff::waters_cos) return std::cos(alpha);  // Waters 1987
  return std::cos(alpha / omega * kPi / 2);                            // thesis eq. 3.2
}

double LinearMuscle::radial_weight(const Vec3& p) const {
  const double d = (p - attachment).cast<double>().norm();
  const double rs = falloff_start_mm, rf = falloff_finish_mm;
  if (d <= rs) return std::cos((1.0 - d / rs) * kPi / 2);            // thesis eq. 3.3, D <= Rs
  if (d <= rf) return std::cos((d - rs) / (rf - rs) * kPi / 2);      // thesis eq. 3.3, Rs < D <= Rf
  return 0;
}

Vec3 LinearMuscle::displacement(const Vec3& p, double k) const {
  const Vec3d to_v1 = (attachment - p).cast<double>();
  const double n = to_v1.norm();
  if (n == 0) return Vec3::Zero();
  const double w = weight(p);
  if (w == 0) return Vec3::Zero();
  return (to_v1 * (w * k / n)).cast<float>();  // thesis eq. 3.1
}

Result<void> validate_linear_muscle(const LinearMuscle& m) {
  std::ostringstream e;
  if (!m.attachment.allFinite() || !m.insertion.allFinite()) e << "attachment/insertion must be finite; ";
  else if ((m.insertion - m.attachment).norm() == 0) e << "attachment V1 and insertion V2 coincide; ";
  if (!(m.zone_deg > 0 && m.zone_deg <= 90)) e << "zone_deg (Ω) must be in (0, 90], got " << m.zone_deg << "; ";
  if (!(m.falloff_start_mm > 0)) e << "falloff_start_mm (Rs) must be > 0, got " << m.falloff_start_mm << "; ";
  if (!(m.falloff_finish_mm > m.falloff_start_mm))
    e << "falloff_finish_mm (Rf) must exceed Rs, got " << m.falloff_finish_mm << "; ";
  std::string s = e.str();
  if (s.empty()) return {};
  s.resize(s.size() - 2);
  return Error{s};
}

Result<double> linear_muscle_contraction_for(const LinearMuscle& m, const Vec3& target, double distance_mm) {
  if (!std::isfinite(distance_mm)) return Error{"linear muscle inverse: distance_mm must be finite"};
  const double w = m.weight(target);  // a_t · r_t
  if (!(w > 1e-9))
    return Error{"linear muscle inverse (thesis eq. 3.4): the target vertex lies outside the muscle's zone "
                 "of influence (a·r = 0), so no contraction moves it"};
  return distance_mm / w;
}

}  // namespace palpebra
