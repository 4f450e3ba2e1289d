// Imported gaze gets lid saccades, and blinks unless the input has its own.
#include <gtest/gtest.h>

#include "palpebra/behaviour/imported_gaze.hpp"

using namespace palpebra;

// A 60 fps capture with a downward 15 deg saccade: the lid lags by no more than
// the saccade itself and then sits on the eye; with no blink column, blinks
// appear at about the set rate (60 s, 17/min: within 4 sd of a log-normal
// renewal count).
TEST(ImportedGaze, AddsLidSaccadesAndBlinks) {
  ImportedGazeOptions o;
  o.seed = 4;
  ImportedGazeAnimator a(o);
  int blinks = 0;
  double max_lag = 0, final_gap = 1;
  for (int n = 0; n <= 60 * 60; ++n) {
    const double t = n / 60.0;
    const double pitch = t < 1.0 ? 0.0 : t < 1.05 ? -15.0 * (t - 1.0) / 0.05 : -15.0;
    const FrameState f = a.step(t, Gaze::both(0, pitch));
    blinks += (f.events & kEventBlink) != 0;
    if (t < 2.0) max_lag = std::max(max_lag, std::abs(f.lid_pitch_deg.value()[0][0] - pitch));
    if (t > 1.5 && t < 2.0) final_gap = std::abs(f.lid_pitch_deg.value()[0][0] - pitch);
  }
  EXPECT_GT(max_lag, 0.1);
  EXPECT_LT(max_lag, 15.0);
  EXPECT_LT(final_gap, 0.01);
  EXPECT_NEAR(blinks, 17, 4 * 0.53 * std::sqrt(17.0));
}

// With a blink column the input's closure is used as is, and no blinks are added.
TEST(ImportedGaze, UsesTheInputBlinkColumn) {
  ImportedGazeAnimator a(ImportedGazeOptions{});
  for (int n = 0; n < 600; ++n) {
    const double c = (n % 100) / 100.0;
    const FrameState f = a.step(n / 60.0, Gaze::both(5, 5), std::array<double, 2>{c, c});
    EXPECT_EQ(f.blink[0], c);
    EXPECT_EQ(f.events & kEventBlink, 0u);
    EXPECT_EQ(f.gaze.eye[0].pitch_deg, 5.0);  // no dip added
  }
}
