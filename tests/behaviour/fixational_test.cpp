// Fixational eye movements (Duchowski et al., "Eye Animation"): drift and
// tremor as 1/f noise, microsaccades of 0.1-0.3 deg; subtle overall.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>

#include "behaviour_test_util.hpp"
#include "palpebra/behaviour/fixational_motion.hpp"

using namespace palpebra;
using namespace behaviour_test;

// The Voss-McCartney generator is pink: averaged periodogram power falls as
// 1/f (log-log slope -1 +- 0.25) over 5 octaves, and its RMS is 1.
TEST(FixationalMotion, NoiseIsPinkWithUnitRms) {
  PinkNoise noise(Pcg32(3, 7));
  const int seg = 1024, nseg = 128;
  const int bins[] = {4, 8, 16, 32, 64, 128};
  double power[6] = {};
  double s2 = 0;
  std::vector<double> x(seg);
  for (int k = 0; k < nseg; ++k) {
    for (int i = 0; i < seg; ++i) {
      x[i] = noise.next();
      s2 += x[i] * x[i];
    }
    for (int b = 0; b < 6; ++b) {
      std::complex<double> acc = 0;
      for (int i = 0; i < seg; ++i) {
        const double w = 0.5 - 0.5 * std::cos(2 * M_PI * i / seg);  // Hann window
        acc += w * x[i] * std::polar(1.0, -2 * M_PI * bins[b] * i / seg);
      }
      power[b] += std::norm(acc) / nseg;
    }
  }
  EXPECT_NEAR(std::sqrt(s2 / (seg * nseg)), 1.0, 0.05);
  // Least-squares slope of log P against log f.
  double mx = 0, my = 0;
  for (int b = 0; b < 6; ++b) {
    mx += std::log(bins[b]) / 6;
    my += std::log(power[b]) / 6;
  }
  double sxy = 0, sxx = 0;
  for (int b = 0; b < 6; ++b) {
    sxy += (std::log(bins[b]) - mx) * (std::log(power[b]) - my);
    sxx += (std::log(bins[b]) - mx) * (std::log(bins[b]) - mx);
  }
  EXPECT_NEAR(sxy / sxx, -1.0, 0.25);
}

// Holding a fixation for 10 min at 200 fps: the eyes stay within a few tenths
// of a degree of the target (RMS 0.05-0.3 deg, never beyond 1 deg), and
// microsaccades come at the set rate (1.2/s, Poisson: within 4 sqrt(N)).
TEST(FixationalMotion, FixationIsSubtleWithMicrosaccadesAtTheSetRate) {
  BehaviourSpec s = quiet_spec(600, 200);
  s.switches.micro_movements = true;
  s.timeline.push_back(TargetEvent{0.0, TargetKind::fixate, far_point(0, 0)});
  const Gaze target = look_at(forward_eyes(), far_point(0, 0));
  double s2 = 0, worst = 0;
  int n = 0, micro = 0;
  for (const FrameState& f : run(s)) {
    const double d = std::hypot(f.gaze.eye[0].yaw_deg - target.eye[0].yaw_deg,
                                f.gaze.eye[0].pitch_deg - target.eye[0].pitch_deg);
    s2 += d * d;
    worst = std::max(worst, d);
    ++n;
    micro += (f.events & kEventMicrosaccade) != 0;
    // Conjugate: both eyes move by the same amount.
    EXPECT_NEAR(f.gaze.eye[0].yaw_deg - target.eye[0].yaw_deg, f.gaze.eye[1].yaw_deg - target.eye[1].yaw_deg, 1e-9);
  }
  const double rms = std::sqrt(s2 / n);
  EXPECT_GT(rms, 0.05);
  EXPECT_LT(rms, 0.3);
  EXPECT_LT(worst, 1.0);
  const double expected = 1.2 * 600;
  EXPECT_NEAR(micro, expected, 4 * std::sqrt(expected));
}

// Every frame of a long idle run (all features) stays within the oculomotor
// range, with closure in [0, 1].
TEST(FixationalMotion, EveryFrameStaysWithinRange) {
  BehaviourSpec s;
  s.duration_s = 1800;
  s.fps = 60;
  s.mode = GazeMode::thinking;
  s.partner_mm = Vec3(0, 300, 600);  // high up: aversions push against the limit
  s.switches.lid_drift = true;
  for (const FrameState& f : run(s)) {
    for (int i = 0; i < 2; ++i) {
      EXPECT_LE(std::abs(f.gaze.eye[i].yaw_deg), s.limits.horizontal_deg);
      EXPECT_LE(f.gaze.eye[i].pitch_deg, s.limits.up_deg);
      EXPECT_GE(f.gaze.eye[i].pitch_deg, -s.limits.down_deg);
      EXPECT_GE(f.blink[i], 0.0);
      EXPECT_LE(f.blink[i], 1.0);
      ASSERT_TRUE(std::isfinite(f.lid_pitch_deg.value()[i][0]) && std::isfinite(f.lid_pitch_deg.value()[i][1]));
    }
  }
}
