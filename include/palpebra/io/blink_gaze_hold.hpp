// palpebra/io/blink_gaze_hold.hpp: holding a tracked gaze through the blinks.
//
// Face trackers read a closing lid as the eye turning down: ARKit reports the
// eyes dipping during a blink (in two real Live Link Face captures LeftEyePitch,
// + down on the device, correlates +0.84 and +0.73 with EyeBlinkLeft; also
// reported as VSeeFace issue #30 and Unity arfoundation-samples issue #810).
// Played back as it is, the dip closes the lids twice, once by the blink and
// once by the false downgaze. Through each blink span the gaze is therefore
// held: interpolated linearly in time between the last sample before the span
// and the first after it.
//
// A blink span is a run of samples whose blink exceeds `closed_above` (0.5),
// widened by `widen_s` (30 ms) on each side, the lid being on its way down and
// up there already; spans that overlap once widened are one span. Each eye is
// held through its own spans (a wink leaves the open eye's gaze as tracked).
#pragma once

#include <cstddef>
#include <vector>

#include "palpebra/io/gaze_csv.hpp"

namespace palpebra::io {

struct BlinkSpanRule {
  double closed_above = 0.5;  // blink closure that counts as a blink
  double widen_s = 0.030;     // seconds added on each side of the closed run
};

struct TimeSpan {
  double start_s = 0, end_s = 0;  // inclusive
};

// The blink spans of one eye (0 left, 1 right) of a recording with blinks, in
// time order; none when the recording has no blink column.
std::vector<TimeSpan> blink_spans(const GazeRecording& recording, int eye, const BlinkSpanRule& rule = {});

// Holds each eye's gaze through its blink spans (above). Samples inside a span
// get the gaze interpolated between the span's neighbouring samples, or the one
// neighbour's gaze held at a clip's start or end; a span covering the whole clip
// is left as it is. Blinks and times are unchanged. Returns the number of spans
// held, both eyes counted.
size_t hold_gaze_through_blinks(GazeRecording& recording, const BlinkSpanRule& rule = {});

}  // namespace palpebra::io
