// In-between and combination correctives (palpebra/shapes/correctives.hpp), on
// the built-in head with the lifted base shapes: named as documented, driven
// by their drivers' weights, and exact at the case each is made for.
#include <gtest/gtest.h>

#include "palpebra/shapes/clearance_lift.hpp"
#include "palpebra/shapes/correctives.hpp"
#include "palpebra/shapes/linear_blend_error.hpp"

#include "shapes_test_support.hpp"

namespace palpebra {
namespace {

using shapes_test::engine;
using shapes_test::head;

struct Sets {
  EyeShapeSet base, with;
  std::vector<std::string> added;
};

const Sets& sets() {
  static const Sets s = [] {
    Sets r;
    r.base = *make_eye_shape_set(engine(), ShapeSetKind::eyes, LookAngles{});
    lift_for_clearance(head(), r.base);
    r.with = r.base;
    r.added = add_correctives(engine(), r.with);
    return r;
  }();
  return s;
}

// Definition: a corrective's delta is the engine's pose minus the base
// shapes' blend at its case, so with it the blend is the engine there (float
// rounding only), where the base shapes alone miss by more than 0.2 mm. The
// built-in head's lids are far from linear at half a blink and closed while
// looking: eyeBlinkLeft_50 and eyeBlinkLeft_eyeLookDownLeft are among them.
TEST(Correctives, ExactAtTheirCases) {
  const Sets& s = sets();
  ASSERT_FALSE(s.added.empty());
  EXPECT_EQ(s.with.shapes.size(), s.base.shapes.size() + s.added.size());
  for (const char* name : {"eyeBlinkLeft_50", "eyeBlinkLeft_eyeLookDownLeft", "eyeBlinkRight_eyeLookDownRight"}) {
    const EyeShape* c = s.with.find(name);
    ASSERT_NE(c, nullptr) << name;
    const LidState& state = c->definition.state;
    EXPECT_GT(blend_error_case(engine(), s.base, state, name).max_mm, kCorrectiveThresholdMm) << name;
    EXPECT_LT(blend_error_case(engine(), s.with, state, name).max_mm, 1e-3) << name;
  }
  // Nothing is added when the base shapes are within the threshold.
  EyeShapeSet none = s.base;
  EXPECT_TRUE(add_correctives(engine(), none, 1e9).empty());
  EXPECT_EQ(none.shapes.size(), s.base.shapes.size());
}

// The weights a runtime (or a Blender driver) gives them: an in-between
// max(0, 1 − |2w − 1|) of its driver's weight (0 at rest and at the full
// shape, so a base shape at weight 1 is unchanged), a combination the product.
TEST(Correctives, DrivenByTheirDrivers) {
  const EyeShapeSet& set = sets().with;
  const auto weight = [&](const LidState& st, const std::string& name) {
    const std::vector<double> w = arkit_weights(set, st);
    for (size_t k = 0; k < set.shapes.size(); ++k)
      if (set.shapes[k].definition.name == name) return w[k];
    return -1.0;
  };
  LidState st;
  st.gaze[Side::left].pitch_deg = -15;  // half of eyeLookDownLeft's 30
  st.blink = {0.5, 0};
  EXPECT_DOUBLE_EQ(weight(st, "eyeLookDownLeft_50"), 1.0);
  EXPECT_DOUBLE_EQ(weight(st, "eyeBlinkLeft_50"), 1.0);
  EXPECT_DOUBLE_EQ(weight(st, "eyeBlinkLeft_eyeLookDownLeft"), 0.25);
  st.gaze[Side::left].pitch_deg = -30;
  st.blink = {1, 0};
  EXPECT_DOUBLE_EQ(weight(st, "eyeLookDownLeft_50"), 0.0);
  EXPECT_DOUBLE_EQ(weight(st, "eyeBlinkLeft_50"), 0.0);
  EXPECT_DOUBLE_EQ(weight(st, "eyeBlinkLeft_eyeLookDownLeft"), 1.0);
  const EyeShape* c = set.find("eyeBlinkLeft_eyeLookDownLeft");
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->definition.drivers, (std::vector<std::string>{"eyeBlinkLeft", "eyeLookDownLeft"}));
}

// The report's grid improves with them: the combinations' max error drops.
TEST(Correctives, ReduceTheBlendError) {
  const LinearBlendError base = linear_blend_error(engine(), sets().base);
  const LinearBlendError with = linear_blend_error(engine(), sets().with);
  EXPECT_LT(with.combinations.max_mm, base.combinations.max_mm);
  EXPECT_LT(with.combinations.rms_mm, base.combinations.rms_mm);
  EXPECT_LE(with.in_between.rms_mm, base.in_between.rms_mm);
}

}  // namespace
}  // namespace palpebra
