// palpebra/auto_rig/lid_opening_detection.hpp: find each eye's lid margins on a mesh.
//
// The lid opening is the skin's boundary loop around an eye: the loop whose
// vertices lie nearest the globe, in front of its centre. When the lids carry an
// inner surface on the globe (the boundary is then the fornix, under the lids),
// the margin is the last ring outward from the boundary that still rests on the
// globe: the posterior lid margin. The canthi are the
// loop's extreme points along the eye's horizontal axis (medial = toward the
// other eye); the two arcs between them are the upper and lower margins.
//
// The visible lid edge is searched on the margin loop and up to 8 rings outward
// from it (ring k: the outer boundary of the skin within k edges of the loop).
// With lashes near the eye (parts of kind lashes) it is the lash line: the ring
// nearest the lashes (median distance to the nearest lash vertex). Without,
// it is where the rim turns to face forward: the ring whose outline, seen
// along the line of sight, encloses the least area. ICT-FaceKit: ring 4, where
// the lashes root, 2.3 mm below the boundary loop at the upper lid's middle
// (rest aperture 11.2 mm between the lash lines, 13.4 mm between the loop's
// arcs).
//
// When no skin boundary loop surrounds the eye (the face is closed there: a
// socket cupped inside the globe behind the lids, or a filled opening), the
// skin inside the globe is set aside: triangles whose centroid is more than
// 1 mm inside the globe's measured surface, or inside it while facing its
// centre (cosine below -0.5; triangles wound counter-clockwise seen from
// outside). The opening is then searched for on the largest remaining piece as
// above: the skin nearest the cornea. closed_skin is then true, and the
// detection is less certain: where a lid's rounded edge curls under into a
// socket joined to it there is no sharp line between them, and the loop found
// is the lid's rim, where its skin turns to face the globe (ICT-FaceKit with
// its names stripped: 1-2 rows in front of the M_Face / M_BackHead seam its
// names give, up to 3.6 mm from it at the canthi).
// Errors:
//   "no skin found: expected a part named like 'skin' or 'face'"
//   "no lid opening found around the <side> eye: expected a boundary loop of the
//    skin in front of the eyeball, or skin closing over it (centre ...)"
//   "non-manifold lid region around the <side> eye: ..."
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "palpebra/error.hpp"
#include "palpebra/head/head_rig.hpp"

namespace palpebra {

struct LidOpening {
  std::vector<uint32_t> upper_margin;  // medial canthus ... lateral canthus
  std::vector<uint32_t> lower_margin;  // medial canthus ... lateral canthus
  float mean_clearance_mm = 0;         // mean distance of the loop from the globe surface
  bool closed_skin = false;            // found by the closed-skin fallback (less certain)
  // The visible lid edge when it is a ring outward from the margin loop (see
  // above), medial canthus ... lateral canthus; empty when the margin loop is
  // the visible edge. visible_ring: which ring (edges out from the loop), 0
  // when none.
  std::vector<uint32_t> visible_upper, visible_lower;
  int visible_ring = 0;
};

// Finds the lid opening of `eye` (the other eye gives the medial direction).
// Skin is every triangle of a part of kind skin, or, when no part is marked
// skin, every triangle that uses no eyeball vertex.
Result<LidOpening> detect_lid_opening(const Mesh& mesh, const Eyeball& eye, const Eyeball& other_eye);

}  // namespace palpebra
