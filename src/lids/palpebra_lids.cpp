// The palpebra method: the lids slide over the globe on arcs about its centre.
//
// Each lid-region vertex turns about the eye's horizontal axis through the
// eyeball's centre by the margin's angle (the contraction k, degrees, from the
// gaze table) times its weight: 1 over the tarsal region, a C1 smoothstep down
// to 0 across the band (geodesic distance from the margin along the skin), and
// a taper to 0 at the canthi, which the canthal tendons hold. Rotation about the
// centre keeps every vertex's distance to it, so the lid slides on the sclera
// sphere; lid_globe_contact.cpp then keeps it off the cornea, which turns with
// the eye.
//
// Horizontal gaze (separable from the vertical table): the same lids turn about
// the eye's vertical axis by kHorizontalFollow (0.2, as Blender Rigify's
// face.skin_eye) times the yaw, with the same weights; the cornea's bulge,
// turned with the eye, pushes the lid out where it passes, so the peak of the
// upper lid's arc follows the cornea.
#include <algorithm>
#include <cmath>

#include "lid_engine_data.hpp"

namespace palpebra::detail {

Result<void> setup_palpebra(const Mesh&, const EyeRig&, EyeLids& lids) {
  const LidRegions& R = lids.regions;
  const size_t n = R.vertices.size();
  lids.lift_weight.resize(n);
  lids.turn_weight.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const float w = band_falloff(R.band[i]) * canthal_taper(R.canthal[i]) * arc_arm(lids, i);
    lids.lift_weight[i] = w;
    lids.turn_weight[i] = w;
  }
  return {};
}

void deform_palpebra(const EyeLids& lids, const EyeDrive& drive, const Mesh&, Mesh& out) {
  const LidRegions& R = lids.regions;
  const float yaw = float(deg_to_rad(kHorizontalFollow * drive.angles.yaw_deg));
  const float ku = float(deg_to_rad(drive.k_upper)), kl = float(deg_to_rad(drive.k_lower));
  for (size_t i = 0; i < R.vertices.size(); ++i) {
    const Vec3& l = lids.rest_local[i];
    // Lift: rotation about −x (front moves up for positive angles).
    const float share = R.upper_share[i];
    const float a = (share * ku + (1 - share) * kl) * lids.lift_weight[i];
    const float ca = std::cos(a), sa = std::sin(a);
    const float y = l.y() * ca + l.z() * sa;
    float z = -l.y() * sa + l.z() * ca;
    // Turn: rotation about +y (front moves toward +x for positive yaw).
    const float b = yaw * lids.turn_weight[i];
    const float cb = std::cos(b), sb = std::sin(b);
    const float x = l.x() * cb + z * sb;
    z = -l.x() * sb + z * cb;
    out.positions[R.vertices[i]] = R.frame.to_world(Vec3(x, y, z));
  }
}

void deform_static(const EyeLids& lids, const Mesh& rest, Mesh& out) {
  for (uint32_t v : lids.regions.vertices) out.positions[v] = rest.positions[v];
}

void deform_muscles(const EyeLids& lids, const EyeDrive& drive, const Mesh& rest, Mesh& out) {
  const LidRegions& R = lids.regions;
  for (size_t i = 0; i < R.vertices.size(); ++i) {
    const uint32_t v = R.vertices[i];
    out.positions[v] = rest.positions[v] + float(drive.k_upper) * lids.unit_upper[i] + float(drive.k_lower) * lids.unit_lower[i];
  }
}

}  // namespace palpebra::detail
