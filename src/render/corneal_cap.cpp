// The synthetic corneal cap (corneal_cap.hpp).
#include "corneal_cap.hpp"

#include <algorithm>
#include <cmath>

namespace palpebra::render {

bool needs_synthetic_cornea(const Mesh& mesh, const Eyeball& eyeball, const Vec3& centre, const Vec3& other_centre) {
  bool has = false;
  for (uint32_t v : mesh.vertices_of_kind(PartKind::cornea))
    if ((mesh.positions[v] - centre).norm() <= (mesh.positions[v] - other_centre).norm()) { has = true; break; }
  return !has && eyeball.radius_mm > 1;
}

ShapeRange append_corneal_cap(ShapeBuffer& shapes, const Eyeball& b, float iris_radius) {
  ShapeRange range = shapes.start();
  const float cr = b.cornea_radius_mm, off = b.apex_distance_mm() - cr;
  const float half = std::max(0.5f * b.cornea_diameter_mm, iris_radius + 0.2f);
  const float cap = std::asin(std::min(half / cr, 1.0f));
  const int rings = 12, segs = 48;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j <= segs; ++j) {
      const float t = cap * float(i) / rings, ph = 2 * float(kPi) * float(j) / segs;
      const Vec3 n(std::sin(t) * std::cos(ph), std::sin(t) * std::sin(ph), std::cos(t));
      const Vec3 p = Vec3(0, 0, off) + cr * n;
      shapes.vertices.insert(shapes.vertices.end(),
                             {p.x(), p.y(), p.z(), n.x(), n.y(), n.z(), float(j) / segs, float(i) / rings});
    }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segs; ++j) {
      const uint32_t a = uint32_t(i * (segs + 1) + j), d = a + segs + 1;
      shapes.indices.insert(shapes.indices.end(), {a, d, d + 1, a, d + 1, a + 1});
    }
  shapes.finish(range);
  return range;
}

}  // namespace palpebra::render
