// palpebra/eyes/eyeball.hpp: the globe, its cornea, and the surface the lids rest on.
//
// The eyeball is a sclera sphere (centre, radius) joined with a corneal cap: a
// smaller sphere of radius cornea_radius_mm cut by the plane where it meets the
// sclera, whose base (the limbus) is cornea_diameter_mm across. The cap's height
// above that plane is derived from the two. The union is the body that no lid
// vertex may enter.
//
// A scanned globe is often neither (ICT-FaceKit: a 15.2 mm posterior sphere, an
// equator up to 0.4 mm off it, a cornea bulging to 17.9 mm). Such an eyeball
// carries a measured GlobeProfile instead: the surface's distance from the
// centre as a function of the angle from the optical axis. Either way the body
// is star-shaped about the centre (the eye's centre of rotation) and turns with
// the eye: the optical axis follows the Listing rotation that carries the
// primary direction to the line of sight (listing.hpp).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "palpebra/geometry/vec.hpp"

namespace palpebra {

// The measured surface of a globe that is not a sphere with a corneal cap:
// radius_mm[i] is the distance from the eyeball centre to the outermost surface
// (any of its shells) along rays at angle θ from the optical axis with
// sin(θ/2) = i / (kSamples − 1): [0] is the corneal apex, [kSamples − 1] the
// posterior pole. It is axisymmetric about the optical axis; between samples the
// radius is linear in sin(θ/2) (half the chord between the ray and the axis), so
// the front of the globe, where the cornea is, is sampled densest (2° apart).
struct GlobeProfile {
  static constexpr int kSamples = 65;
  std::array<float, kSamples> radius_mm{};
  float max_radius_mm() const { return *std::max_element(radius_mm.begin(), radius_mm.end()); }
  float min_radius_mm() const { return *std::min_element(radius_mm.begin(), radius_mm.end()); }
  // Radius along a unit direction whose angle θ from the optical axis has
  // half-chord t = sin(θ/2) in [0, 1].
  float at_half_chord(float t) const {
    const float x = std::clamp(t, 0.f, 1.f) * float(kSamples - 1);
    const int i = std::min(int(x), kSamples - 2);
    const float f = x - float(i);
    return radius_mm[size_t(i)] + f * (radius_mm[size_t(i) + 1] - radius_mm[size_t(i)]);
  }
};

struct Eyeball {
  Side side = Side::left;
  Vec3 centre = Vec3::Zero();          // mm, head frame
  float radius_mm = 12.0f;             // sclera sphere (Bekerman et al. 2014)
  float cornea_radius_mm = 7.8f;       // radius of curvature of the cornea
  float cornea_diameter_mm = 11.5f;    // limbus diameter
  Vec3 primary_direction = Vec3::UnitZ();  // line of sight in primary position (unit)
  Vec3 up = Vec3::UnitY();             // the eye's up in primary position, orthogonal to it
  // Where the globe's own iris points in primary position (unit). Scanned eyes
  // are often modelled turned out a few degrees from the line of sight (ICT-
  // FaceKit: 6.9°, through its pupil hole); the renderer draws the iris along
  // this axis, turned with the eye. Equal to primary_direction for the built-in head.
  Vec3 optical_axis = Vec3::UnitZ();
  std::vector<uint32_t> vertices;      // mesh vertices that move rigidly with the globe
  // The measured surface about centre and optical_axis (scanned heads, from the
  // auto-rig). Without it the surface is the sclera sphere joined with the
  // corneal cap; with it radius_mm and the cornea parameters describe the
  // anatomy (posterior sphere, limbus) but not the surface.
  std::optional<GlobeProfile> profile;

