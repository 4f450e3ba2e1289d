// The dark globe interior (globe_interior.hpp).
#include "globe_interior.hpp"

#include <algorithm>
#include <cmath>

namespace palpebra::render {

float globe_interior_radius(const Mesh& mesh, const Eyeball& b) {
  float rmin = b.radius_mm;
  for (uint32_t v : b.vertices)
    if (v < mesh.vertex_count()) rmin = std::min(rmin, (mesh.positions[v] - b.centre).norm());
  return 0.75f * rmin;
}

ShapeRange append_globe_interior(ShapeBuffer& shapes) {
  ShapeRange range = shapes.start();
  const int rings = 12, segs = 24;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j <= segs; ++j) {
      const float t = float(kPi) * float(i) / rings, ph = 2 * float(kPi) * float(j) / segs;
      const Vec3 n(std::sin(t) * std::cos(ph), std::sin(t) * std::sin(ph), std::cos(t));
      shapes.vertices.insert(shapes.vertices.end(), {n.x(), n.y(), n.z(), n.x(), n.y(), n.z(), 0.f, 0.f});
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
