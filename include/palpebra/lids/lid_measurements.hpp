// palpebra/lids/lid_measurements.hpp: the numbers `pose --json` reports per eye.
#pragma once

#include <cstdint>
#include <vector>

#include "palpebra/eyes/gaze.hpp"
#include "palpebra/head/head_rig.hpp"

namespace palpebra {

struct EyeMeasurement {
  double yaw_deg = 0, pitch_deg = 0;  // the applied rotation
  // The margin midpoints are taken on the visible lid edge (EyeRig::visible_margin);
  // margin_loop says which loop that was: "visible" or "boundary".
  double upper_lid_mm = 0;            // Y displacement of the upper margin midpoint from rest
  double lower_lid_mm = 0;            // Y displacement of the lower margin midpoint from rest
  double aperture_mm = 0;             // vertical distance between those two points now
  double fissure_width_mm = 0;        // medial to lateral canthus
  // Smallest signed distance skin-to-globe over the lid region, measured from
  // each vertex's rest depth where the skin starts inside the globe:
  // min over v of d_now(v) − min(0, d_rest(v)). 0 at rest on a head whose skin
  // touches or enters its globe; negative only where skin goes deeper than it rests.
  double min_clearance_mm = 0;
  const char* margin_loop = "boundary";  // the loop the midpoints lie on
};

// The skin vertices whose clearance is measured: skin (not eyeball, not lashes)
// within `reach_mm` of the globe's surface at rest. They are the vertices that
// could touch or enter the eye.
std::vector<uint32_t> clearance_vertices(const Mesh& rest, const EyeRig& eye, float reach_mm = 6.0f);

// Measures one eye of `posed` against `rest`, its eye rotated by `applied`.
EyeMeasurement measure_eye(const Mesh& rest, const Mesh& posed, const EyeRig& eye, const EyeAngles& applied,
                           const std::vector<uint32_t>& clearance_set);

}  // namespace palpebra
