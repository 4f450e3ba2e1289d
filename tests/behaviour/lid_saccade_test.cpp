// Lid saccades (Becker & Fuchs 1988; Guitton, Simard & Codere 1991): the lid
// starts 3-8 ms after the eye, upward lid saccades are slower than downward
// ones of the same size, peak velocity saturates near 450 deg/s, and the lid
// settles on the eye angle.
#include <gtest/gtest.h>

#include <cmath>

#include "behaviour_test_util.hpp"
#include "palpebra/behaviour/lid_dynamics.hpp"

using namespace palpebra;
using namespace behaviour_test;

namespace {
struct LidTrace {
  double eye_onset_ms = -1, lid_onset_ms = -1;
  double eye_peak = 0, lid_peak = 0;  // deg/s
  double final_gap = 0;               // |lid - eye| at the end (deg)
  double max_lag = 0;                 // max |lid - eye| (deg)
};
// A vertical saccade from pitch0 to pitch1 at t = 0.1 s, simulated at 1 kHz.
// Onset: first sample 0.05 deg away from the starting angle.
LidTrace vertical_saccade(double pitch0, double pitch1, double duration_s = 0.8) {
  BehaviourSpec s = quiet_spec(duration_s, 1000);
  s.timeline.push_back(TargetEvent{0.0, TargetKind::fixate, far_point(0, pitch0)});
  s.timeline.push_back(TargetEvent{0.1, TargetKind::fixate, far_point(0, pitch1)});
  const auto f = run(s);
  LidTrace r;
  const double e0 = f[0].gaze.eye[0].pitch_deg, l0 = f[0].lid_pitch_deg.value()[0][kUpperLid];
  for (size_t i = 1; i < f.size(); ++i) {
    const double e = f[i].gaze.eye[0].pitch_deg, l = f[i].lid_pitch_deg.value()[0][kUpperLid];
    if (r.eye_onset_ms < 0 && std::abs(e - e0) > 0.05) r.eye_onset_ms = f[i].t_s * 1000;
    if (r.lid_onset_ms < 0 && std::abs(l - l0) > 0.05) r.lid_onset_ms = f[i].t_s * 1000;
    r.eye_peak = std::max(r.eye_peak, std::abs(e - f[i - 1].gaze.eye[0].pitch_deg) * 1000);
    r.lid_peak = std::max(r.lid_peak, std::abs(l - f[i - 1].lid_pitch_deg.value()[0][kUpperLid]) * 1000);
    r.max_lag = std::max(r.max_lag, std::abs(l - e));
    EXPECT_EQ(l, f[i].lid_pitch_deg.value()[0][kLowerLid]);
  }
  r.final_gap = std::abs(f.back().lid_pitch_deg.value()[0][kUpperLid] - f.back().gaze.eye[0].pitch_deg);
  return r;
}
}  // namespace

// The lid starts 3-8 ms after its eye saccade, for up and down saccades of 5-25 deg.
TEST(LidSaccades, StartThreeToEightMillisecondsAfterTheEye) {
  for (double a : {5.0, 10.0, 15.0, 25.0})
    for (double dir : {1.0, -1.0}) {
      const LidTrace r = vertical_saccade(0, dir * a);
      ASSERT_GT(r.eye_onset_ms, 0);
      ASSERT_GT(r.lid_onset_ms, 0);
      const double latency = r.lid_onset_ms - r.eye_onset_ms;
      EXPECT_GE(latency, 3.0) << a << " " << dir;
      EXPECT_LE(latency, 8.0) << a << " " << dir;
    }
}

// Upward lid saccades have a lower peak velocity than downward ones of the same
// size; downward ones below saturation match the eye's.
TEST(LidSaccades, UpwardAreSlowerThanDownwardOfTheSameSize) {
  for (double a : {5.0, 10.0, 20.0}) {
    const LidTrace up = vertical_saccade(-a / 2, a / 2), down = vertical_saccade(a / 2, -a / 2);
    EXPECT_LT(up.lid_peak, 0.9 * down.lid_peak) << a;
    EXPECT_NEAR(down.lid_peak, down.eye_peak, 0.05 * down.eye_peak) << a;
    EXPECT_LT(up.lid_peak, up.eye_peak) << a;
  }
}

// Guitton et al. 1991: lid peak velocity saturates near 450 deg/s (a 40 deg
// downward eye saccade peaks at 470 deg/s; the lid stays at <= 450).
TEST(LidSaccades, PeakVelocitySaturatesNear450DegPerSecond) {
  const LidTrace r = vertical_saccade(20, -25);
  EXPECT_GT(r.eye_peak, 455.0);
  EXPECT_LE(r.lid_peak, 450.0 + 1e-6);
}

// The lid lags briefly, then settles where the eye is (Becker & Fuchs: equal
// average positions at rest): within 0.05 deg 0.7 s after the saccade.
TEST(LidSaccades, LidSettlesOnTheEyeAngle) {
  for (double target : {25.0, -30.0, 12.0}) {
    const LidTrace r = vertical_saccade(0, target);
    EXPECT_GT(r.max_lag, 0.3) << target;  // there is a lag to settle
    EXPECT_LT(r.final_gap, 0.05) << target;
  }
}

// Lid saccades off: the lid follows the eye pitch exactly.
TEST(LidSaccades, SwitchedOffTheLidFollowsTheEye) {
  BehaviourSpec s = quiet_spec(0.5, 1000);
  s.switches.lid_saccades = false;
  s.timeline.push_back(TargetEvent{0.0, TargetKind::fixate, far_point(0, 0)});
  s.timeline.push_back(TargetEvent{0.1, TargetKind::fixate, far_point(0, 20)});
  for (const FrameState& f : run(s)) EXPECT_EQ(f.lid_pitch_deg.value()[1][kUpperLid], f.gaze.eye[1].pitch_deg);
}

// LidDynamics alone, at 60 fps, on an imported gaze trace: a step down of 10 deg
// spread over 3 frames. The lid reaches the eye within a few frames downward,
// lags more upward, and settles in both cases; it never overshoots.
TEST(LidSaccades, LidDynamicsOnImportedGazeAtSixtyFps) {
  for (double dir : {-1.0, 1.0}) {
    LidDynamics lid;
    const double dt = 1.0 / 60;
    const double eye[] = {0, 0, 0, 3, 7, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10,
                          10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10, 10};
    double x = 0, lag_at_6 = 0;
    for (int i = 0; i < int(std::size(eye)); ++i) {
      x = lid.step(i * dt, dir * eye[i]);
      EXPECT_LE(dir * x, 10.0 + 1e-9);
      if (i == 6) lag_at_6 = std::abs(dir * 10 - x);
    }
    EXPECT_NEAR(x, dir * 10, 0.05);
    if (dir < 0) EXPECT_LT(lag_at_6, 0.2);
    else EXPECT_GT(lag_at_6, 0.5);
  }
}
