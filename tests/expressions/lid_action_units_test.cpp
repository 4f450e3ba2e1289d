// The lid action units on the built-in head: AU5 (levator) and AU7
// (orbicularis, palpebral part) act through the lid muscles the gaze drives,
// so they compose with gaze, globe contact and blinks (issue #9).
#include <gtest/gtest.h>

#include "expression_test_util.hpp"
#include "palpebra/expressions/lid_actions.hpp"

using namespace palpebra;
using namespace palpebra::test;

namespace {
EyeMeasurement measure(const EyelidEngine& e, const LidState& s, Side side) {
  Mesh out = test_head().mesh;
  return pose_and_measure(e, s, side, out);
}
}  // namespace

// AU5 at 1 raises the upper margin midpoint by 2-4 mm (ICT-FaceKit's eyeWide
// moves it 3.2 mm), in every muscle method and both eyes, at primary gaze.
TEST(LidActionUnits, Au5RaisesTheUpperLidTwoToFourMm) {
  for (LidMethod m : kMuscleMethods) {
    const EyelidEngine& e = engine_for(m);
    for (Side side : {Side::left, Side::right}) {
      const double rest = measure(e, state_of(0, 0), side).upper_lid_mm;
      const double wide = measure(e, expression_state(au(ActionUnit::au5, 1)), side).upper_lid_mm;
      EXPECT_GE(wide - rest, 2.0) << lid_method_name(m) << " " << side_name(side);
      EXPECT_LE(wide - rest, 4.0) << lid_method_name(m) << " " << side_name(side);
    }
  }
}

// AU7 at 1 narrows the aperture by 2-4 mm (the upper lid lowers a little, the
// lower lid rises), every muscle method.
TEST(LidActionUnits, Au7NarrowsTheApertureTwoToFourMm) {
  for (LidMethod m : kMuscleMethods) {
    const EyelidEngine& e = engine_for(m);
    for (Side side : {Side::left, Side::right}) {
      const EyeMeasurement rest = measure(e, state_of(0, 0), side);
      const EyeMeasurement tight = measure(e, expression_state(au(ActionUnit::au7, 1)), side);
      const double narrowing = rest.aperture_mm - tight.aperture_mm;
      EXPECT_GE(narrowing, 2.0) << lid_method_name(m) << " " << side_name(side);
      EXPECT_LE(narrowing, 4.0) << lid_method_name(m) << " " << side_name(side);
      EXPECT_GT(tight.lower_lid_mm, rest.lower_lid_mm + 1.0) << lid_method_name(m);
    }
  }
}

// The lid position is the gaze-driven position shifted by the AU: AU5's rise
// is about the same looking 20° down or up as at primary gaze (the
// contractions add, thesis eq. 3.10 + AU), and the globe is never entered.
TEST(LidActionUnits, Au5AddsToTheGazeDrivenLid) {
  const EyelidEngine& e = engine_for(LidMethod::palpebra);
  const double at0 = measure(e, expression_state(au(ActionUnit::au5, 1)), Side::left).upper_lid_mm -
                     measure(e, state_of(0, 0), Side::left).upper_lid_mm;
  for (double pitch : {-20.0, 20.0}) {
    const EyeMeasurement g = measure(e, state_of(0, pitch), Side::left);
    const EyeMeasurement x = measure(e, expression_state(au(ActionUnit::au5, 1), 0, pitch), Side::left);
    EXPECT_NEAR(x.upper_lid_mm - g.upper_lid_mm, at0, 1.0) << pitch;
    EXPECT_GE(x.min_clearance_mm, 0.0) << pitch;
  }
}

// Anatomical limit: the levator lifts the lid at most half its 17 mm
// excursion above the primary position (physiology.md); AU5 on top of full
// up-gaze does not push past it.
TEST(LidActionUnits, Au5StaysWithinTheLevatorsLimit) {
  const EyelidEngine& e = engine_for(LidMethod::palpebra, "physiological");
  const double gaze_only = measure(e, state_of(0, 40), Side::left).upper_lid_mm;
  const double with_au5 = measure(e, expression_state(au(ActionUnit::au5, 1), 0, 40), Side::left).upper_lid_mm;
  EXPECT_LE(with_au5, std::max(gaze_only, kUpperLidHighestMm) + 0.5);
  EXPECT_GE(with_au5, gaze_only - 1e-6);
}

// Issue #9: surprise at 1 while looking 30° down keeps the lids off the globe,
// and a blink from there closes the eye fully; it reopens to the same pose.
TEST(LidActionUnits, SurpriseLookingDownKeepsContactAndBlinksShut) {
  const Expression surprise = *emotion_expression(Emotion::surprise, 1.0);
  for (LidMethod m : kMuscleMethods) {
    const EyelidEngine& e = engine_for(m);
    for (Side side : {Side::left, Side::right}) {
      const EyeMeasurement open = measure(e, expression_state(surprise, 0, -30, 0), side);
      if (m == LidMethod::palpebra) {
        EXPECT_GE(open.min_clearance_mm, 0.0) << side_name(side);
      }
      const EyeMeasurement shut = measure(e, expression_state(surprise, 0, -30, 1), side);
      EXPECT_LE(shut.aperture_mm, 0.3) << lid_method_name(m) << " " << side_name(side);
      EXPECT_GE(shut.min_clearance_mm, 0.0) << lid_method_name(m) << " " << side_name(side);
    }
  }
  // Pure function: after the blink the same state gives the same mesh.
  const EyelidEngine& e = engine_for(LidMethod::palpebra);
  Mesh a = test_head().mesh;
  e.pose(expression_state(surprise, 0, -30, 0), a);
  Mesh b = test_head().mesh;
  e.pose(expression_state(surprise, 0, -30, 1), b);
  e.pose(expression_state(surprise, 0, -30, 0), b);
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_EQ(a.normals, b.normals);
}

