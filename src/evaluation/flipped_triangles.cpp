// Folds: triangles whose normal turned more than 90° from rest
// (flipped_triangles.hpp).
#include "palpebra/evaluation/flipped_triangles.hpp"

namespace palpebra {

size_t count_flipped_triangles(const Mesh& rest, const Mesh& posed) {
  size_t n = 0;
  for (const Triangle& t : rest.triangles) {
    const Vec3 &a = rest.positions[t[0]], &b = rest.positions[t[1]], &c = rest.positions[t[2]];
    const Vec3 &p = posed.positions[t[0]], &q = posed.positions[t[1]], &r = posed.positions[t[2]];
    const Vec3 n0 = (b - a).cross(c - a), n1 = (q - p).cross(r - p);
    if (n0.squaredNorm() > 0 && n1.squaredNorm() > 0 && n0.dot(n1) < 0) ++n;
  }
  return n;
}

}  // namespace palpebra
