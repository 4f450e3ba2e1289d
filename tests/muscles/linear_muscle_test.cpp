// Waters' linear muscle: thesis eqs. 3.1-3.4.
#include "palpebra/muscles/linear_muscle.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace palpebra;

namespace {
LinearMuscle straight_muscle() {
  LinearMuscle m;
  m.attachment = Vec3(0, 0, 0);
  m.insertion = Vec3(0, 0, 10);
  m.zone_deg = 40;
  m.falloff_start_mm = 10;
  m.falloff_finish_mm = 16;
  return m;
}
}  // namespace

TEST(LinearMuscle, VertexAtRsOnTheAxisGetsFullWeight_eq3_2_eq3_3) {
  const LinearMuscle m = straight_muscle();
  EXPECT_NEAR(m.radial_weight(Vec3(0, 0, 10)), 1.0, 1e-9);   // D = Rs -> r = 1
  EXPECT_NEAR(m.angular_weight(Vec3(0, 0, 10)), 1.0, 1e-9);  // alpha = 0 -> a = 1
  EXPECT_NEAR(m.radial_weight(Vec3(0, 0, 16)), 0.0, 1e-9);   // D = Rf -> r = 0
  EXPECT_NEAR(m.radial_weight(Vec3(0, 0, 20)), 0.0, 1e-9);   // beyond Rf
  EXPECT_NEAR(m.radial_weight(Vec3(0, 0, 5)), std::cos(0.5 * kPi / 2), 1e-6);   // D < Rs branch
  EXPECT_NEAR(m.radial_weight(Vec3(0, 0, 13)), std::cos(0.5 * kPi / 2), 1e-6);  // Rs < D < Rf branch
}

TEST(LinearMuscle, ZoneEdgeGivesZeroAngularWeight_eq3_2) {
  const LinearMuscle m = straight_muscle();
  const double omega = deg_to_rad(40);
  const Vec3 edge(float(10 * std::sin(omega)), 0, float(10 * std::cos(omega)));
  EXPECT_NEAR(m.angular_weight(edge), 0.0, 1e-5);
  const double half = deg_to_rad(20);
  const Vec3 mid(float(10 * std::sin(half)), 0, float(10 * std::cos(half)));
  EXPECT_NEAR(m.angular_weight(mid), std::cos(0.5 * kPi / 2), 1e-5);
  const double out = deg_to_rad(45);
  EXPECT_EQ(m.angular_weight(Vec3(float(std::sin(out)), 0, float(std::cos(out)))), 0.0);
}

TEST(LinearMuscle, WatersCosineOptionUsesCosAlpha_Waters1987) {
  LinearMuscle m = straight_muscle();
  m.angular = AngularFalloff::waters_cos;
  const double a = deg_to_rad(30);
  EXPECT_NEAR(m.angular_weight(Vec3(float(std::sin(a)), 0, float(std::cos(a)))), std::cos(a), 1e-5);
  EXPECT_EQ(m.angular_weight(Vec3(1, 0, 0.1f)), 0.0);  // outside the zone
}

TEST(LinearMuscle, DisplacementPointsTowardAttachment_eq3_1) {
  const LinearMuscle m = straight_muscle();
  const Vec3 p(1, 0.5f, 11);
  const Vec3 d = m.displacement(p, 2.0);
  const Vec3 to_v1 = (m.attachment - p).normalized();
  EXPECT_NEAR(d.normalized().dot(to_v1), 1.0, 1e-6);
  EXPECT_NEAR(d.norm(), 2.0 * m.weight(p), 1e-5);
  EXPECT_LT(m.displacement(p, -2.0).dot(to_v1), 0);  // negative k pushes away
}

TEST(LinearMuscle, InverseThenForwardReproducesTargetDistance_eq3_4) {
  const LinearMuscle m = straight_muscle();
  const Vec3 target(2, -1, 12);
  auto k = linear_muscle_contraction_for(m, target, 1.7);
  ASSERT_TRUE(k.ok()) << k.error().message;
  EXPECT_NEAR(m.displacement(target, *k).norm(), 1.7, 1e-5);
  EXPECT_FALSE(linear_muscle_contraction_for(m, Vec3(0, 0, 30), 1.0).ok());  // beyond Rf: a·r = 0
}

TEST(LinearMuscle, ValidationRejectsBadParameters) {
  LinearMuscle m = straight_muscle();
  EXPECT_TRUE(error_message(validate_linear_muscle(m)).empty());
  m.falloff_finish_mm = 5;
  EXPECT_NE(error_message(validate_linear_muscle(m)).find("Rf"), std::string::npos);
  m = straight_muscle();
  m.zone_deg = 120;
  EXPECT_NE(error_message(validate_linear_muscle(m)).find("zone_deg"), std::string::npos);
}
