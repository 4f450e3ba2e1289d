// Holding a tracked gaze through the blinks (io/blink_gaze_hold.hpp).
#include "palpebra/io/blink_gaze_hold.hpp"

namespace palpebra::io {

std::vector<TimeSpan> blink_spans(const GazeRecording& rec, int eye, const BlinkSpanRule& rule) {
  std::vector<TimeSpan> spans;
  if (!rec.has_blink) return spans;
  const auto& s = rec.samples;
  for (size_t i = 0; i < s.size();) {
    if (!(s[i].blink[size_t(eye)] > rule.closed_above)) {
      ++i;
      continue;
    }
    size_t j = i;
    while (j + 1 < s.size() && s[j + 1].blink[size_t(eye)] > rule.closed_above) ++j;
    const TimeSpan span{s[i].t_s - rule.widen_s, s[j].t_s + rule.widen_s};
    if (!spans.empty() && span.start_s <= spans.back().end_s)
      spans.back().end_s = span.end_s;  // overlapping once widened: one span
    else
      spans.push_back(span);
    i = j + 1;
  }
  return spans;
}

size_t hold_gaze_through_blinks(GazeRecording& rec, const BlinkSpanRule& rule) {
  auto& s = rec.samples;
  size_t held = 0;
  for (int eye = 0; eye < 2; ++eye) {
    for (const TimeSpan& span : blink_spans(rec, eye, rule)) {
      // Samples [first, last] lie inside the span; first - 1 and last + 1 are its neighbours.
      size_t first = 0;
      while (first < s.size() && s[first].t_s < span.start_s) ++first;
      size_t last = first;
      while (last + 1 < s.size() && s[last + 1].t_s <= span.end_s) ++last;
      const bool before = first > 0, after = last + 1 < s.size();
      if (!before && !after) continue;  // the whole clip is one blink: nothing to hold it to
      const EyeAngles a = before ? s[first - 1].gaze.eye[size_t(eye)] : s[last + 1].gaze.eye[size_t(eye)];
      const EyeAngles b = after ? s[last + 1].gaze.eye[size_t(eye)] : a;
      const double ta = before ? s[first - 1].t_s : s[first].t_s;
      const double tb = after ? s[last + 1].t_s : ta;
      for (size_t i = first; i <= last; ++i) {
        const double u = tb > ta ? (s[i].t_s - ta) / (tb - ta) : 0.0;
        EyeAngles& g = s[i].gaze.eye[size_t(eye)];
        g.yaw_deg = a.yaw_deg + (b.yaw_deg - a.yaw_deg) * u;
        g.pitch_deg = a.pitch_deg + (b.pitch_deg - a.pitch_deg) * u;
      }
      ++held;
    }
  }
  return held;
}

}  // namespace palpebra::io
