// libFuzzer target: gaze CSV (palpebra/io/gaze_csv.hpp parse_gaze_csv). What
// loads has strictly increasing times, finite angles and blinks in [0, 1].
#include <cmath>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "palpebra/io/gaze_csv.hpp"

PALPEBRA_FUZZ_TARGET(gaze_csv) {
  using namespace palpebra;
  const io::LoadLimits l = fuzz::limits();
  Result<io::GazeRecording> r =
      io::parse_gaze_csv("fuzz.csv", std::string(reinterpret_cast<const char*>(data), size), {l.max_file_bytes, l.max_csv_rows});
  if (fuzz::failed_properly(r, "fuzz.csv")) return false;
  if (r->samples.empty()) fuzz::broken("an empty recording loaded");
  for (size_t i = 0; i < r->samples.size(); ++i) {
    const io::GazeSample& s = r->samples[i];
    if (!std::isfinite(s.t_s)) fuzz::broken("a non-finite time");
    if (i > 0 && !(s.t_s > r->samples[i - 1].t_s)) fuzz::broken("times do not increase");
    for (int e = 0; e < 2; ++e)
      if (!std::isfinite(s.gaze.eye[size_t(e)].yaw_deg) || !std::isfinite(s.gaze.eye[size_t(e)].pitch_deg) ||
          !(s.blink[size_t(e)] >= 0 && s.blink[size_t(e)] <= 1))
        fuzz::broken("a sample has a non-finite angle or a blink outside [0, 1]");
  }
  return true;
}
