// palpebra/lids/seam_measurement.hpp: how the lids meet, measured on a posed head.
//
// Per eye, in the eye's frame (lid_regions.hpp's EyeFrame: origin the globe's
// centre, y its up, z its primary direction), on the visible lid edge
// (EyeRig::visible_margin):
//   - margin gap: the upper edge's height (y) minus the lower edge's, at
//     kSeamSamples points evenly spaced between the canthi (the canthi
//     themselves excluded); negative where the upper edge passes below the
//     lower one. Where a row crosses a sample's x more than once, the upper
//     row's lowest and the lower row's highest crossing count.
//   - overhang: how far upper-lid skin hangs below the seam, along the globe:
//     for each upper-lid skin vertex between the canthi, r·(φ_seam − φ) when
//     positive, with φ = atan2(y, z) its elevation about the eye's horizontal
//     axis, r its distance from the centre, and φ_seam the lower edge's
//     elevation at the vertex's x (the seam, once closed), counting the vertices in front of
//     the lower lid: at least as far from the centre as the lower edge there
//     (the upper lid's posterior margin, hidden behind the lower lid, does not
//     count). 0 when the eye is open.
//   - standoff: how far the lid skin stands off the globe beyond its rest
//     thickness: the largest increase, from rest, of a lid vertex's radial
//     clearance over the globe turned to the gaze (eyeball_surface), over the
//     lid (tarsal) regions of both lids between the canthi; skin the head puts
//     inside the globe at rest counts from the surface (clearance 0). 0 at rest.
// The overhang and standoff count vertices in front of the eye's centre (z > 0
// at rest).
// Pure computation; the probe (which vertices, their rest values) is built
// once per head.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "palpebra/error.hpp"
#include "palpebra/eyes/gaze.hpp"
#include "palpebra/head/head_rig.hpp"
#include "palpebra/lids/lid_regions.hpp"

namespace palpebra {

constexpr int kSeamSamples = 25;  // gap samples between the canthi (at least 21)

struct SeamMeasurement {
  double gap_min_mm = 0, gap_max_mm = 0;  // over the samples that both rows span
  int gap_samples = 0;                    // how many did
  double overhang_mm = 0;
  double standoff_mm = 0;
};

// One eye's vertices and rest values for measure_seam.
struct SeamProbe {
  EyeFrame frame;
  std::vector<uint32_t> upper_skin;   // upper-lid skin between the canthi (overhang)
  std::vector<uint32_t> lid;          // both lids' tarsal regions between the canthi (standoff)
  std::vector<float> lid_rest_clearance_mm;
};

// Builds both eyes' probes from the head's lid regions (build_lid_regions).
Result<std::array<SeamProbe, 2>> make_seam_probes(const Head& head);

// Measures one eye of `posed` (the head's topology), the eye turned by `applied`.
SeamMeasurement measure_seam(const SeamProbe& probe, const Mesh& posed, const EyeRig& eye, const EyeAngles& applied);

}  // namespace palpebra
