// The ARKit eye shape set made from the engine (palpebra/shapes/eye_shape_set.hpp),
// on the built-in head: names, sides, the eyes-at-rest convention, that a look
// shape at weight 1 is the engine's pose at its angle, and the gaze -> weight
// map a runtime uses.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "palpebra/lids/lid_measurements.hpp"
#include "palpebra/shapes/eye_shape_set.hpp"

#include "shapes_test_support.hpp"

namespace palpebra {
namespace {

using shapes_test::engine;
using shapes_test::eyes_set;
using shapes_test::head;

Mesh shaped(const EyeShape& s) {
  Mesh m = head().mesh;
  for (size_t i = 0; i < s.vertices.size(); ++i) m.positions[s.vertices[i]] += s.deltas[i];
  return m;
}

// Contract: the 14 eye shapes carry exactly ARKit's names (case included), and
// eyes+brows adds the 7 brow and cheek shapes of ARKit's 52.
TEST(EyeShapeSet, NamesAreArkits) {
  std::set<std::string> names;
  for (const EyeShape& s : eyes_set().shapes) names.insert(s.definition.name);
  const std::set<std::string> expected = {"eyeBlinkLeft",   "eyeBlinkRight",   "eyeLookUpLeft",  "eyeLookUpRight",
                                          "eyeLookDownLeft", "eyeLookDownRight", "eyeLookInLeft",  "eyeLookInRight",
                                          "eyeLookOutLeft", "eyeLookOutRight",  "eyeSquintLeft",  "eyeSquintRight",
                                          "eyeWideLeft",    "eyeWideRight"};
  EXPECT_EQ(names, expected);
  EXPECT_EQ(eyes_set().shapes.size(), 14u);
  Result<EyeShapeSet> brows = make_eye_shape_set(engine(), ShapeSetKind::eyes_and_brows, LookAngles{});
  ASSERT_TRUE(brows) << brows.error().message;
  EXPECT_EQ(brows->shapes.size(), 21u);
  for (const char* n : {"browInnerUp", "browDownLeft", "browDownRight", "browOuterUpLeft", "browOuterUpRight",
                        "cheekSquintLeft", "cheekSquintRight"}) {
    const EyeShape* s = brows->find(n);
    ASSERT_NE(s, nullptr) << n;
    EXPECT_FALSE(s->vertices.empty()) << n << " moves nothing";
  }
  EXPECT_EQ(shape_set_kind_from_name("eyes+brows"), ShapeSetKind::eyes_and_brows);
  EXPECT_FALSE(shape_set_kind_from_name("mouth"));
}

// Convention: ARKit's Left is the face's own left, palpebra's +X. Every shape
// of one side moves only that side's vertices (the built-in head's eye regions
// do not cross the midline), and the eyeballs never move (they turn through
// their own transform).
TEST(EyeShapeSet, SidesAndEyesAtRest) {
  const EyeShapeSet& set = eyes_set();
  std::set<uint32_t> eye(set.eye_vertices[0].begin(), set.eye_vertices[0].end());
  eye.insert(set.eye_vertices[1].begin(), set.eye_vertices[1].end());
  ASSERT_FALSE(eye.empty());
  for (const EyeShape& s : set.shapes) {
    ASSERT_FALSE(s.vertices.empty()) << s.definition.name;
    ASSERT_TRUE(s.definition.side);
    EXPECT_TRUE(std::is_sorted(s.vertices.begin(), s.vertices.end()));
    const double sign = *s.definition.side == Side::left ? 1.0 : -1.0;
    for (uint32_t v : s.vertices) {
      EXPECT_FALSE(eye.count(v)) << s.definition.name << " moves eyeball vertex " << v;
      EXPECT_GT(sign * head().mesh.positions[v].x(), 0.0) << s.definition.name << " moves vertex " << v << " of the other side";
    }
  }
}

// The shapes mean what their names say (the swapped look-up/down shapes users
// report, peers.md): at the eye's visible lid edge, eyeLookUp raises the upper
// lid and eyeLookDown lowers it; eyeBlink closes the eye (aperture <= 0.3 mm);
// eyeWide (AU5, levator) raises the upper lid; eyeSquint (AU7, orbicularis
// pars palpebralis) raises the lower lid.
TEST(EyeShapeSet, ShapesMeanTheirNames) {
  const Mesh& rest = head().mesh;
  for (Side side : {Side::left, Side::right}) {
    const std::string suffix = side == Side::left ? "Left" : "Right";
    const EyeRig& eye = head().rig[side];
    const auto m = [&](const char* stem) {
      return measure_eye(rest, shaped(*eyes_set().find(std::string(stem) + suffix)), eye, EyeAngles{}, {});
    };
    EXPECT_GT(m("eyeLookUp").upper_lid_mm, 1.0) << suffix;
    EXPECT_LT(m("eyeLookDown").upper_lid_mm, -1.0) << suffix;
    EXPECT_LE(m("eyeBlink").aperture_mm, 0.3) << suffix;
    EXPECT_GT(m("eyeWide").upper_lid_mm, 0.3) << suffix;
    EXPECT_GT(m("eyeSquint").lower_lid_mm, 0.1) << suffix;
    // Horizontal gaze drags the lids toward it (palpebra follows yaw): the
    // upper edge's midpoint moves toward the nose with eyeLookIn.
    const MarginPoint mid = visible_margin_midpoint(rest, eye, true);
    const double toward_nose = side == Side::left ? -1.0 : 1.0;
    const Mesh in = shaped(*eyes_set().find("eyeLookIn" + suffix));
    EXPECT_GT(toward_nose * (mid.at(in.positions) - mid.at(rest.positions)).x(), 0.05) << suffix;
  }
}

// Definition: a shape at weight 1, the eye turned by its own transform, is
// the engine's pose at the declared state: rest + delta equals the engine's
// pose on every vertex but the eyeballs' (float rounding only).
TEST(EyeShapeSet, WeightOneIsTheEnginePose) {
  const Mesh& rest = head().mesh;
  std::set<uint32_t> eye(eyes_set().eye_vertices[0].begin(), eyes_set().eye_vertices[0].end());
  eye.insert(eyes_set().eye_vertices[1].begin(), eyes_set().eye_vertices[1].end());
  for (const char* name : {"eyeLookDownLeft", "eyeLookOutRight", "eyeBlinkRight", "eyeSquintLeft"}) {
    const EyeShape& s = *eyes_set().find(name);
    Mesh posed = rest;
    engine().pose(s.definition.state, posed);
    const Mesh m = shaped(s);
    double worst = 0;
    for (size_t v = 0; v < rest.vertex_count(); ++v)
      if (!eye.count(uint32_t(v))) worst = std::max(worst, double((m.positions[v] - posed.positions[v]).norm()));
    EXPECT_LT(worst, 1e-4) << name;
  }
  // The declared angles: the look shapes' states are the angles, signed by the head frame.
  EXPECT_DOUBLE_EQ(eyes_set().find("eyeLookUpLeft")->definition.state.gaze[Side::left].pitch_deg, 30);
  EXPECT_DOUBLE_EQ(eyes_set().find("eyeLookDownRight")->definition.state.gaze[Side::right].pitch_deg, -30);
  EXPECT_DOUBLE_EQ(eyes_set().find("eyeLookInLeft")->definition.state.gaze[Side::left].yaw_deg, -30);
  EXPECT_DOUBLE_EQ(eyes_set().find("eyeLookInRight")->definition.state.gaze[Side::right].yaw_deg, 30);
  EXPECT_DOUBLE_EQ(eyes_set().find("eyeLookOutLeft")->definition.state.gaze[Side::left].yaw_deg, 30);
}

// Contract: angles beyond the eye's range (+35 up, -45 down, ±45 horizontally)
// are clamped with a warning naming the option; non-positive or NaN angles are
// errors naming the field.
TEST(EyeShapeSet, LookAnglesClampWithWarning) {
  std::vector<std::string> warnings;
  LookAngles a;
  a.up_deg = 40;
  a.in_deg = 50;
  Result<LookAngles> c = clamp_look_angles(a, GazeLimits{}, &warnings);
  ASSERT_TRUE(c);
  EXPECT_DOUBLE_EQ(c->up_deg, 35);
  EXPECT_DOUBLE_EQ(c->in_deg, 45);
  EXPECT_DOUBLE_EQ(c->down_deg, 30);
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_NE(warnings[0].find("look_up_deg 40"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("clamped to 35"), std::string::npos) << warnings[0];
  a = LookAngles{};
  a.down_deg = -5;
  Result<LookAngles> bad = clamp_look_angles(a, GazeLimits{}, nullptr);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("look_down_deg"), std::string::npos) << bad.error().message;
}

// The runtime's map from gaze to weights (ARKit convention, pitch + up, yaw +
// toward the head's left): angle over the shape's angle, clamped to [0, 1].
TEST(EyeShapeSet, ArkitWeightsFromGaze) {
  const EyeShapeSet& set = eyes_set();
  const auto weight = [&](const LidState& s, const char* name) {
    const std::vector<double> w = arkit_weights(set, s);
    for (size_t k = 0; k < set.shapes.size(); ++k)
      if (set.shapes[k].definition.name == name) return w[k];
    return -1.0;
  };
  LidState s;
  s.gaze = Gaze::both(15, -15);  // toward the head's left and down
  s.blink = {0.25, 0.75};
  EXPECT_DOUBLE_EQ(weight(s, "eyeLookDownLeft"), 0.5);
  EXPECT_DOUBLE_EQ(weight(s, "eyeLookDownRight"), 0.5);
  EXPECT_DOUBLE_EQ(weight(s, "eyeLookUpLeft"), 0.0);
  EXPECT_DOUBLE_EQ(weight(s, "eyeLookOutLeft"), 0.5);  // the left eye turns away from the nose
  EXPECT_DOUBLE_EQ(weight(s, "eyeLookInRight"), 0.5);  // the right eye toward it
  EXPECT_DOUBLE_EQ(weight(s, "eyeLookInLeft"), 0.0);
  EXPECT_DOUBLE_EQ(weight(s, "eyeBlinkLeft"), 0.25);
  EXPECT_DOUBLE_EQ(weight(s, "eyeBlinkRight"), 0.75);
  EXPECT_DOUBLE_EQ(weight(s, "eyeSquintLeft"), 0.0);
  s.gaze = Gaze::both(0, -45);
  EXPECT_DOUBLE_EQ(weight(s, "eyeLookDownLeft"), 1.0);  // clamped
}

}  // namespace
}  // namespace palpebra
