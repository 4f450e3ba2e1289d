// palpebra/lids/lid_regions.hpp: the lid regions and falloff bands of one eye,
// derived from any rigged head by geometry.
//
// From the rig's eyeball and lid margins alone, every skin vertex near an eye
// gets:
//   - its geodesic distance along the skin (mesh edges) to the upper and to the
//     lower margin, and the lid side it belongs to (the nearer margin);
//   - a band coordinate s = (d − H)/B: s <= 0 inside the lid (tarsal) region of
//     height H, 0 < s < 1 across the falloff band of width B, s >= 1 beyond. The
//     distance runs along the surface, so a band stops at the nose and the brow
//     instead of cutting across them;
//   - a canthal coordinate u in [0, 1]: its position between the medial (0) and
//     lateral (1) canthus along the eye's horizontal axis;
//   - its rest clearance to the globe, measured along the ray from the eye's
//     centre (radial clearance).
//
// Eye frame: origin the eyeball centre, z its primary direction, y its up, x =
// y × z. Elevation of a point is atan2(y, z) in that frame: the angle a point has
// turned through about the eye's horizontal axis.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "palpebra/error.hpp"
#include "palpebra/geometry/frame.hpp"
#include "palpebra/head/head_rig.hpp"

namespace palpebra {

// An eye's frame: origin at the eye's centre (geometry/frame.hpp).
using EyeFrame = Frame;
EyeFrame eye_frame_of(const Eyeball& eye);

// Where a canthal coordinate u falls on a margin: between margin vertices a and b.
struct MarginLerp {
  uint32_t a = 0, b = 0;  // mesh vertex indices
  float t = 0;            // (1 − t)·P[a] + t·P[b]
};

struct LidRegionOptions {
  float upper_region_mm = 8.0f;  // upper tarsal region height along the skin (used when the rig has no crease row)
  float lower_region_mm = 4.5f;  // lower tarsal region height
  float upper_band_mm = 10.0f;   // falloff band beyond the upper region
  float lower_band_mm = 8.0f;    // falloff band beyond the lower region
  float reach_mm = 25.0f;        // farthest geodesic distance considered
  float contact_reach_mm = 1.5f; // skin with less rest clearance is always included (for globe contact)
};

struct LidRegions {
  EyeFrame frame;
  std::vector<uint32_t> vertices;     // skin vertices of this eye, sorted; the arrays below are per entry
  std::vector<uint8_t> upper;         // 1: upper lid side, 0: lower lid side
  std::vector<float> distance_mm;     // geodesic distance to the own side's margin (+inf when unreachable)
  std::vector<float> upper_share;     // 1 well on the upper side, 0 well on the lower, smooth where the
                                      // sides meet beyond the canthi: smoothstep of d_lower/(d_upper + d_lower)
  std::vector<float> band;            // s = (d − H)/B
  std::vector<float> canthal;         // u in [0, 1], medial -> lateral
  std::vector<float> rest_clearance_mm;
  std::vector<MarginLerp> on_upper;   // the upper margin at this vertex's u
  std::vector<MarginLerp> on_lower;   // the lower margin at this vertex's u
  // The visible lid edge (EyeRig::visible_margin): the geodesic distance to
  // the own side's edge, and each edge at this vertex's u. Where the rig's
  // margins are the visible edge these equal distance_mm, on_upper, on_lower.
  std::vector<float> edge_distance_mm;
  std::vector<MarginLerp> edge_upper, edge_lower;
  std::vector<float> edge_share;  // upper_share from the distances to the two visible edges
  float upper_region_mm = 0, lower_region_mm = 0, upper_band_mm = 0, lower_band_mm = 0;
  float medial_sign = 1;  // sign of the medial canthus's local x (the nasal direction along the eye's x)
};

// Derives both eyes' regions. A vertex near both eyes goes to the eye whose
// margins are geodesically nearer. Errors when a rig's margins are too short,
// do not share their canthi, or reach no skin.
Result<std::array<LidRegions, 2>> build_lid_regions(const Head& head, const LidRegionOptions& options = {});

// Canthal taper: 0 at the canthi (held by the canthal tendons), 1 over the
// middle of the lid, C1-smooth in between.
float canthal_taper(float u);
// Smooth falloff for band coordinate s: 1 for s <= 0, 0 for s >= 1, C1 smoothstep between.
float band_falloff(float s);

}  // namespace palpebra
