// palpebra/evaluation/flipped_triangles.hpp: folds, counted as triangles whose
// normal turned more than 90° from rest.
//
// A pose that folds the skin over itself turns the triangles of the fold
// inside out: their normal points against their rest normal. The count is over
// every triangle of the mesh; triangles of zero area, at rest or posed, have no
// normal and do not count.
#pragma once

#include <cstddef>

#include "palpebra/geometry/mesh.hpp"

namespace palpebra {

// Triangles of `posed` (the topology of `rest`) whose normal has a negative dot
// product with the same triangle's rest normal.
size_t count_flipped_triangles(const Mesh& rest, const Mesh& posed);

}  // namespace palpebra
