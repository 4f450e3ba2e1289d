// Lid margin points the thesis tracks.
#include "palpebra/head/head_rig.hpp"

#include <cmath>
#include <limits>

namespace palpebra {

namespace {
MarginPoint midpoint_of(const Mesh& rest, const EyeRig& eye, const std::vector<uint32_t>& m, bool upper) {
  const float cx = eye.eyeball.centre.x();
  MarginPoint best;
  float best_y = upper ? -std::numeric_limits<float>::infinity() : std::numeric_limits<float>::infinity();
  bool found = false;
  // The margin crosses the mid-plane once between canthi; if a lid were to fold
  // and cross it more often, keep the crossing farthest from the fissure's centre.
  for (size_t i = 0; i + 1 < m.size(); ++i) {
    const Vec3& a = rest.positions[m[i]];
    const Vec3& b = rest.positions[m[i + 1]];
    const float da = a.x() - cx, db = b.x() - cx;
    if ((da <= 0 && db >= 0) || (da >= 0 && db <= 0)) {
      const float t = (da == db) ? 0.f : da / (da - db);
      const float y = (1 - t) * a.y() + t * b.y();
      if (!found || (upper ? y > best_y : y < best_y)) {
        best = MarginPoint{m[i], m[i + 1], t};
        best_y = y;
        found = true;
      }
    }
  }
  if (!found && !m.empty()) {
    // No crossing: take the vertex nearest the mid-plane.
    size_t k = 0;
    for (size_t i = 1; i < m.size(); ++i)
      if (std::abs(rest.positions[m[i]].x() - cx) < std::abs(rest.positions[m[k]].x() - cx)) k = i;
    best = MarginPoint{m[k], m[k], 0.f};
  }
  return best;
}
}  // namespace

MarginPoint margin_midpoint(const Mesh& rest, const EyeRig& eye, bool upper) {
  return midpoint_of(rest, eye, upper ? eye.upper_margin : eye.lower_margin, upper);
}

MarginPoint visible_margin_midpoint(const Mesh& rest, const EyeRig& eye, bool upper) {
  return midpoint_of(rest, eye, eye.visible_margin(upper), upper);
}

}  // namespace palpebra