  // Height of the corneal cap above its base plane (sphere-and-cap model).
  float cornea_height_mm() const;
  // Distance from the eyeball centre to the limbus plane (sphere-and-cap model).
  float limbus_depth_mm() const;
  // Distance from the eyeball centre to the corneal apex (the profile's first
  // sample when measured).
  float apex_distance_mm() const;
  // Largest minus smallest distance from the centre to the surface: how far the
  // surface under a fixed point can move as the eye turns (the cornea's bulge).
  float surface_relief_mm() const;
};

// Two eyes of an average adult without a head around them: 63 mm apart
// (interpupillary distance), centres at (±31.5, 0, 0), looking along +Z, the
// anatomical defaults otherwise. For behaviour and tests that need only eyes.
std::array<Eyeball, 2> average_adult_eyes();

// Where the globe's optical axis points when its line of sight is
// `gaze_direction` (unit): the rest optical axis turned by the Listing rotation
// from the primary direction to the gaze (eye_pose.hpp turns the globe's
// vertices by the same rotation). Equal to the gaze when the optical axis is the
// primary direction.
Vec3 turned_optical_axis(const Eyeball& eye, const Vec3& gaze_direction);

// Signed distance from p to the eyeball surface when the line of sight is
// `gaze_direction` (unit). Negative inside.
// Sphere-and-cap model: the cap is exact where it lies outside the sphere; the
// union is taken as the minimum of the two signed distances, which is exact
// outside the body and a lower bound on depth inside it.
// Measured profile: the radial gap |p − c| − radius_along(p − c), whose sign is
// exact (the body is star-shaped about c) and which equals the distance where
// the surface is normal to the ray (the corneal apex, the posterior sphere).
float eyeball_signed_distance(const Eyeball& eye, const Vec3& gaze_direction, const Vec3& p);

// Distance from the eyeball centre to its surface along unit direction `dir`,
// for the line of sight `gaze_direction`.
float eyeball_surface_radius(const Eyeball& eye, const Vec3& gaze_direction, const Vec3& dir);

// The same surface radius for many rays under one gaze, with the per-eye
// constants computed once (eyelid engine's inner loop):
//   const EyeballSurface s = eyeball_surface(eye, gaze);  ...  s.radius_along(dir)
// gives exactly eyeball_surface_radius(eye, gaze, dir). Self-contained (the
// profile is copied in, no allocation); radius_along is a constant-time
// lookup: one dot product and one square root.
struct EyeballSurface {
  float radius_mm = 0;         // sclera sphere
  float cornea_offset_mm = 0;  // centre -> corneal sphere's centre, along the axis
  float cornea_radius_mm = 0;
  Vec3 gaze = Vec3::UnitZ();   // the line of sight
  Vec3 axis = Vec3::UnitZ();   // the optical axis, turned with the eye
  bool measured = false;       // profile holds the surface
  GlobeProfile profile;
  float radius_along(const Vec3& dir) const {
    const float c = dir.dot(axis);
    if (measured) return profile.at_half_chord(std::sqrt(std::max(0.f, 0.5f * (1.f - c))));
    // Ray c + t·dir against the corneal sphere centred at c + o·axis.
    const float o = cornea_offset_mm;
    const float b = o * c;
    const float disc = b * b - o * o + cornea_radius_mm * cornea_radius_mm;
    const float t_cornea = disc >= 0 ? b + std::sqrt(disc) : 0.f;
    return std::max(radius_mm, t_cornea);
  }
  // eyeball_signed_distance of the point centre + q.
  float signed_distance(const Vec3& q) const {
    const float r = q.norm();
    if (measured) return r > 0 ? r - radius_along(q / r) : -profile.min_radius_mm();
    return std::min(r - radius_mm, (q - cornea_offset_mm * axis).norm() - cornea_radius_mm);
  }
};
EyeballSurface eyeball_surface(const Eyeball& eye, const Vec3& gaze_direction);
// The same with the eye's Listing rotation to that gaze already computed
// (eye_turn, eye_pose.hpp), so a frame computes it once per eye.
EyeballSurface eyeball_surface(const Eyeball& eye, const Vec3& gaze_direction, const Quat& listing);

}  // namespace palpebra
