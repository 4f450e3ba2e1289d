// src/head/skin_grid.hpp: the coarse skin of the head's left half (internal).
//
// A grid over directions from a head centre (polar angle θ from +Y, azimuth φ
// from +Z toward +X, φ in [0, π]: the left half), each vertex on the outermost
// crossing of the skin field (head_surface.hpp) along its direction. Spacing is
// about 2.5 mm over the face and 4–6 mm over the back of the head. Vertices on
// the mid-sagittal plane (φ = 0, φ = π and the poles) have x exactly 0, so the
// half can be mirrored and welded.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "palpebra/geometry/mesh.hpp"

namespace palpebra::detail {

struct HalfSkin {
  std::vector<Vec3> positions;
  std::vector<Triangle> triangles;  // counter-clockwise seen from outside
};

// The left half of the skin with a window cut around the closed loop `window`
// (the eye patch's outer ring, counter-clockwise seen from outside) and that loop
// stitched to the window's edge with a zipper. The loop's vertices are
// window_positions; they are appended after the grid's vertices, so loop index i
// becomes positions index (grid vertex count + i). Returns the mesh; the grid
// vertex count is returned through grid_vertex_count.
HalfSkin make_half_skin(std::span<const Vec3> window_positions, std::span<const uint32_t> window,
                        size_t& grid_vertex_count);

}  // namespace palpebra::detail
