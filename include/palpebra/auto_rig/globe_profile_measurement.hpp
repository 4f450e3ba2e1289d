// palpebra/auto_rig/globe_profile_measurement.hpp: measure a scanned globe's shape.
//
// The eyeball's surface as seen from its centre: rays from eye.centre at each
// GlobeProfile sample's angle θ from eye.optical_axis, 48 azimuths around it,
// are cast against the triangles of the eyeball's own vertices (every shell:
// sclera, iris, cornea), and the farthest hit along each ray is the surface
// there. The sample is the largest of its azimuths, so the axisymmetric profile
// contains the whole measured globe: skin that clears the profile clears the
// scan's own eyeball. Rays that hit nothing (holes) are skipped; a sample none
// of whose rays hits takes the larger radius of its nearest measured
// neighbours. Last, where a vertex of the eyeball stands out of the profile
// between two samples, both are raised by that much: every vertex lies within.
#pragma once

#include "palpebra/error.hpp"
#include "palpebra/eyes/eyeball.hpp"
#include "palpebra/geometry/mesh.hpp"

namespace palpebra {

// How far the globe's surface departs from being axisymmetric about the
// optical axis: per profile sample, the largest minus the smallest radius over
// its azimuths (mm). 0 for a globe of revolution, up to 0.8 mm for ICT-FaceKit.
struct GlobeProfileMeasurement {
  GlobeProfile profile;
  float max_azimuthal_spread_mm = 0;  // over all samples
  int rays_cast = 0, rays_missed = 0;
  int samples_raised = 0;  // times a vertex between sampled rays raised two samples
};

// Errors: "globe profile: the eyeball has no triangles" when none of the mesh's
// triangles is made of eye.vertices; "globe profile: no ray from the centre
// hits the eyeball" when the centre lies outside every shell.
Result<GlobeProfileMeasurement> measure_globe_profile(const Mesh& mesh, const Eyeball& eye);

}  // namespace palpebra
