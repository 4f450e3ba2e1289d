// EyelidEngine::placed_lid_muscles: what each method placed on the built-in
// head, as the rig report shows it. waters-linear: a Waters linear muscle per
// lid (thesis eqs. 3.1-3.3) pulling its lid's middle toward its bone
// attachment (the upper one up, the lower one down); eye-muscle: the levator
// inserting above the lower-lid retractors (thesis eqs. 3.5-3.7); both: the
// orbicularis sphincter reaching every margin vertex but the canthi (it closes
// the lids); eyeball-only and palpebra place none.
#include <gtest/gtest.h>

#include "palpebra/lids/eyelid_engine.hpp"
#include "test_head.hpp"

using namespace palpebra;

namespace {
Vec3 margin_middle(const Mesh& m, const std::vector<uint32_t>& margin) { return m.positions[margin[margin.size() / 2]]; }
}  // namespace

TEST(PlacedLidMuscles, EachMethodReportsTheMusclesItPlaced) {
  const Head& h = test::test_head();
  for (LidMethod method : {LidMethod::eyeball_only, LidMethod::waters_linear, LidMethod::eye_muscle, LidMethod::palpebra}) {
    auto e = EyelidEngine::create(h, method);
    ASSERT_TRUE(e.ok()) << lid_method_name(method) << ": " << e.error().message;
    for (Side side : {Side::left, Side::right}) {
      const EyeRig& rig = h.rig[side];
      const PlacedLidMuscles m = e->placed_lid_muscles(side);
      const bool waters = method == LidMethod::waters_linear, eye_muscle = method == LidMethod::eye_muscle;
      EXPECT_EQ(m.upper_linear.has_value(), waters) << lid_method_name(method);
      EXPECT_EQ(m.lower_linear.has_value(), waters) << lid_method_name(method);
      EXPECT_EQ(m.levator.has_value(), eye_muscle) << lid_method_name(method);
      EXPECT_EQ(m.lower_retractor.has_value(), eye_muscle) << lid_method_name(method);
      EXPECT_EQ(m.orbicularis.has_value(), waters || eye_muscle) << lid_method_name(method);
      const Vec3 up_mid = margin_middle(h.mesh, rig.upper_margin), lo_mid = margin_middle(h.mesh, rig.lower_margin);
      if (waters) {
        EXPECT_TRUE(error_message(validate_linear_muscle(*m.upper_linear)).empty());
        // The upper lid's middle moves up when the muscle contracts, the lower one's down.
        EXPECT_GT(m.upper_linear->displacement(up_mid, 1.0).dot(rig.eyeball.up), 0.f) << side_name(side);
        EXPECT_LT(m.lower_linear->displacement(lo_mid, 1.0).dot(rig.eyeball.up), 0.f) << side_name(side);
      }
      if (eye_muscle) {
        EXPECT_GT((m.levator->insertion - m.lower_retractor->insertion).dot(rig.eyeball.up), 5.f) << side_name(side);
        EXPECT_LT((m.levator->globe_centre - rig.eyeball.centre).norm(), 1e-4f);
      }
      if (m.orbicularis) {
        EXPECT_TRUE(error_message(validate_sphincter_muscle(*m.orbicularis)).empty());
        for (const auto* margin : {&rig.upper_margin, &rig.lower_margin})
          for (size_t i = 1; i + 1 < margin->size(); ++i)
            EXPECT_GT(m.orbicularis->weight(h.mesh.positions[(*margin)[i]]), 0.0)
                << lid_method_name(method) << " " << side_name(side) << " margin vertex " << (*margin)[i];
      }
    }
  }
}
