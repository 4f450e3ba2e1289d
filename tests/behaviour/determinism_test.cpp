// Determinism: the same spec and seed give bit-identical frames; a different
// seed gives different ones; the event timeline does not depend on the frame rate.
#include <gtest/gtest.h>

#include <cstring>

#include "behaviour_test_util.hpp"

using namespace palpebra;
using namespace behaviour_test;

namespace {
bool identical(const FrameState& a, const FrameState& b) {
  return std::memcmp(&a.t_s, &b.t_s, sizeof(double)) == 0 && std::memcmp(&a.gaze, &b.gaze, sizeof(Gaze)) == 0 &&
         std::memcmp(a.blink.data(), b.blink.data(), sizeof(a.blink)) == 0 &&
         std::memcmp(a.lid_pitch_deg.value().data(), b.lid_pitch_deg.value().data(), sizeof(a.lid_pitch_deg.value())) == 0 &&
         a.events == b.events && a.mutual_gaze == b.mutual_gaze;
}
BehaviourSpec everything_on(uint64_t seed) {
  BehaviourSpec s;
  s.duration_s = 120;
  s.fps = 60;
  s.seed = seed;
  s.switches.lid_drift = true;
  s.timeline.push_back(TargetEvent{30, TargetKind::fixate, Vec3(0, -100, 300)});
  TargetEvent p{40, TargetKind::pursue};
  p.path = {{0, Vec3(-300, 0, 800)}, {2, Vec3(300, 100, 800)}, {4, Vec3(0, 0, 600)}};
  p.interpolation = PathInterpolation::cubic;
  s.timeline.push_back(p);
  TargetEvent idle{50, TargetKind::idle};
  idle.mode = GazeMode::thinking;
  s.timeline.push_back(idle);
  return s;
}
}  // namespace

TEST(Determinism, SameSpecAndSeedGiveIdenticalFrames) {
  const auto a = run(everything_on(5)), b = run(everything_on(5));
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), size_t(120 * 60 + 1));
  for (size_t i = 0; i < a.size(); ++i) ASSERT_TRUE(identical(a[i], b[i])) << "frame " << i;
}

TEST(Determinism, DifferentSeedGivesDifferentFrames) {
  const auto a = run(everything_on(5)), b = run(everything_on(6));
  size_t differ = 0;
  for (size_t i = 0; i < a.size(); ++i) differ += !identical(a[i], b[i]);
  EXPECT_GT(differ, a.size() / 2);
}

// Stepping the engine gives exactly what simulate() gives.
TEST(Determinism, StepMatchesSimulate) {
  const BehaviourSpec s = everything_on(9);
  const auto all = run(s);
  auto e = BehaviourEngine::create(s, forward_eyes());
  for (size_t i = 0; i < all.size(); ++i) ASSERT_TRUE(identical(e->step(), all[i]));
  EXPECT_TRUE(e->done());
}

// Idle saccades and blinks are drawn in continuous time: at 60 and 600 fps the
// same events happen, in the frame that contains their time.
TEST(Determinism, EventTimelineDoesNotDependOnFrameRate) {
  auto events = [](double fps) {
    BehaviourSpec s;
    s.duration_s = 60;
    s.fps = fps;
    s.seed = 3;
    std::vector<std::pair<double, uint32_t>> out;
    for (const FrameState& f : run(s))
      if (f.events & (kEventSaccade | kEventBlink)) out.push_back({f.t_s, f.events & (kEventSaccade | kEventBlink)});
    return out;
  };
  const auto slow = events(60), fast = events(600);
  // Count each kind; times agree to within a 60 fps frame.
  auto count = [](const auto& v, uint32_t bit) {
    int n = 0;
    for (auto& e : v) n += (e.second & bit) != 0;
    return n;
  };
  EXPECT_EQ(count(slow, kEventSaccade), count(fast, kEventSaccade));
  EXPECT_EQ(count(slow, kEventBlink), count(fast, kEventBlink));
  EXPECT_GT(count(slow, kEventSaccade), 10);
  size_t j = 0;
  for (auto& e : slow) {
    if (!(e.second & kEventSaccade)) continue;
    while (j < fast.size() && !(fast[j].second & kEventSaccade)) ++j;
    ASSERT_LT(j, fast.size());
    EXPECT_NEAR(fast[j].first, e.first, 1.0 / 60 + 1e-9);
    ++j;
  }
}

// A bad spec is refused with the field named.
TEST(Determinism, InvalidSpecNamesTheField) {
  BehaviourSpec s;
  s.fps = 0;
  auto r = BehaviourEngine::create(s, forward_eyes());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("fps"), std::string::npos) << r.error().message;
  s = BehaviourSpec{};
  TargetEvent p{1, TargetKind::pursue};
  p.path = {{0, Vec3(0, 0, 500)}, {0, Vec3(10, 0, 500)}};
  s.timeline.push_back(p);
  r = BehaviourEngine::create(s, forward_eyes());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("timeline[0].path[1].t_s"), std::string::npos) << r.error().message;
  s = BehaviourSpec{};
  s.timeline.push_back(TargetEvent{1, TargetKind::fixate});
  r = BehaviourEngine::create(s, forward_eyes());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("timeline[0]: a fixate event needs point_mm"), std::string::npos);
  s = BehaviourSpec{};
  s.blink.rate_per_min = -3;
  r = BehaviourEngine::create(s, forward_eyes());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("blink.rate_per_min"), std::string::npos);
}
