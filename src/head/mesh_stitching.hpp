// src/head/mesh_stitching.hpp: joining rings of vertices with triangles (internal).
//
// A ring is a closed polyline of vertex indices. All functions emit triangles
// counter-clockwise seen from outside, given rings ordered as documented.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "palpebra/geometry/mesh.hpp"

namespace palpebra::detail {

// Joins ring a and ring b of equal count n, where vertex i of a faces vertex i of
// b, and the quad (a[i], a[i+1], b[i+1], b[i]) is counter-clockwise seen from
// outside. Each quad is split along its shorter diagonal.
void join_rings(std::span<const Vec3> positions, std::span<const uint32_t> a, std::span<const uint32_t> b,
                std::vector<Triangle>& out);

// Zipper triangulation between two closed loops of any counts that run side by
// side: `outer` and `inner` both counter-clockwise seen from outside around the
// region `inner` encloses (the band between them is on the left of outer and on
// the right of inner). Starts at outer[0] and the inner vertex nearest to it, and
// advances along whichever loop gives the shorter new edge.
void zipper_loops(std::span<const Vec3> positions, std::span<const uint32_t> outer, std::span<const uint32_t> inner,
                  std::vector<Triangle>& out);

}  // namespace palpebra::detail
