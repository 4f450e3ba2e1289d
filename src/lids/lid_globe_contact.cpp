// Keeping the lid skin on, never in, the globe.
//
// The eyeball is the sclera sphere joined with the corneal ball, or a scan's
// measured profile, turned with the eye (eyeball.hpp). The body is star-shaped
// about the eye's centre, so a point lies outside it exactly when its distance
// from the centre is at least the surface's radius along the same ray. Each lid
// vertex keeps at least its rest (radial) clearance c0: where the turned cornea
// would bring the surface closer, the vertex is pushed out along its ray to
// surface + c0 (+ 30 nm against rounding, contact_keep_mm). Inner (posterior) lid vertices therefore stay
// in contact with the globe, and outer ones move by the same amount, so the lid
// keeps its thickness as the cornea passes beneath it. Skin that the head
// itself puts inside the globe at rest (c0 < 0; ICT-FaceKit's lid rims and the
// socket lining behind them, up to 2.2 mm against the measured globe) keeps its
// own rest depth: it is never pushed out at rest (a user's neutral face comes
// back as they made it) and never goes deeper than it rests, the same rule
// measured by min_clearance_mm (lid_measurements.hpp) and the penetration grid.
// The push fades out for skin whose rest
// clearance exceeds 3–5 mm (skin that far from the globe is not lid resting on
// it; the surface's relief, the cornea's bulge, is about 1 mm for the built-in
// globe and 2.7 mm for ICT's, so such skin is never reached by it under
// rotations about the centre).
#include <algorithm>
#include <cmath>

#include "lid_engine_data.hpp"

namespace palpebra::detail {

void keep_lid_on_globe(const EyeLids& lids, const Vec3& gaze, double strength, double blink, Mesh& out) {
  const LidRegions& R = lids.regions;
  const Eyeball& eye = lids.eyeball;
  const EyeballSurface surface = eyeball_surface(eye, gaze);  // per-eye constants, once per frame
  for (size_t i = 0; i < R.vertices.size(); ++i) {
    const float w = float(strength) * lids.contact_weight[i];
    if (w <= 0) continue;
    const uint32_t v = R.vertices[i];
    const Vec3 q = out.positions[v] - eye.centre;
    const float r = q.norm();
    if (r <= 1e-6f) continue;
    const Vec3 dir = q / r;
    // In a blink the clearance kept changes by seam_squeeze where the lids
    // meet (blink_closure.cpp: the upper lid pressed, the lower lid lifted).
    const float target =
        surface.radius_along(dir) + contact_keep_mm(R.rest_clearance_mm[i]) + float(blink) * lids.seam_squeeze[i];
    // A closing lid lies on the globe at its own thickness: in a blink, skin
    // that stands off is drawn back in by blink · w (a thesis method's gaze
    // stage moves its lids on straight lines, off the globe looking far up or
    // down, up to 2.1 mm on ICT-FaceKit; a closed lid resting there is the
    // bag). With the eyes open (blink 0) the contact only ever pushes out.
    const float a = r < target ? w : w * float(blink);
    if (a > 0) out.positions[v] = eye.centre + (r + a * (target - r)) * dir;
  }
}

}  // namespace palpebra::detail
