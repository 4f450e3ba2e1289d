// Expressions scheduled over time in the behaviour spec: onset, apex and
// offset ramps; errors that name the line and field; and the gaze and blinks of
// a seed unchanged by adding expressions (they draw no random numbers).
#include <gtest/gtest.h>

#include <cmath>

#include "palpebra/behaviour/behaviour_engine.hpp"
#include "palpebra/expressions/expression_schedule.hpp"
#include "palpebra/io/behaviour_spec_file.hpp"

using namespace palpebra;

TEST(ExpressionSchedule, EnvelopeRisesHoldsAndFalls) {
  ExpressionEvent e;
  e.t_s = 1;
  e.onset_s = 0.2;
  e.hold_s = 1;
  e.offset_s = 0.5;
  EXPECT_EQ(expression_envelope(e, 0.99), 0);
  EXPECT_NEAR(expression_envelope(e, 1.1), 0.5, 1e-12);  // smoothstep midpoint
  EXPECT_EQ(expression_envelope(e, 1.2), 1);
  EXPECT_EQ(expression_envelope(e, 2.1), 1);
  EXPECT_NEAR(expression_envelope(e, 2.45), 0.5, 1e-12);
  EXPECT_EQ(expression_envelope(e, 2.7), 0);
  // Monotone rise.
  double prev = 0;
  for (double t = 1; t <= 1.2; t += 0.01) {
    EXPECT_GE(expression_envelope(e, t), prev);
    prev = expression_envelope(e, t);
  }
  // Endless hold by default.
  ExpressionEvent forever;
  EXPECT_EQ(expression_envelope(forever, 1e5), 1);
  // Overlaps add, clamped to 1.
  ExpressionEvent a, b;
  a.peak.set(ActionUnit::au5, 0.7);
  b.peak.set(ActionUnit::au5, 0.7);
  a.onset_s = b.onset_s = 0;
  EXPECT_EQ(expression_at({a, b}, 1.0).at(ActionUnit::au5, Side::left), 1.0);
}

TEST(ExpressionSchedule, SpecFileSchedulesEmotionsAndActionUnits) {
  const char* toml = R"(
duration_s = 4
fps = 50
[[expression]]
t_s = 1
emotion = "surprise"
intensity = 0.8
onset_s = 0.2
hold_s = 1
offset_s = 0.4
[[expression]]
t_s = 2
au = "7R:0.6"
onset_s = 0
)";
  auto spec = io::parse_behaviour_spec_toml(toml, "scene.toml");
  ASSERT_TRUE(spec.ok()) << spec.error().message;
  ASSERT_EQ(spec->expressions.size(), 2u);
  auto frames = simulate(*spec, average_adult_eyes());
  ASSERT_TRUE(frames.ok()) << frames.error().message;
  auto at = [&](double t) { return (*frames)[size_t(std::lround(t * 50))].expression; };
  EXPECT_TRUE(at(0.5).is_zero());
  EXPECT_DOUBLE_EQ(at(1.5).at(ActionUnit::au1, Side::left), 0.8);
  EXPECT_DOUBLE_EQ(at(1.5).at(ActionUnit::au5, Side::right), 0.8);
  EXPECT_EQ(at(2.5).at(ActionUnit::au7, Side::left), 0.0);
  EXPECT_DOUBLE_EQ(at(2.5).at(ActionUnit::au7, Side::right), 0.6);
  EXPECT_EQ(at(3.0).at(ActionUnit::au1, Side::left), 0.0);  // surprise gone after 1 + 0.2 + 1 + 0.4 s
  // The frame's expression reaches the eyelid engine's state.
  EXPECT_DOUBLE_EQ((*frames)[75].expression.at(ActionUnit::au1, Side::left), 0.8);

  // The same spec without the expressions: the same gaze and blinks, bit for bit.
  BehaviourSpec plain = *spec;
  plain.expressions.clear();
  auto plain_frames = simulate(plain, average_adult_eyes());
  ASSERT_TRUE(plain_frames.ok());
  ASSERT_EQ(plain_frames->size(), frames->size());
  for (size_t i = 0; i < frames->size(); ++i) {
    EXPECT_EQ((*frames)[i].gaze.eye[0].yaw_deg, (*plain_frames)[i].gaze.eye[0].yaw_deg);
    EXPECT_EQ((*frames)[i].blink, (*plain_frames)[i].blink);
  }
}

TEST(ExpressionSchedule, SpecErrorsNameTheLineAndField) {
  struct Case {
    const char* toml;
    const char* expect;
  } cases[] = {
      {"[[expression]]\nt_s = 1\nau = \"3:0.5\"\n", "scene.toml:3:6: expression[0].au: action units, item 1 '3:0.5': unknown AU 3"},
      {"[[expression]]\nt_s = 1\nemotion = \"joy\"\n", "scene.toml:3:11: expression[0].emotion: unknown emotion 'joy'"},
      {"[[expression]]\nt_s = 1\nemotion = \"fear\"\nintensity = 2\n", "scene.toml:4:13: expression[0].intensity: expected an intensity in [0, 1]"},
      {"[[expression]]\nt_s = 1\nau = \"5:1\"\nonset_s = -1\n", "scene.toml:4:11: expression[0].onset_s: expected a duration >= 0 s"},
      {"[[expression]]\nau = \"5:1\"\n", "expression[0]: missing t_s"},
      {"[[expression]]\nt_s = 1\n", "expression[0]: expected emotion"},
      {"[[expression]]\nt_s = 1\nau = \"5:1\"\nramp = 2\n", "scene.toml:4:8: expression[0].ramp: unknown field"},
      {"[[expression]]\nt_s = -2\nau = \"5:1\"\n", "scene.toml:2:7: expression[0].t_s: expected a time in [0, 1e6] s"},
  };
  for (const Case& c : cases) {
    auto r = io::parse_behaviour_spec_toml(c.toml, "scene.toml");
    ASSERT_FALSE(r.ok()) << c.toml;
    EXPECT_NE(r.error().message.find(c.expect), std::string::npos) << c.toml << "\n" << r.error().message;
  }
}
