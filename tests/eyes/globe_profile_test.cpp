// The measured globe model (eyeball.hpp, GlobeProfile): a radial profile about
// the optical axis, sampled in sin(θ/2), turned with the eye by the Listing
// rotation, and used through the same EyeballSurface interface as the built-in
// sphere-and-cornea globe.
#include <gtest/gtest.h>

#include <cmath>

#include "palpebra/eyes/eye_pose.hpp"
#include "palpebra/eyes/eyeball.hpp"
#include "palpebra/eyes/listing.hpp"

using namespace palpebra;

namespace {
// The sphere-and-cornea surface tabulated exactly at the profile's samples.
GlobeProfile tabulate(const Eyeball& e) {
  GlobeProfile p;
  for (int i = 0; i < GlobeProfile::kSamples; ++i) {
    const double theta = 2 * std::asin(double(i) / (GlobeProfile::kSamples - 1));
    const Vec3 d(0.f, float(std::sin(theta)), float(std::cos(theta)));
    p.radius_mm[size_t(i)] = eyeball_surface_radius(e, Vec3::UnitZ(), d);
  }
  return p;
}
Vec3 unit_at(double theta_deg, double phi_deg) {
  const double t = deg_to_rad(theta_deg), f = deg_to_rad(phi_deg);
  return Vec3(float(std::sin(t) * std::cos(f)), float(std::sin(t) * std::sin(f)), float(std::cos(t)));
}
}  // namespace

// Contract: between samples the radius is linear in the half chord sin(θ/2);
// at the samples it is the sample itself; sample 0 is the apex, the last the
// posterior pole.
TEST(GlobeProfile, SamplesAreAtHalfChordStepsAndInterpolateLinearly) {
  GlobeProfile p;
  for (int i = 0; i < GlobeProfile::kSamples; ++i) p.radius_mm[size_t(i)] = 10.f + 0.1f * float(i);
  EXPECT_FLOAT_EQ(p.at_half_chord(0.f), 10.f);
  EXPECT_FLOAT_EQ(p.at_half_chord(1.f), 10.f + 0.1f * (GlobeProfile::kSamples - 1));
  EXPECT_NEAR(p.at_half_chord(2.5f / (GlobeProfile::kSamples - 1)), 10.25f, 1e-5f);
  EXPECT_FLOAT_EQ(p.at_half_chord(-1.f), 10.f);  // clamped
  EXPECT_FLOAT_EQ(p.at_half_chord(2.f), p.at_half_chord(1.f));
  Eyeball e;
  e.profile = p;
  const EyeballSurface s = eyeball_surface(e, Vec3::UnitZ());
  EXPECT_FLOAT_EQ(s.radius_along(Vec3::UnitZ()), 10.f);                    // apex: θ = 0
  EXPECT_NEAR(s.radius_along(-Vec3::UnitZ()), p.radius_mm.back(), 1e-5f);  // posterior pole
  // θ = 60°: sin 30° = 0.5 -> halfway along the table.
  EXPECT_NEAR(s.radius_along(unit_at(60, 37)), p.at_half_chord(0.5f), 1e-4f);
  EXPECT_NEAR(e.apex_distance_mm(), 10.f, 1e-6f);
  EXPECT_NEAR(e.surface_relief_mm(), 0.1f * (GlobeProfile::kSamples - 1), 1e-4f);
}

