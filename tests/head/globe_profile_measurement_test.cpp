// Measuring a globe's radial profile from its mesh
// (palpebra/auto_rig/globe_profile_measurement.hpp): on the built-in head, whose
// globe is exactly the sclera sphere joined with the corneal cap, the measured
// profile reproduces that model within the mesh's tessellation error; on a
// globe that is not axisymmetric the profile contains the whole shell.
#include <gtest/gtest.h>

#include <cmath>

#include "palpebra/eyes/listing.hpp"
#include "palpebra/auto_rig/auto_rig.hpp"
#include "palpebra/builtin_head/builtin_head.hpp"
#include "palpebra/auto_rig/globe_profile_measurement.hpp"

namespace palpebra {
namespace {

const Head& builtin() {
  static const Head h = make_builtin_head();
  return h;
}

Vec3 unit_at(double theta_deg, double phi_deg) {
  const double t = deg_to_rad(theta_deg), f = deg_to_rad(phi_deg);
  return Vec3(float(std::sin(t) * std::cos(f)), float(std::sin(t) * std::sin(f)), float(std::cos(t)));
}

}  // namespace

// The built-in globe is tessellated 48 segments around its axis, 7-9° between
// rings, and a 13° fan around the posterior pole, so its flat triangles lie up
// to 12 mm · (1 − cos 6.5°) ≈ 0.08 mm inside the sphere; at the limbus crease
// the profile's 2° sampling adds up to 0.1 mm. The measured profile lies
// outside the exact model by at most 0.01 mm (the raise that keeps every
// vertex within it), 0.02 mm where it interpolates across that crease.
TEST(GlobeProfileMeasurement, BuiltinGlobeReproducesSphereAndCorneaWithinTessellation) {
  for (const EyeRig& eye : builtin().rig.eyes) {
    const Eyeball& truth = eye.eyeball;
    ASSERT_FALSE(truth.profile.has_value());  // the generator's rig: the exact model
    auto m = measure_globe_profile(builtin().mesh, truth);
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_EQ(m->rays_missed, 0);
    EXPECT_LT(m->max_azimuthal_spread_mm, 0.08f);  // a globe of revolution
    Eyeball measured = truth;
    measured.profile = m->profile;
    const double limbus_deg = rad_to_deg(std::asin(0.5 * truth.cornea_diameter_mm / truth.radius_mm));
    double worst = 0;
    for (const Vec3& g : {Vec3(Vec3::UnitZ()), gaze_direction(30, 0), gaze_direction(-20, -35)}) {
      const Quat q = listing_rotation(truth.primary_direction, g);
      const EyeballSurface a = eyeball_surface(truth, g), b = eyeball_surface(measured, g);
      for (double theta = 0; theta <= 180; theta += 0.7)
        for (double phi = 0; phi < 360; phi += 30) {
          const Vec3 d = q * unit_at(theta, phi);
          const double err = b.radius_along(d) - a.radius_along(d);
          const bool crease = std::abs(theta - limbus_deg) < 3;
          EXPECT_LE(std::abs(err), crease ? 0.1 : 0.08) << "theta " << theta << " phi " << phi;
          EXPECT_LE(err, crease ? 0.02 : 0.01) << "theta " << theta;  // raised to hold every vertex
          worst = std::max(worst, std::abs(err));
        }
    }
    std::printf("[built-in %s eye] measured profile vs sphere + cornea: worst %.3f mm\n", side_name(truth.side), worst);
    EXPECT_NEAR(measured.apex_distance_mm(), truth.apex_distance_mm(), 0.01f);
  }
}

// The auto-rig measures the profile of every head it rigs: the built-in head's
// auto-rig carries the same globe as its ground truth, within tessellation.
TEST(GlobeProfileMeasurement, AutoRigOfTheBuiltinHeadCarriesTheMeasuredGlobe) {
  RigReport report;
  auto rig = auto_rig(builtin().mesh, &report);
  ASSERT_TRUE(rig.ok()) << rig.error().message;
  for (int e = 0; e < 2; ++e) {
    const Eyeball& found = rig->eyes[e].eyeball;
    const Eyeball& truth = builtin().rig.eyes[e].eyeball;
    ASSERT_TRUE(found.profile.has_value());
    EXPECT_LT((found.centre - truth.centre).norm(), 0.1f);
    EXPECT_NEAR(found.apex_distance_mm(), truth.apex_distance_mm(), 0.05f);
    EXPECT_NEAR(found.profile->min_radius_mm(), truth.radius_mm, 0.08f);
    EXPECT_NEAR(report.eyes[e].globe_apex_mm, truth.apex_distance_mm(), 0.05f);
    EXPECT_LT(report.eyes[e].globe_azimuthal_spread_mm, 0.08f);
  }
}

// A globe that is not axisymmetric (an ellipsoid, 13 × 12 × 12 mm): each
// sample is the largest of its azimuths, so every shell vertex lies within the
// profile, and the profile is no bigger than the ellipsoid's largest radius.
TEST(GlobeProfileMeasurement, ProfileContainsAShellThatIsNotAxisymmetric) {
  Mesh m;
  const uint16_t part = m.add_part("sclera", PartKind::sclera);
  Eyeball e;
  e.centre = Vec3(30, 35, 80);
  const int rings = 40, segs = 64;
  auto at = [&](double th, double ph) -> Vec3 {
    const Vec3 d = unit_at(th, ph);
    return e.centre + Vec3(13.f * d.x(), 12.f * d.y(), 12.f * d.z());
  };
  m.positions.push_back(at(0, 0));
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < segs; ++j) m.positions.push_back(at(180.0 * i / rings, 360.0 * j / segs));
  m.positions.push_back(at(180, 0));
  const uint32_t south = uint32_t(m.positions.size() - 1);
  auto ring = [&](int i, int j) { return uint32_t(1 + (i - 1) * segs + (j % segs)); };
  for (int j = 0; j < segs; ++j) m.triangles.push_back({0, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i + 1 < rings; ++i)
    for (int j = 0; j < segs; ++j) {
      m.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  for (int j = 0; j < segs; ++j) m.triangles.push_back({ring(rings - 1, j + 1), ring(rings - 1, j), south});
  m.triangle_part.assign(m.triangles.size(), part);
  for (uint32_t v = 0; v < m.positions.size(); ++v) e.vertices.push_back(v);
  auto r = measure_globe_profile(m, e);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_GT(r->max_azimuthal_spread_mm, 0.9f);  // 13 vs 12 mm at the equator
  e.profile = r->profile;
  const EyeballSurface s = eyeball_surface(e, e.primary_direction);
  for (const Vec3& p : m.positions) {
    const Vec3 q = p - e.centre;
    EXPECT_LE(q.norm(), s.radius_along(q.normalized()) + 0.02f);
  }
  EXPECT_LE(e.profile->max_radius_mm(), 13.f + 0.01f);
  EXPECT_NEAR(e.profile->radius_mm.front(), 12.f, 1e-3f);  // the poles are 12 mm out
}

TEST(GlobeProfileMeasurement, AnEyeballWithoutTrianglesIsAnError) {
  Mesh m;
  m.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  Eyeball e;
  e.vertices = {0, 1, 2};
  auto r = measure_globe_profile(m, e);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("the eyeball has no triangles"), std::string::npos) << r.error().message;
}

}  // namespace palpebra
