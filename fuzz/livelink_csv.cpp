// libFuzzer target: Live Link Face CSV (palpebra/io/livelink_csv.hpp
// parse_livelink_csv), then gaze_from_livelink on what loads: finite gaze,
// increasing times.
#include <cmath>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "palpebra/io/livelink_csv.hpp"

PALPEBRA_FUZZ_TARGET(livelink_csv) {
  using namespace palpebra;
  const io::LoadLimits l = fuzz::limits();
  Result<io::LiveLinkCapture> r = io::parse_livelink_csv(
      "fuzz.csv", std::string(reinterpret_cast<const char*>(data), size), 60, {l.max_file_bytes, l.max_csv_rows});
  if (fuzz::failed_properly(r, "fuzz.csv")) return false;
  const io::GazeRecording g = io::gaze_from_livelink(*r);
  if (g.samples.size() != r->frames.size()) fuzz::broken("gaze_from_livelink lost frames");
  for (size_t i = 0; i < g.samples.size(); ++i) {
    const io::GazeSample& s = g.samples[i];
    if (!std::isfinite(s.t_s)) fuzz::broken("a non-finite time");
    if (i > 0 && !(s.t_s > g.samples[i - 1].t_s)) fuzz::broken("times do not increase");
    for (int e = 0; e < 2; ++e)
      if (!(std::abs(s.gaze.eye[size_t(e)].yaw_deg) <= 90) || !(std::abs(s.gaze.eye[size_t(e)].pitch_deg) <= 90))
        fuzz::broken("a frame's gaze is not a finite eye rotation within ±90°");
  }
  return true;
}
