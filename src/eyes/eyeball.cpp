// The eyeball body: sclera sphere joined with the corneal cap.
//
// The cornea is a ball of radius rc whose sphere meets the sclera sphere (radius
// R) on the limbus circle of diameter D. Two spheres meet in one circle, so the
// part of the corneal ball outside the scleral ball lies wholly beyond the limbus
// plane: the eyeball body is exactly the union of the two balls.
//
// A measured GlobeProfile replaces both balls (eyeball.hpp); the cornea, or the
// profile's axis, points along the optical axis turned with the eye.
#include "palpebra/eyes/eyeball.hpp"

#include <algorithm>
#include <cmath>

#include "palpebra/eyes/listing.hpp"

namespace palpebra {

namespace {
float half_limbus(const Eyeball& e) { return 0.5f * e.cornea_diameter_mm; }
// Distance from the eyeball centre to the corneal sphere's centre, along the gaze.
float cornea_centre_offset(const Eyeball& e) {
  const float h = half_limbus(e);
  return e.limbus_depth_mm() - std::sqrt(std::max(0.f, e.cornea_radius_mm * e.cornea_radius_mm - h * h));
}
}  // namespace

float Eyeball::limbus_depth_mm() const {
  const float h = half_limbus(*this);
  return std::sqrt(std::max(0.f, radius_mm * radius_mm - h * h));
}

float Eyeball::cornea_height_mm() const {
  const float h = half_limbus(*this);
  return cornea_radius_mm - std::sqrt(std::max(0.f, cornea_radius_mm * cornea_radius_mm - h * h));
}

float Eyeball::apex_distance_mm() const {
  if (profile) return profile->radius_mm[0];
  return cornea_centre_offset(*this) + cornea_radius_mm;
}

float Eyeball::surface_relief_mm() const {
  if (profile) return profile->max_radius_mm() - profile->min_radius_mm();
  return std::max(0.f, apex_distance_mm() - radius_mm);
}

std::array<Eyeball, 2> average_adult_eyes() {
  std::array<Eyeball, 2> e;
  e[0].side = Side::left;
  e[0].centre = Vec3(31.5f, 0, 0);
  e[1].side = Side::right;
  e[1].centre = Vec3(-31.5f, 0, 0);
  return e;
}

Vec3 turned_optical_axis(const Eyeball& eye, const Vec3& gaze) {
  const Vec3 primary = eye.primary_direction.normalized(), optical = eye.optical_axis.normalized();
  if ((optical - primary).squaredNorm() < 1e-12f) return gaze;
  return (listing_rotation(primary, gaze.normalized()) * optical).normalized();
}

float eyeball_signed_distance(const Eyeball& eye, const Vec3& gaze, const Vec3& p) {
  return eyeball_surface(eye, gaze).signed_distance(p - eye.centre);
}

namespace {
EyeballSurface surface_with_axis(const Eyeball& eye, const Vec3& gaze, const Vec3& axis) {
  EyeballSurface s;
  s.radius_mm = eye.radius_mm;
  s.cornea_offset_mm = cornea_centre_offset(eye);
  s.cornea_radius_mm = eye.cornea_radius_mm;
  s.gaze = gaze;
  s.axis = axis;
  if (eye.profile) {
    s.measured = true;
    s.profile = *eye.profile;
  }
  return s;
}
}  // namespace

EyeballSurface eyeball_surface(const Eyeball& eye, const Vec3& gaze) {
  return surface_with_axis(eye, gaze, turned_optical_axis(eye, gaze));
}

EyeballSurface eyeball_surface(const Eyeball& eye, const Vec3& gaze, const Quat& listing) {
  // turned_optical_axis with the rotation given.
  const Vec3 primary = eye.primary_direction.normalized(), optical = eye.optical_axis.normalized();
  const bool on_axis = (optical - primary).squaredNorm() < 1e-12f;
  return surface_with_axis(eye, gaze, on_axis ? gaze : Vec3((listing * optical).normalized()));
}

float eyeball_surface_radius(const Eyeball& eye, const Vec3& gaze, const Vec3& dir) {
  return eyeball_surface(eye, gaze).radius_along(dir);
}

}  // namespace palpebra
