// Internal: the dark globe interior (globe_interior.cpp). A dark sphere inside
// each globe: whatever is seen through a hole in the eye's surfaces (scanned
// irises with an open pupil) is the dark interior.
#pragma once

#include "palpebra/geometry/mesh.hpp"
#include "palpebra/head/head_rig.hpp"
#include "shape_buffer.hpp"

namespace palpebra::render {

// 0.75 of the smallest distance of the eyeball's vertices in `mesh` from its
// centre (the rig's radius when it has none).
float globe_interior_radius(const Mesh& mesh, const Eyeball& eyeball);

// Appends a unit sphere (12 rings, 24 segments), scaled and placed per frame.
ShapeRange append_globe_interior(ShapeBuffer& shapes);

}  // namespace palpebra::render
