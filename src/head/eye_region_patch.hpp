// src/head/eye_region_patch.hpp: the fine skin patch around one lid opening (internal).
//
// Concentric rings of a constant count of spokes around the palpebral fissure.
// From the patch's open inner boundary outward the rings are:
//   conjunctiva     on the globe (clearance kLidClearanceMm), from a few mm under
//                   the lid (the open inner boundary) to the posterior margin
//   margin face     the lid's free edge, kMarginThicknessMm across, from the
//                   posterior margin (the row touching the globe) to the anterior
//                   margin (where the lashes would sit)
//   lid skin        a shell around the globe, its thickness growing away from the
//                   margin, with the upper lid crease (a groove under a fold),
//                   blended into the face surface (head_surface.hpp)
//   coarsening band rings of 1/2 and 1/4 the spoke count on the face surface,
//                   for stitching to the coarse head grid
// Spoke 0 is the medial canthus; spokes 0..h run along the upper margin to the
// lateral canthus (h = 56 % of the spokes, as the upper lid region is the larger),
// h..n back along the lower margin.
#pragma once

#include <cstdint>
#include <vector>

#include "palpebra/eyes/eyeball.hpp"
#include "palpebra/geometry/mesh.hpp"

namespace palpebra::detail {

inline constexpr float kLidClearanceMm = 0.05f;   // conjunctiva to globe at rest
inline constexpr float kMarginThicknessMm = 2.0f; // posterior to anterior margin

struct EyeRegionPatch {
  std::vector<Vec3> positions;      // head frame, mm
  std::vector<Triangle> triangles;  // counter-clockwise seen from outside the skin
  // Posterior margin rows, medial canthus -> lateral canthus, sharing both ends.
  std::vector<uint32_t> upper_margin, lower_margin;
  std::vector<uint32_t> upper_crease;  // crease row, medial -> lateral
  // The outermost ring, counter-clockwise seen from outside (as the patch's own
  // triangles run along it).
  std::vector<uint32_t> outer_ring;
  int spokes = 0;  // vertices per fine ring
  int rings = 0;   // fine rings
};

// The patch around the LEFT eye (`eye.side` must be left: lateral is +X). The
// right eye's patch is its mirror image. lid_edge_mm bounds the edge length in
// the lid region (rings and spokes are spaced at 0.8·lid_edge_mm so that quad
// diagonals stay under about 1.15·lid_edge_mm).
EyeRegionPatch make_eye_region_patch(const Eyeball& eye, float lid_edge_mm);

}  // namespace palpebra::detail
