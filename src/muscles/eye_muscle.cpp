// The eye muscle model (H. Harada, NAIST master's thesis 2009, §3.4, thesis eqs.
// 3.5-3.8). Eq. 3.7 is unreadable in our copy; see eye_muscle.hpp for the reading
// implemented here and where it departs from a constant blend ratio.
#include "palpebra/muscles/eye_muscle.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace palpebra {

double EyeMuscle::region_weight(double s) {
  if (s <= 0) return 1;                  // inside the lid region
  if (s >= 1) return 0;                  // beyond the band
  return std::cos(kPi / 2 * s);          // thesis eq. 3.6
}

Vec3 EyeMuscle::sliding_direction(const Vec3& p) const {
  return axis.cross(p - globe_centre) / float(globe_radius_mm);
}

Vec3 EyeMuscle::direction(const Vec3& p, double s) const {
  const Vec3 slide = sliding_direction(p);
  if (s <= 0) return slide;  // lid region: slide along the globe
  const double rs = 1.0 - (1.0 - blend_ratio) * std::min(s, 1.0);
  const Vec3 to_ins = insertion - p;
  const float n = to_ins.norm();
  if (n == 0) return float(rs) * slide;
  return float(rs) * slide + float(1.0 - rs) * slide.norm() * (to_ins / n);  // thesis eq. 3.7 (our reading)
}

Result<void> validate_eye_muscle(const EyeMuscle& m) {
  std::ostringstream e;
  if (!m.globe_centre.allFinite() || !m.axis.allFinite() || !m.insertion.allFinite()) e << "points must be finite; ";
  else if (std::abs(m.axis.norm() - 1) > 1e-3f) e << "axis must be a unit vector; ";
  if (!(m.globe_radius_mm > 0)) e << "globe_radius_mm must be > 0; ";
  if (!(m.blend_ratio >= 0 && m.blend_ratio <= 1)) e << "blend_ratio R must be in [0, 1]; ";
  std::string s = e.str();
  if (s.empty()) return {};
  s.resize(s.size() - 2);
  return Error{s};
}

Result<double> eye_muscle_contraction_for(double distance_mm, double a_t, const Vec3& v_t) {
  if (!std::isfinite(distance_mm)) return Error{"eye muscle inverse: distance_mm must be finite"};
  const double denom = double(v_t.norm()) * a_t;  // |v_t| · a_t
  if (!(denom > 1e-9))
    return Error{"eye muscle inverse (thesis eq. 3.8): the target vertex has a·|v| = 0, so no contraction moves it"};
  return distance_mm / denom;
}

}  // namespace palpebra
