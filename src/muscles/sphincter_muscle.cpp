// Waters' elliptical sphincter (Waters 1987; Parke & Waters, Computer Facial
// Animation, 2nd ed., §"sphincter muscles"). The depth falloff and the clamp of
// f to [0, 1] are the usual implementation additions, not part of Waters' paper.
#include "palpebra/muscles/sphincter_muscle.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace palpebra {

double SphincterMuscle::weight(const Vec3& p) const {
  const Vec3d q = (p - centre).cast<double>();
  const Vec3d ex = axis_x.cast<double>(), ey = axis_y.cast<double>();
  const double px = q.dot(ex), py = q.dot(ey);
  const double lx = semi_x_mm, ly = semi_y_mm;
  double f = 1.0 - std::sqrt(ly * ly * px * px + lx * lx * py * py) / (lx * ly);
  f = std::clamp(f, 0.0, 1.0);
  if (f == 0) return 0;
  const double depth = std::abs(q.dot(ex.cross(ey)));
  if (depth >= depth_finish_mm) return 0;
  if (depth > depth_start_mm) f *= std::cos((depth - depth_start_mm) / (depth_finish_mm - depth_start_mm) * kPi / 2);
  return f;
}

Vec3 SphincterMuscle::displacement(const Vec3& p, double k) const {
  const Vec3d q = (p - centre).cast<double>();
  const Vec3d ex = axis_x.cast<double>(), ey = axis_y.cast<double>();
  const Vec3d in_plane = q.dot(ex) * ex + q.dot(ey) * ey;
  return (-k * weight(p) * in_plane).cast<float>();
}

Result<void> validate_sphincter_muscle(const SphincterMuscle& m) {
  std::ostringstream e;
  if (!m.centre.allFinite() || !m.axis_x.allFinite() || !m.axis_y.allFinite()) e << "centre and axes must be finite; ";
  else if (std::abs(m.axis_x.norm() - 1) > 1e-3f || std::abs(m.axis_y.norm() - 1) > 1e-3f ||
           std::abs(m.axis_x.dot(m.axis_y)) > 1e-3f)
    e << "axis_x and axis_y must be orthogonal unit vectors; ";
  if (!(m.semi_x_mm > 0) || !(m.semi_y_mm > 0)) e << "semi-axes l_x, l_y must be > 0; ";
  if (!(m.depth_start_mm >= 0 && m.depth_finish_mm > m.depth_start_mm))
    e << "need 0 <= depth_start_mm < depth_finish_mm; ";
  std::string s = e.str();
  if (s.empty()) return {};
  s.resize(s.size() - 2);
  return Error{s};
}

}  // namespace palpebra
