// What people see, measured from the renders of the built-in head (mask pass),
// not from constants: the lid methods against the staring eyeball-only baseline.
#include <gtest/gtest.h>

#include "palpebra/builtin_head/builtin_head.hpp"
#include "palpebra/lids/eyelid_engine.hpp"
#include "render_checks.hpp"

using namespace palpebra;
using namespace palpebra::render;

namespace {
const Head& head() {
  static const Head h = make_builtin_head();
  return h;
}
std::unique_ptr<Renderer> renderer() {
  auto r = Renderer::create_headless(640, 480);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
  return r.ok() ? std::move(r.value()) : nullptr;
}
Mesh posed(LidMethod method, const LidState& s) {
  auto engine = EyelidEngine::create(head(), method);
  EXPECT_TRUE(engine.ok()) << (engine.ok() ? "" : engine.error().message);
  Mesh m = head().mesh;
  engine->pose(s, m);
  return m;
}
LidState looking(double pitch_deg, double blink = 0) {
  LidState s;
  s.gaze = Gaze::both(0, pitch_deg);
  s.blink = {blink, blink};
  return s;
}
}  // namespace

// The staring look users complain about: with static lids, at 30° down a band of
// sclera shows above the iris along the pupil's vertical line.
TEST(LidContent, EyeballOnlyShowsABandOfScleraAboveTheIrisAt30Down) {
  auto r = renderer();
  ASSERT_TRUE(r);
  const LidState s = looking(-30);
  const auto c = checks::left_eye_column_counts(*r, head(), posed(LidMethod::eyeball_only, s), s.gaze);
  ASSERT_GE(c.pupil_column, 0);
  EXPECT_GE(c.sclera_above_iris, 5) << "sclera pixels above the iris";
}

// With the palpebra method the upper lid follows the eye down: at 30° down it
// still covers the top of the iris, and no sclera shows between lid and iris,
// as at primary gaze.
TEST(LidContent, PalpebraKeepsTheIrisTopCoveredAt30Down) {
  auto r = renderer();
  ASSERT_TRUE(r);
  const LidState rest = looking(0), down = looking(-30);
  const auto at_rest = checks::left_eye_column_counts(*r, head(), posed(LidMethod::palpebra, rest), rest.gaze);
  const auto c = checks::left_eye_column_counts(*r, head(), posed(LidMethod::palpebra, down), down.gaze);
  EXPECT_EQ(at_rest.sclera_above_iris, 0);
  EXPECT_EQ(c.sclera_above_iris, 0);
  EXPECT_GT(c.iris, 0);
}

// A full blink hides the eye: no iris or sclera pixels show, for every method.
TEST(LidContent, FullBlinkHidesIrisAndSclera) {
  auto r = renderer();
  ASSERT_TRUE(r);
  const size_t open = checks::visible_eye_pixels(*r, head(), posed(LidMethod::palpebra, looking(0)));
  EXPECT_GT(open, 1000u);
  for (LidMethod m : {LidMethod::eyeball_only, LidMethod::waters_linear, LidMethod::eye_muscle, LidMethod::palpebra})
    EXPECT_EQ(checks::visible_eye_pixels(*r, head(), posed(m, looking(0, 1.0))), 0u) << lid_method_name(m);
}
