// palpebra/geometry/frame.hpp: an orthonormal frame (origin and axes, mm) and
// the change of coordinates to and from it. The eye's frame (lid_regions.hpp)
// and the face's (face_frame.hpp) are both this type.
#pragma once

#include "palpebra/geometry/vec.hpp"

namespace palpebra {

struct Frame {
  Vec3 origin = Vec3::Zero();
  Vec3 x = Vec3::UnitX(), y = Vec3::UnitY(), z = Vec3::UnitZ();  // orthonormal
  Vec3 to_local(const Vec3& p) const {
    const Vec3 q = p - origin;
    return {q.dot(x), q.dot(y), q.dot(z)};
  }
  Vec3 to_world(const Vec3& l) const { return origin + l.x() * x + l.y() * y + l.z() * z; }
};

}  // namespace palpebra
