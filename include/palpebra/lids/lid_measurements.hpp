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
  double min_clearance_mm = 0;        // smallest signed distance skin-to-globe over the lid region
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
