// palpebra/auto_rig/eyeball_detection.hpp: find the two eyeballs of a head mesh.
//
// An eyeball is found as one or more connected components of the mesh:
//   shell     a component that is a near-whole sphere: sphere fit with RMS residual
//             below 5% of its radius, radius 8-18 mm (the ICT-FaceKit sclera shell
//             fits 15.8 mm), and wrapping around its centre (the mean unit
//             direction from the centre to its vertices is shorter than 0.5, so
//             strips and caps in front of the globe such as tear films or
//             occlusion meshes are not shells), or a front cap: a sphere cut at
//             or behind its equator (character-creator and game eyes), whose
//             vertices reach at least 80° from its axis in each of 12 sectors
//             of azimuth (front_cap_reach). Components whose triangles belong
//             to eye parts (PartKind sclera, iris, cornea, pupil) with a sphere fit
//             of radius 8-18 mm and RMS below 10% also count as shells.
//   eyeball   shells whose centres lie within 3 mm of each other (the sclera and
//             the nested iris/cornea shell), plus any component of an eye part kind
//             lying within the globe (every vertex closer to the centre than the
//             radius + 2 mm, e.g. a separate pupil disc or corneal cap), and any
//             unnamed piece round about its own axis through the centre in the
//             front of the globe (every vertex 0.3 radius to radius + 2 mm from
//             the centre, within 45° of the axis, and its widest angle from the
//             axis the same within 20 % in each of 12 sectors of azimuth: an
//             iris disc or cone, a pupil disc, a corneal cap; tear films and
//             occlusion shells follow the elongated lid opening and are not).
//   welded    a component that is not a shell itself but holds an edge-connected
//             piece that is a whole shell (a globe joined to the skin through
//             shared vertices or a bridging triangle), while the rest reaches
//             farther than twice its radius from its centre: refused, rather
//             than rigging a smaller nested shell as the eye. The side is the
//             shell's, relative to the centroid of the component it is joined to.
// The two eyeballs with most vertices are kept; the one with larger x is the left
// eye (+X is the head's own left).
//   centre, radius_mm   the sphere fit of the eyeball's largest shell (the sclera):
//                       of its half behind the centre when it reaches 120° or
//                       more from the line of sight, else (a front cap) of its
//                       band beyond 50° from it, clear of the cornea
//   primary_direction   from the centre toward the centroid of the iris / cornea /
//                       pupil: vertices of those part kinds if any, else the other
//                       shells of the eyeball; +Z when neither exists
//   up                  +Y made orthogonal to primary_direction
//   vertices            every vertex of the eyeball's components (sorted)
// The cornea parameters keep their anatomical defaults. Input in millimetres.
#pragma once

#include <array>
#include <vector>

#include "palpebra/error.hpp"
#include "palpebra/eyes/eyeball.hpp"
#include "palpebra/geometry/mesh.hpp"

namespace palpebra {

// Result indexed by Side: [0] left (+X), [1] right. Errors:
//   "no eyeball found: expected two separate, near-spherical parts"
//   "found one eye: expected two separate, near-spherical parts"
//   "the left eye is not separate from the skin: its globe (a near-spherical
//    shell, centre (x, y, z) mm, radius r mm) shares vertices with it[; the right
//    eye ...]; expected each eyeball to be a separate part"
Result<std::array<Eyeball, 2>> detect_eyeballs(const Mesh& mesh);

// How far a piece reaches around `centre` from its own axis (the mean unit
// direction to its points): the smallest, over 12 sectors of azimuth about the
// axis, of the largest angle from it (radians). A sphere cut at its equator
// reaches 90° (π/2), one cut behind it more; a whole sphere, π. 0 for fewer
// than 4 points or a piece with no axis.
float front_cap_reach(const std::vector<Vec3>& points, const Vec3& centre);
// Pieces that reach this far are front caps (80°: a sphere cut at its
// equator, less the row of triangles the cut removes).
inline constexpr float kFrontCapReach = 1.396f;

}  // namespace palpebra
