// Internal: the synthetic corneal cap (corneal_cap.cpp). Eyes without a cornea
// part get a clear dome from the eyeball's parameters, so every head has its
// highlight and its clear dome.
#pragma once

#include "palpebra/geometry/mesh.hpp"
#include "palpebra/head/head_rig.hpp"
#include "shape_buffer.hpp"

namespace palpebra::render {

// True when no cornea vertex of `mesh` is nearer `centre` than `other_centre`
// and the eyeball is a real one (radius over 1 mm).
bool needs_synthetic_cornea(const Mesh& mesh, const Eyeball& eyeball, const Vec3& centre, const Vec3& other_centre);

// Appends the cap, eye-local (+Z the eye's axis): the part of the corneal sphere
// (radius cornea_radius_mm, centred apex_distance_mm - cornea_radius_mm ahead of
// the globe's centre) out to the larger of half the corneal diameter and the
// iris radius + 0.2 mm.
ShapeRange append_corneal_cap(ShapeBuffer& shapes, const Eyeball& eyeball, float iris_radius);

}  // namespace palpebra::render
