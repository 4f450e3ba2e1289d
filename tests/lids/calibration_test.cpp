// Calibration on the loaded head (thesis eqs. 3.8-3.10): every muscle method
// reproduces the targets at the calibration angles, interpolates between them,
// and the physiological set gives Read et al.'s aperture at 40° down.
#include <gtest/gtest.h>

#include <cstdio>

#include "lid_test_util.hpp"

using namespace palpebra;
using namespace palpebra::test;

TEST(Calibration, ThesisTargetsReproducedAtPlusMinus15DegWithin005mm) {
  Mesh out = test_head().mesh;
  for (LidMethod m : kMuscleMethods)
    for (Side side : {Side::left, Side::right})
      for (const CalibrationRow& row : thesis_targets().rows) {
        const EyeMeasurement me = pose_and_measure(engine_for(m), state_of(0, row.pitch_deg), side, out, false);
        EXPECT_NEAR(me.upper_lid_mm, row.upper_mm, 0.05) << lid_method_name(m) << " " << side_name(side) << " pitch " << row.pitch_deg;
        EXPECT_NEAR(me.lower_lid_mm, row.lower_mm, 0.05) << lid_method_name(m) << " " << side_name(side) << " pitch " << row.pitch_deg;
      }
}

TEST(Calibration, ValueAtHalfwayAngleLiesBetweenNeighbours_eq3_10) {
  Mesh out = test_head().mesh;
  for (LidMethod m : kMuscleMethods) {
    for (double sign : {-1.0, 1.0}) {
      const auto at0 = pose_and_measure(engine_for(m), state_of(0, 0), Side::left, out, false);
      const auto half = pose_and_measure(engine_for(m), state_of(0, 7.5 * sign), Side::left, out, false);
      const auto full = pose_and_measure(engine_for(m), state_of(0, 15 * sign), Side::left, out, false);
      std::printf("[%s] pitch %+5.1f: upper %+.3f lower %+.3f mm\n", lid_method_name(m), 7.5 * sign,
                  half.upper_lid_mm, half.lower_lid_mm);
      EXPECT_GT(std::abs(half.upper_lid_mm - at0.upper_lid_mm), 0.2) << lid_method_name(m);
      EXPECT_GT((half.upper_lid_mm - at0.upper_lid_mm) * (full.upper_lid_mm - half.upper_lid_mm), 0) << lid_method_name(m);
      EXPECT_GT((half.lower_lid_mm - at0.lower_lid_mm) * (full.lower_lid_mm - half.lower_lid_mm), 0) << lid_method_name(m);
    }
  }
}

TEST(Calibration, ResidualsAreStoredAndSmall) {
  for (LidMethod m : kMuscleMethods) {
    auto cal = calibrate(test_head(), m, thesis_targets());
    ASSERT_TRUE(cal.ok()) << cal.error().message;
    const MethodCalibration* mc = cal->find(m);
    ASSERT_NE(mc, nullptr);
    EXPECT_TRUE(error_message(validate_calibration(*cal)).empty());
    for (const EyeCalibration& e : mc->eyes)
      for (const ContractionTable* t : {&e.upper, &e.lower}) {
        ASSERT_EQ(t->pitch_deg.size(), 3u);
        for (double r : t->residual_mm) EXPECT_LE(std::abs(r), 0.05);
        // No displacement at primary gaze needs (next to) no contraction.
        EXPECT_LE(std::abs(t->contraction[1]), 0.01 * std::max(std::abs(t->contraction[0]), std::abs(t->contraction[2])));
      }
  }
}

TEST(Calibration, PhysiologicalApertureAt40DegDownIsRead2006) {
  Mesh out = test_head().mesh;
  for (LidMethod m : kMuscleMethods) {
    const auto me = pose_and_measure(engine_for(m, "physiological"), state_of(0, -40), Side::left, out, false);
    std::printf("[%s] physiological, 40 deg down: aperture %.2f mm (upper %+.2f, lower %+.2f)\n", lid_method_name(m),
                me.aperture_mm, me.upper_lid_mm, me.lower_lid_mm);
    EXPECT_NEAR(me.aperture_mm, 6.4, 1.1) << lid_method_name(m);
  }
}

TEST(Calibration, EngineWithoutTablesForTheMethodIsAnError) {
  auto cal = calibrate(test_head(), LidMethod::palpebra, thesis_targets());
  ASSERT_TRUE(cal.ok());
  auto e = EyelidEngine::create(test_head(), LidMethod::eye_muscle, *cal);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message.find("eye-muscle"), std::string::npos) << e.error().message;
  Calibration bad = *cal;
  bad.methods[0].eyes[0].upper.pitch_deg = {10, 0, -10};
  auto e2 = EyelidEngine::create(test_head(), LidMethod::palpebra, bad);
  EXPECT_FALSE(e2.ok());
  EXPECT_TRUE(EyelidEngine::create(test_head(), LidMethod::eyeball_only, Calibration{}).ok());
}

TEST(Calibration, UnreachableTargetIsAnErrorNamingEyeLidAndRow) {
  auto t = targets_from_rows("extreme", {{0, 0, 0}, {30, 19.5, 0}});
  ASSERT_TRUE(t.ok());
  auto cal = calibrate(test_head(), LidMethod::palpebra, *t);
  ASSERT_FALSE(cal.ok());
  EXPECT_NE(cal.error().message.find("upper lid"), std::string::npos) << cal.error().message;
  EXPECT_NE(cal.error().message.find("row 2"), std::string::npos) << cal.error().message;
}
