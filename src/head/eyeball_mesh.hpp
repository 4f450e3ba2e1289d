// src/head/eyeball_mesh.hpp: the meshes of one globe (internal).
#pragma once

#include "palpebra/eyes/eyeball.hpp"
#include "palpebra/geometry/mesh.hpp"

namespace palpebra::detail {

// Anatomical sizes of the visible eye that Eyeball does not carry.
inline constexpr float kIrisRadiusMm = 6.0f;    // iris about 12 mm across
inline constexpr float kPupilRadiusMm = 1.75f;  // pupil 3.5 mm at rest

// The parts of one eye in primary position (line of sight eye.primary_direction,
// which must be +Z here), as a Mesh with parts "sclera_<side>", "iris_<side>",
// "pupil_<side>", "cornea_<side>":
//   sclera  sphere of radius eye.radius_mm with the corneal cap cut off at the
//           limbus; spherical UVs (u = azimuth / 2π, v = polar angle / π)
//   iris    annulus out to kIrisRadiusMm, just behind the limbus plane and inside
//           the sclera sphere at its rim (so the sclera hides the rim)
//   pupil   disk of kPupilRadiusMm just in front of the iris
//   cornea  the cap of the cornea sphere beyond the limbus plane
// Iris, pupil and cornea UVs are a disk map centred on the pupil:
// uv = (0.5, 0.5) + (x, y) / (2·kIrisRadiusMm): the iris rim is at uv radius 0.5.
// Positions, triangles and UVs only (normals are computed on the assembled head).
Mesh make_eyeball_mesh(const Eyeball& eye);

}  // namespace palpebra::detail