// A profile tabulated from the sphere-and-cornea globe reproduces it: exactly
// at the samples, within 0.01 mm away from the limbus (where the two balls meet
// in a crease) and within 0.1 mm at it (2° sample spacing there).
TEST(GlobeProfile, TabulatedSphereAndCorneaReproducesTheAnalyticGlobe) {
  Eyeball analytic;
  Eyeball measured = analytic;
  measured.profile = tabulate(analytic);
  const double limbus_deg = rad_to_deg(std::asin(0.5 * analytic.cornea_diameter_mm / analytic.radius_mm));
  for (double yaw : {0.0, 25.0, -30.0})
    for (double pitch : {0.0, 20.0, -35.0}) {
      const Vec3 g = eye_gaze_direction(analytic, EyeAngles{yaw, pitch});
      const Quat q = listing_rotation(analytic.primary_direction, g);
      const EyeballSurface a = eyeball_surface(analytic, g), m = eyeball_surface(measured, g);
      for (double theta = 0; theta <= 180; theta += 1.3)
        for (double phi = 0; phi < 360; phi += 45) {
          const Vec3 d = q * unit_at(theta, phi);  // θ from the turned optical axis
          const double tol = std::abs(theta - limbus_deg) < 3 ? 0.1 : 0.01;
          EXPECT_NEAR(m.radius_along(d), a.radius_along(d), tol) << "theta " << theta << " gaze " << yaw << "," << pitch;
          // Signed distance: same sign, and the same value along the axis.
          const Vec3 p = 1.05f * a.radius_along(d) * d, inside = 0.95f * a.radius_along(d) * d;
          EXPECT_GT(eyeball_signed_distance(measured, g, analytic.centre + p), 0.f);
          EXPECT_LT(eyeball_signed_distance(measured, g, analytic.centre + inside), 0.f);
        }
      const Vec3 apex = g * (analytic.apex_distance_mm() + 1.f);
      EXPECT_NEAR(eyeball_signed_distance(measured, g, apex), eyeball_signed_distance(analytic, g, apex), 1e-4);
    }
}

// The surface turns with the eye about its optical axis, not its line of
// sight: a globe whose iris points 10° out of the primary direction (as scans
// model it) has its apex along the Listing-turned optical axis at every gaze.
TEST(GlobeProfile, TurnsWithTheEyeAboutItsOpticalAxis) {
  for (bool measured : {false, true}) {
    Eyeball e;
    e.optical_axis = gaze_direction(10, 0);
    if (measured) e.profile = tabulate(Eyeball{});
    for (const EyeAngles a : {EyeAngles{0, 0}, EyeAngles{30, 0}, EyeAngles{-20, 25}, EyeAngles{15, -40}}) {
      const Vec3 g = eye_gaze_direction(e, a);
      const Vec3 axis = eye_rotation(e, a) * e.optical_axis;
      EXPECT_LT((turned_optical_axis(e, g) - axis).norm(), 1e-5f);
      const EyeballSurface s = eyeball_surface(e, g);
      EXPECT_NEAR(s.radius_along(axis), e.apex_distance_mm(), 1e-3) << (measured ? "profile" : "sphere+cornea");
      EXPECT_LT(s.radius_along(g), e.apex_distance_mm() - 0.05f);  // the line of sight is 10° off the apex
    }
  }
}

// EyeballSurface (the engine's per-frame form) gives exactly the free functions.
TEST(GlobeProfile, SurfaceObjectEqualsTheFreeFunctions) {
  Eyeball e;
  e.centre = Vec3(31, 36, 78);
  e.optical_axis = gaze_direction(9.7, 1.3);
  e.profile = tabulate(Eyeball{});
  for (int i = 0; i < GlobeProfile::kSamples; ++i) e.profile->radius_mm[size_t(i)] += 0.3f * std::sin(0.2f * float(i));
  const Vec3 g = gaze_direction(-25, 12);
  const EyeballSurface s = eyeball_surface(e, g);
  for (double theta = 0; theta < 180; theta += 7)
    for (double phi = 0; phi < 360; phi += 60) {
      const Vec3 d = unit_at(theta, phi);
      EXPECT_EQ(s.radius_along(d), eyeball_surface_radius(e, g, d));
      const Vec3 p = e.centre + 17.f * d;
      EXPECT_EQ(s.signed_distance(p - e.centre), eyeball_signed_distance(e, g, p));
      EXPECT_NEAR(eyeball_signed_distance(e, g, p), 17.f - s.radius_along(d), 1e-5f);  // the radial gap
    }
}
