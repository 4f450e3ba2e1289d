// Waters' elliptical sphincter (orbicularis oculi): f = 1 - sqrt(ly² px² + lx² py²)/(lx ly).
#include "palpebra/muscles/sphincter_muscle.hpp"

#include <gtest/gtest.h>

using namespace palpebra;

namespace {
SphincterMuscle orbicularis() {
  SphincterMuscle s;
  s.centre = Vec3(1, 2, 3);
  s.semi_x_mm = 20;
  s.semi_y_mm = 10;
  s.depth_start_mm = 4;
  s.depth_finish_mm = 8;
  return s;
}
}  // namespace

TEST(SphincterMuscle, WeightIsOneAtCentreZeroOnEllipse) {
  const SphincterMuscle s = orbicularis();
  EXPECT_NEAR(s.weight(s.centre), 1.0, 1e-9);
  EXPECT_NEAR(s.weight(s.centre + Vec3(20, 0, 0)), 0.0, 1e-6);
  EXPECT_NEAR(s.weight(s.centre + Vec3(0, -10, 0)), 0.0, 1e-6);
  EXPECT_NEAR(s.weight(s.centre + Vec3(10, 0, 0)), 0.5, 1e-6);
  EXPECT_EQ(s.weight(s.centre + Vec3(30, 0, 0)), 0.0);  // clamped outside, never negative
}

TEST(SphincterMuscle, DepthFalloffFadesAwayFromThePlane) {
  const SphincterMuscle s = orbicularis();
  EXPECT_NEAR(s.weight(s.centre + Vec3(0, 0, 3)), 1.0, 1e-9);
  EXPECT_NEAR(s.weight(s.centre + Vec3(0, 0, 6)), std::cos(0.5 * kPi / 2), 1e-6);
  EXPECT_EQ(s.weight(s.centre + Vec3(0, 0, 9)), 0.0);
}

TEST(SphincterMuscle, ContractionPullsTowardCentreInPlane) {
  const SphincterMuscle s = orbicularis();
  const Vec3 p = s.centre + Vec3(4, 3, 1);
  const Vec3 d = s.displacement(p, 0.5);
  EXPECT_NEAR(d.z(), 0.0, 1e-6);  // in the muscle's plane
  EXPECT_NEAR(d.norm(), 0.5 * s.weight(p) * 5.0, 1e-5);
  EXPECT_LT(d.dot(Vec3(4, 3, 0)), 0);
  EXPECT_TRUE(error_message(validate_sphincter_muscle(s)).empty());
  SphincterMuscle bad = s;
  bad.semi_y_mm = 0;
  EXPECT_FALSE(error_message(validate_sphincter_muscle(bad)).empty());
}
