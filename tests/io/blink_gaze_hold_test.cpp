// Holding the tracked gaze through blinks (io/blink_gaze_hold.hpp): ARKit
// reports the eyes dipping down while the lids close; through each blink span
// (blink > 0.5, widened by 30 ms each side) the gaze is interpolated between
// the span's neighbours, so the lids are not closed twice.
#include <gtest/gtest.h>

#include <cmath>

#include "palpebra/geometry/vec.hpp"
#include "palpebra/io/blink_gaze_hold.hpp"
#include "palpebra/io/livelink_csv.hpp"

using namespace palpebra;
using namespace palpebra::io;

namespace {
size_t col(const char* name) { return size_t(livelink_column_index(name)); }

// The true gaze of the synthetic capture: a slow, linear sweep (so linear
// interpolation across a span recovers it exactly), in palpebra's angles.
EyeAngles truth(double t) { return {-4 + 10 * t, 6 - 8 * t}; }

// A 1 s Live Link capture at 60 fps in the device convention (pitch + down,
// yaw + toward the subject's right). The left eye blinks: EyeBlinkLeft 0.9 on
// frames 30..33, 0.3 on frames 28 and 35 (lid moving, not closed). Like the
// device, the tracker reads the closing lid as a downgaze: the left eye's pitch
// dips 8° down on every frame within 30 ms of the closed frames (28 is 33 ms
// before frame 30: outside; 29 and 34 inside). The right eye does not blink.
LiveLinkCapture capture_with_dip() {
  LiveLinkCapture cap;
  for (int i = 0; i < 60; ++i) {
    LiveLinkFrame f;
    f.t_s = i / 60.0;
    const EyeAngles g = truth(f.t_s);
    const double blink = (i >= 30 && i <= 33) ? 0.9 : (i == 28 || i == 35) ? 0.3 : 0.0;
    const double dip = (i >= 29 && i <= 34) ? 8 : 0;
    f.values[col("EyeBlinkLeft")] = float(blink);
    f.values[col("LeftEyePitch")] = float(deg_to_rad(-(g.pitch_deg - dip)));
    f.values[col("LeftEyeYaw")] = float(deg_to_rad(-g.yaw_deg));
    f.values[col("RightEyePitch")] = float(deg_to_rad(-g.pitch_deg));
    f.values[col("RightEyeYaw")] = float(deg_to_rad(-g.yaw_deg));
    cap.frames.push_back(f);
  }
  // No eyeLook* curves: the gaze comes from the rotations, unchecked.
  for (const char* c : {"EyeLookDownLeft", "EyeLookInLeft", "EyeLookOutLeft", "EyeLookUpLeft", "EyeLookDownRight",
                        "EyeLookInRight", "EyeLookOutRight", "EyeLookUpRight"})
    cap.absent[col(c)] = true;
  return cap;
}
}  // namespace

// The span of frames 30..33 (0.5 .. 0.55 s) widened by 30 ms: [0.47, 0.58] s;
// the right eye has none.
TEST(BlinkGazeHold, BlinkSpanIsTheClosedRunWidenedBy30Ms) {
  const GazeRecording rec = gaze_from_livelink(capture_with_dip(), {LiveLinkConvention::device, BlinkDip::keep});
  const auto spans = blink_spans(rec, 0);
  ASSERT_EQ(spans.size(), 1u);
  EXPECT_NEAR(spans[0].start_s, 30 / 60.0 - 0.030, 1e-12);
  EXPECT_NEAR(spans[0].end_s, 33 / 60.0 + 0.030, 1e-12);
  EXPECT_TRUE(blink_spans(rec, 1).empty());
}

// Hold (the default) removes the dip: every frame of the blinking eye follows
// the true gaze within float rounding (1e-4°), while keep shows the 8° dip;
// frames outside the span (28, 35) are the tracked ones, untouched, and the
// right eye (no blink) is the same either way.
TEST(BlinkGazeHold, HoldRemovesTheTrackedDipThroughTheBlink) {
  const LiveLinkCapture cap = capture_with_dip();
  const LiveLinkGaze held = import_livelink_gaze(cap);  // defaults: automatic, hold
  const GazeRecording kept = gaze_from_livelink(cap, {LiveLinkConvention::automatic, BlinkDip::keep});
  EXPECT_EQ(held.held_blinks, 1u);
  double worst_held = 0, worst_kept = 0;
  for (size_t i = 0; i < cap.frames.size(); ++i) {
    const EyeAngles t = truth(cap.frames[i].t_s);
    const EyeAngles& h = held.recording.samples[i].gaze[Side::left];
    worst_held = std::max({worst_held, std::abs(h.pitch_deg - t.pitch_deg), std::abs(h.yaw_deg - t.yaw_deg)});
    worst_kept = std::max(worst_kept, std::abs(kept.samples[i].gaze[Side::left].pitch_deg - t.pitch_deg));
    EXPECT_EQ(held.recording.samples[i].gaze[Side::right].pitch_deg, kept.samples[i].gaze[Side::right].pitch_deg);
    EXPECT_EQ(held.recording.samples[i].blink[0], kept.samples[i].blink[0]);
  }
  EXPECT_LT(worst_held, 1e-4);
  EXPECT_NEAR(worst_kept, 8, 1e-4);
  for (size_t i : {28u, 35u}) EXPECT_EQ(held.recording.samples[i].gaze[Side::left].pitch_deg, kept.samples[i].gaze[Side::left].pitch_deg);
  for (size_t i : {29u, 34u}) EXPECT_GT(held.recording.samples[i].gaze[Side::left].pitch_deg, kept.samples[i].gaze[Side::left].pitch_deg + 7);
}

// At a clip's edges a span has one neighbour: its gaze is held constant. Two
// closed runs 40 ms apart overlap once widened and are one span.
TEST(BlinkGazeHold, SpansAtTheEdgesHoldTheOneNeighbourAndOverlappingSpansMerge) {
  GazeRecording rec;
  rec.has_blink = true;
  for (int i = 0; i < 20; ++i) {
    GazeSample s;
    s.t_s = i * 0.02;
    s.gaze = Gaze::both(i, -i);
    const bool closed = i <= 1 || i == 10 || i == 12;
    s.blink = {closed ? 1.0 : 0.0, 0.0};
    rec.samples.push_back(s);
  }
  const auto spans = blink_spans(rec, 0);
  ASSERT_EQ(spans.size(), 2u);
  EXPECT_NEAR(spans[1].start_s, 0.2 - 0.03, 1e-12);
  EXPECT_NEAR(spans[1].end_s, 0.24 + 0.03, 1e-12);
  EXPECT_EQ(hold_gaze_through_blinks(rec), 2u);
  // Frames 0..2 (to 0.02 + 0.03 s) hold frame 3's gaze.
  for (int i = 0; i <= 2; ++i) EXPECT_DOUBLE_EQ(rec.samples[size_t(i)].gaze[Side::left].yaw_deg, 3) << i;
  // Frames 9..13 lie between frames 8 and 14 and follow their line (yaw = frame index).
  for (int i = 9; i <= 13; ++i) EXPECT_NEAR(rec.samples[size_t(i)].gaze[Side::left].yaw_deg, i, 1e-12) << i;
  EXPECT_DOUBLE_EQ(rec.samples[0].gaze[Side::right].yaw_deg, 0);  // the right eye did not blink
}
