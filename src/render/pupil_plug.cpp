// The pupil plug (pupil_plug.hpp).
#include "pupil_plug.hpp"

#include <cmath>

#include "palpebra/geometry/vec.hpp"

namespace palpebra::render {

ShapeRange append_pupil_plug(ShapeBuffer& shapes) {
  ShapeRange range = shapes.start();
  const int plug_segs = 48;
  shapes.vertices.insert(shapes.vertices.end(), {0.f, 0.f, 0.f, 0.f, 0.f, 1.f, 0.5f, 0.5f});
  for (int j = 0; j < plug_segs; ++j) {
    const float ph = 2 * float(kPi) * float(j) / plug_segs;
    shapes.vertices.insert(shapes.vertices.end(), {std::cos(ph), std::sin(ph), 0.f, 0.f, 0.f, 1.f, 0.f, 0.f});
  }
  for (int j = 0; j < plug_segs; ++j)
    shapes.indices.insert(shapes.indices.end(), {0u, uint32_t(1 + j), uint32_t(1 + (j + 1) % plug_segs)});
  shapes.finish(range);
  return range;
}

}  // namespace palpebra::render
