// The lid methods' traits table (lid_method_traits.hpp) is the one place that
// says what each method is: its names round-trip, the calibration takes each
// method's contraction range and unit from it, the placed muscles follow its
// lid model and closure, and an engine calibrated on the fly (built once,
// EyelidEngine::create(head, method)) equals one built from calibrate()'s
// tables.
#include <gtest/gtest.h>

#include <string>

#include "lid_test_util.hpp"
#include "palpebra/lids/lid_method_traits.hpp"

using namespace palpebra;
using namespace palpebra::test;

TEST(LidMethodTraits, EveryNameRoundTripsAndIsListedInTableOrder) {
  std::string list;
  for (const LidMethodTraits& t : kLidMethodTraits) {
    Result<LidMethod> m = lid_method_from_name(t.name);
    ASSERT_TRUE(m.ok()) << t.name;
    EXPECT_EQ(*m, t.method);
    EXPECT_STREQ(lid_method_name(t.method), t.name);
    list += (list.empty() ? "" : ", ") + std::string(t.name);
  }
  EXPECT_EQ(lid_method_list(), list);
  // Only eyeball-only leaves the lids where they are.
  for (LidMethod m : lid_moving_methods()) EXPECT_NE(m, LidMethod::eyeball_only);
  EXPECT_FALSE(lid_method_traits(LidMethod::eyeball_only).moves_lids());
}

TEST(LidMethodTraits, CalibrationTablesTakeTheMethodsRangeAndUnit) {
  for (LidMethod m : all_lid_methods()) {
    const LidMethodTraits& t = lid_method_traits(m);
    Result<Calibration> cal = calibrate(test_head(), m, thesis_targets());
    ASSERT_TRUE(cal.ok()) << t.name << ": " << cal.error().message;
    const MethodCalibration* mc = cal->find(m);
    ASSERT_NE(mc, nullptr) << t.name;
    for (const EyeCalibration& e : mc->eyes)
      for (const ContractionTable* table : {&e.upper, &e.lower}) {
        EXPECT_EQ(table->k_min, t.k_min) << t.name;
        EXPECT_EQ(table->k_max, t.k_max) << t.name;
        EXPECT_EQ(table->unit, t.contraction_unit) << t.name;
        EXPECT_EQ(table->pitch_deg.empty(), !t.moves_lids()) << t.name;
      }
  }
}

TEST(LidMethodTraits, PlacedMusclesFollowTheLidModelAndClosure) {
  for (LidMethod m : all_lid_methods()) {
    const LidMethodTraits& t = lid_method_traits(m);
    const PlacedLidMuscles p = engine_for(m).placed_lid_muscles(Side::left);
    EXPECT_EQ(p.upper_linear.has_value(), t.model == LidModel::linear_muscles) << t.name;
    EXPECT_EQ(p.levator.has_value(), t.model == LidModel::eye_muscles) << t.name;
    EXPECT_EQ(p.orbicularis.has_value(), t.closure == LidClosure::sphincter) << t.name;
  }
}

TEST(LidMethodTraits, EngineCalibratedOnTheFlyEqualsOneFromCalibratedTables) {
  const Head& head = test_head();
  Result<EyelidEngine> once = EyelidEngine::create(head, LidMethod::palpebra);
  ASSERT_TRUE(once.ok()) << once.error().message;
  const EyelidEngine& from_tables = engine_for(LidMethod::palpebra);
  for (int e = 0; e < 2; ++e) {
    EXPECT_EQ(once->tables()[size_t(e)].upper.contraction, from_tables.tables()[size_t(e)].upper.contraction);
    EXPECT_EQ(once->tables()[size_t(e)].lower.contraction, from_tables.tables()[size_t(e)].lower.contraction);
  }
  LidState s = state_of(12, -18, 0.4);
  s.expression.set(ActionUnit::au5, 0.5);
  Mesh a = head.mesh, b = head.mesh;
  once->pose(s, a);
  from_tables.pose(s, b);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  for (size_t v = 0; v < a.positions.size(); ++v) ASSERT_EQ(a.positions[v], b.positions[v]) << "vertex " << v;
}
