// src/head/head_surface.hpp: the shape of the built-in head's skin (internal).
//
// The skin outside the eye regions is the zero set of a smooth field built from
// ellipsoids and rounded cones joined by smooth minimum (cranium, face mass, jaw,
// brow ridge, cheekbones, nose, lips, chin, neck, ears) with a soft socket for
// each globe, which the lid patches line. Negative inside. Millimetres, head frame (+Y up, face along +Z, +X the
// head's left, origin midway between the eye centres). Mirror-symmetric in x.
#pragma once

#include "palpebra/geometry/vec.hpp"

namespace palpebra::detail {

// The skin field at p (roughly a signed distance near the surface, mm).
float head_field(const Vec3& p);

// The outermost crossing of the skin along origin + t·dir (dir unit) for t in
// [t_min, t_max]: marches inward from t_max in steps of `step` mm until the
// field turns negative, then bisects. Returns t_min when the ray never leaves
// the body in that range.
float outermost_skin_hit(const Vec3& origin, const Vec3& dir, float t_min, float t_max, float step = 0.75f);

// The point of the skin near p: Newton steps along the field's gradient.
Vec3 project_to_skin(const Vec3& p);

}  // namespace palpebra::detail