// A blink from a half-closed expression (AU7) closes from there: a half blink
// is narrower than AU7 alone, a full one shut (the VRM request,
// vrm-specification #189); AU43 alone closes the eye, AU46 only its own.
TEST(LidActionUnits, ClosuresComposeWithTheExpression) {
  const EyelidEngine& e = engine_for(LidMethod::palpebra);
  const EyeMeasurement tight = measure(e, expression_state(au(ActionUnit::au7, 1)), Side::left);
  const EyeMeasurement half = measure(e, expression_state(au(ActionUnit::au7, 1), 0, 0, 0.5), Side::left);
  const EyeMeasurement full = measure(e, expression_state(au(ActionUnit::au7, 1), 0, 0, 1), Side::left);
  EXPECT_LT(half.aperture_mm, tight.aperture_mm - 1.0);
  EXPECT_LE(full.aperture_mm, 0.3);
  EXPECT_LE(measure(e, expression_state(au(ActionUnit::au43, 1)), Side::right).aperture_mm, 0.3);
  Expression wink;
  wink.at(ActionUnit::au46, Side::right) = 1;
  EXPECT_LE(measure(e, expression_state(wink), Side::right).aperture_mm, 0.3);
  EXPECT_NEAR(measure(e, expression_state(wink), Side::left).aperture_mm, measure(e, state_of(0, 0), Side::left).aperture_mm,
              1e-9);
}

// Zero expression is the gaze-only pose: the lid stage runs unchanged, and
// every vertex outside the gaze-only set (eyeballs and lid regions) is the
// rest mesh bit for bit, even when the previous frame on the same mesh had an
// expression (pose() stays a pure function of the state).
TEST(LidActionUnits, ZeroExpressionIsTheGazeOnlyPose) {
  for (LidMethod m : kAllMethods) {
    const EyelidEngine& e = engine_for(m);
    const Mesh& rest = test_head().mesh;
    const LidState plain = state_of(15, -20, 0.3);
    Mesh fresh = rest;
    e.pose(plain, fresh);
    Mesh reused = rest;
    e.pose(expression_state(*emotion_expression(Emotion::fear, 1.0), 15, -20, 0.3), reused);
    e.pose(plain, reused);
    EXPECT_EQ(fresh.positions, reused.positions) << lid_method_name(m);
    EXPECT_EQ(fresh.normals, reused.normals) << lid_method_name(m);
  }
  // The forehead (more than 40 mm above the eyes: beyond every lid region's
  // 25 mm reach) moves with AU1 and is the rest mesh again without it.
  const EyelidEngine& e = engine_for(LidMethod::palpebra);
  const Mesh& rest = test_head().mesh;
  Mesh out = rest;
  e.pose(expression_state(au(ActionUnit::au1, 1), 10, 10, 0.2), out);
  size_t forehead = 0, moved = 0;
  for (uint32_t v = 0; v < rest.positions.size(); ++v)
    if (rest.positions[v].y() > 40 && rest.positions[v].z() > 0 && std::abs(rest.positions[v].x()) < 20) {
      ++forehead;
      if (out.positions[v] != rest.positions[v]) ++moved;
    }
  EXPECT_GT(moved, 0u);
  e.pose(state_of(10, 10, 0.2), out);
  for (uint32_t v = 0; v < rest.positions.size(); ++v)
    if (rest.positions[v].y() > 40) {
      EXPECT_EQ(out.positions[v], rest.positions[v]) << v;
      EXPECT_EQ(out.normals[v], rest.normals[v]) << v;
    }
  EXPECT_GT(forehead, 0u);
}

// Per-side lid AUs move only their eye.
TEST(LidActionUnits, PerSideLidActionUnitsMoveOnlyTheirEye) {
  const EyelidEngine& e = engine_for(LidMethod::palpebra);
  Expression x;
  x.at(ActionUnit::au5, Side::left) = 1;
  x.at(ActionUnit::au7, Side::left) = 0.5;
  const EyeMeasurement rl = measure(e, state_of(0, 0), Side::left), rr = measure(e, state_of(0, 0), Side::right);
  const EyeMeasurement xl = measure(e, expression_state(x), Side::left), xr = measure(e, expression_state(x), Side::right);
  EXPECT_GT(xl.upper_lid_mm, rl.upper_lid_mm + 1.0);
  EXPECT_EQ(xr.upper_lid_mm, rr.upper_lid_mm);
  EXPECT_EQ(xr.lower_lid_mm, rr.lower_lid_mm);
}

// Bad intensities are rejected by validate_lid_state, naming the field.
TEST(LidActionUnits, InvalidIntensityIsAnError) {
  LidState s = state_of(0, 0);
  s.expression.at(ActionUnit::au5, Side::left) = 2;
  auto r = validate_lid_state(s);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("expression: AU5.left"), std::string::npos) << r.error().message;
}
