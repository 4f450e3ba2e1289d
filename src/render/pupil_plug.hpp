// Internal: the pupil plug (pupil_plug.cpp). A black disc closing a whole-globe
// iris's own pupil hole (eye-local, +Z the iris axis), the size of the drawn
// pupil, so the scan's hole never shows beside it nor the globe's inside
// through it (eye_shading.hpp measures its radius and depth).
#pragma once

#include "shape_buffer.hpp"

namespace palpebra::render {

// Appends a unit disc at z = 0 facing +Z (48 segments), scaled and placed per frame.
ShapeRange append_pupil_plug(ShapeBuffer& shapes);

}  // namespace palpebra::render
