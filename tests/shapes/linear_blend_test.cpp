// How far a runtime's linear blend of the shapes is from the engine
// (palpebra/shapes/linear_blend_error.hpp), and whether blink x look-down,
// blended linearly from the base shapes alone, stays out of the eye
// (palpebra/shapes/blend_clearance.hpp). Built-in head.
#include <gtest/gtest.h>

#include <algorithm>

#include "palpebra/lids/lid_measurements.hpp"
#include "palpebra/shapes/blend_clearance.hpp"
#include "palpebra/shapes/clearance_lift.hpp"
#include "palpebra/shapes/linear_blend_error.hpp"

#include "shapes_test_support.hpp"

namespace palpebra {
namespace {

using shapes_test::engine;
using shapes_test::eyes_set;
using shapes_test::head;

// At the shapes' own angles the blend is the engine (weight 1 of one shape,
// the definition); at rest both are the rest mesh.
TEST(LinearBlendError, ZeroAtTheShapesAngles) {
  LidState down;
  down.gaze = Gaze::both(0, -30);
  EXPECT_LT(blend_error_case(engine(), eyes_set(), down, "down").max_mm, 1e-4);
  LidState blink;
  blink.blink = {1, 1};
  EXPECT_LT(blend_error_case(engine(), eyes_set(), blink, "blink").max_mm, 1e-4);
  // (The engine's rest pose is the mesh within float rounding.)
  EXPECT_LT(blend_error_case(engine(), eyes_set(), LidState{}, "rest").max_mm, 1e-4);
}

// The report's grid: 12 in-between cases (1/4, 1/2, 3/4 of up, down and both
// yaws) and 20 combinations (blink 1/2 and 1 with the four full and half looks,
// and four diagonals); each family's max is its worst case's, its RMS within
// [min, max] of the cases' RMS. The engine's lids are not linear in the angle
// (they follow the eye on arcs of the globe), so in-between blends differ from
// it (> 0), by less than the lid's travel.
TEST(LinearBlendError, GridFamilies) {
  const LinearBlendError r = linear_blend_error(engine(), eyes_set());
  ASSERT_EQ(r.in_between.cases.size(), 12u);
  ASSERT_EQ(r.combinations.cases.size(), 20u);
  for (const BlendErrorFamily* f : {&r.in_between, &r.combinations}) {
    double mx = 0, lo = 1e9, hi = 0;
    for (const BlendErrorCase& c : f->cases) {
      EXPECT_GE(c.max_mm, c.rms_mm) << c.label;
      mx = std::max(mx, c.max_mm);
      lo = std::min(lo, c.rms_mm);
      hi = std::max(hi, c.rms_mm);
    }
    EXPECT_DOUBLE_EQ(f->max_mm, mx);
    EXPECT_GE(f->rms_mm, lo - 1e-12);
    EXPECT_LE(f->rms_mm, hi + 1e-12);
    EXPECT_FALSE(f->worst.empty());
  }
  EXPECT_GT(r.in_between.max_mm, 1e-3);
  EXPECT_LT(r.in_between.max_mm, 5.0);
}

// Why the lift exists: the engine's exact shapes, blended linearly, enter the
// eye: the chord between the open and the closed lid cuts through the cornea
// the engine's lid slides over (a half blink of the built-in head: > 0.5 mm deep).
TEST(BlendClearance, ExactShapesBlendedLinearlyEnterTheEye) {
  const BlendClearance c = blink_look_down_clearance(head(), eyes_set());
  ASSERT_EQ(c.clearance_mm.size(), 121u);
  EXPECT_LT(c.min_clearance_mm, -0.5);
  EXPECT_GT(c.worst_blink, 0.0);
  EXPECT_LT(c.worst_blink, 1.0);
}

// Contract (issue #19): blinking while looking down, base shapes (lifted,
// clearance_lift.hpp) blended linearly with weights clamped to [0, 1] and no
// correctives, never takes the lid skin inside the eye: clearance >= 0 over
// the 11 x 11 grid. The lifted blink still closes the eye (aperture <= 0.3 mm
// at the visible edge), and only the blink and look-down shapes change.
TEST(BlendClearance, BlinkWhileLookingDownStaysOutOfTheEye) {
  EyeShapeSet set = eyes_set();
  const ClearanceLift lift = lift_for_clearance(head(), set);
  ASSERT_EQ(lift.shapes.size(), 4u);
  for (const ClearanceLift::Lifted& l : lift.shapes) EXPECT_GT(l.vertices, 0u) << l.name;
  const BlendClearance c = blink_look_down_clearance(head(), set);
  ASSERT_EQ(c.clearance_mm.size(), 121u);
  EXPECT_GE(c.min_clearance_mm, -kBlendClearanceToleranceMm)
      << "at blink " << c.worst_blink << ", look-down " << c.worst_down;
  for (Side side : {Side::left, Side::right}) {
    const EyeShape& blink = *set.find(side == Side::left ? "eyeBlinkLeft" : "eyeBlinkRight");
    Mesh closed = head().mesh;
    for (size_t i = 0; i < blink.vertices.size(); ++i) closed.positions[blink.vertices[i]] += blink.deltas[i];
    EXPECT_LE(measure_eye(head().mesh, closed, head().rig[side], EyeAngles{}, {}).aperture_mm, 0.3);
  }
  for (size_t k = 0; k < set.shapes.size(); ++k) {
    const ShapeDefinition::Kind kind = set.shapes[k].definition.kind;
    if (kind != ShapeDefinition::Kind::blink && kind != ShapeDefinition::Kind::look_down) {
      EXPECT_EQ(set.shapes[k].deltas, eyes_set().shapes[k].deltas) << set.shapes[k].definition.name;
    }
  }
  // Weights beyond [0, 1] are clamped: 1.5 blends as 1.
  const BlendClearance over = blink_look_down_clearance(head(), set, {1.5}, {1.5});
  const BlendClearance one = blink_look_down_clearance(head(), set, {1.0}, {1.0});
  EXPECT_DOUBLE_EQ(over.min_clearance_mm, one.min_clearance_mm);
}

}  // namespace
}  // namespace palpebra
