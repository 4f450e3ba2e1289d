// The dataset's per-sample variation (palpebra/dataset/sample_variation.hpp):
// a pure function of (seed, index), within its documented ranges.
#include <gtest/gtest.h>

#include <set>

#include "palpebra/dataset/sample_seed.hpp"
#include "palpebra/dataset/sample_variation.hpp"

namespace palpebra::dataset {
namespace {

bool same(const SampleVariation& a, const SampleVariation& b) {
  return a.head == b.head && a.fixation_mm == b.fixation_mm && a.camera.yaw_deg == b.camera.yaw_deg &&
         a.camera.target_offset_mm == b.camera.target_offset_mm && a.lighting.key_azimuth_deg == b.lighting.key_azimuth_deg &&
         a.lighting.background_top == b.lighting.background_top && a.iris_colour == b.iris_colour &&
         a.skin_colour == b.skin_colour && a.pupil_diameter_mm == b.pupil_diameter_mm && a.blink == b.blink &&
         a.expression.intensity == b.expression.intensity;
}

// Contract: counter-based. Sample i drawn alone, after other samples, or in
// another order is the same bit for bit; the next index and the next seed differ.
TEST(SampleVariation, DependsOnlyOnSeedAndIndex) {
  const SampleVariation alone = draw_sample_variation(7, 42, 3);
  for (uint64_t i = 0; i < 42; ++i) (void)draw_sample_variation(7, i, 3);
  EXPECT_TRUE(same(alone, draw_sample_variation(7, 42, 3)));
  EXPECT_FALSE(same(alone, draw_sample_variation(7, 43, 3)));
  EXPECT_FALSE(same(alone, draw_sample_variation(8, 42, 3)));
  // Neighbouring indices get unrelated stream seeds.
  std::set<uint64_t> seeds;
  for (uint64_t i = 0; i < 1000; ++i) seeds.insert(sample_seed(7, i));
  EXPECT_EQ(seeds.size(), 1000u);
}

// Contract: the ranges of sample_variation.hpp over many draws: gaze within
// 0.8 of GazeLimits (+-36 deg across, +28 up, -36 down), fixation 250..3000 mm,
// camera orbit within +-20 / +-15 / +-10 deg, pupil 2..8 mm, blink in [0, 1] in
// its bands (about 70 % open, 10 % closed), every head drawn, AUs in [0, 1],
// colours in [0, 1].
TEST(SampleVariation, StaysWithinItsRanges) {
  const int n = 2000;
  int open = 0, closed = 0;
  std::set<int> heads;
  double yaw_lo = 1e9, yaw_hi = -1e9, pitch_lo = 1e9, pitch_hi = -1e9;
  for (int i = 0; i < n; ++i) {
    const SampleVariation v = draw_sample_variation(11, uint64_t(i), 4);
    heads.insert(v.head);
    yaw_lo = std::min(yaw_lo, v.gaze_yaw_deg), yaw_hi = std::max(yaw_hi, v.gaze_yaw_deg);
    pitch_lo = std::min(pitch_lo, v.gaze_pitch_deg), pitch_hi = std::max(pitch_hi, v.gaze_pitch_deg);
    EXPECT_GE(v.fixation_distance_mm, 250 - 1e-9);
    EXPECT_LE(v.fixation_distance_mm, 3000 + 1e-9);
    EXPECT_NEAR(v.fixation_mm.norm(), v.fixation_distance_mm, 1e-6);
    EXPECT_LE(std::abs(v.camera.yaw_deg), 20);
    EXPECT_LE(std::abs(v.camera.pitch_deg), 15);
    EXPECT_LE(std::abs(v.camera.roll_deg), 10);
    EXPECT_GE(v.pupil_diameter_mm, 2);
    EXPECT_LE(v.pupil_diameter_mm, 8);
    EXPECT_GE(v.blink, 0);
    EXPECT_LE(v.blink, 1);
    open += v.blink <= 0.3;
    closed += v.blink >= 0.95;
    for (const auto& au : v.expression.intensity)
      for (double x : au) EXPECT_TRUE(x >= 0 && x <= 1);
    for (int k = 0; k < 3; ++k) {
      EXPECT_TRUE(v.iris_colour[k] >= 0 && v.iris_colour[k] <= 1);
      EXPECT_TRUE(v.skin_colour[k] >= 0 && v.skin_colour[k] <= 1);
      EXPECT_TRUE(v.lighting.background_top[k] >= 0 && v.lighting.background_top[k] <= 1);
    }
  }
  EXPECT_EQ(heads.size(), 4u);
  EXPECT_LT(yaw_lo, -33);
  EXPECT_GT(yaw_hi, 33);
  EXPECT_GE(yaw_lo, -36);
  EXPECT_LE(yaw_hi, 36);
  EXPECT_LT(pitch_lo, -33);
  EXPECT_GE(pitch_lo, -36);
  EXPECT_GT(pitch_hi, 25);
  EXPECT_LE(pitch_hi, 28);
  EXPECT_NEAR(double(open) / n, 0.70, 0.04);
  EXPECT_NEAR(double(closed) / n, 0.10, 0.03);
}

}  // namespace
}  // namespace palpebra::dataset
