// libFuzzer target: Live Link Face CSV (palpebra/io/livelink_csv.hpp
// parse_livelink_csv), then import_livelink_gaze on what loads, with the
// default options (auto convention: the rotations cross-checked against the
// eyeLook* curves; the gaze held through blinks) and with flipped / keep:
// finite gaze within ±90°, increasing times, no frame lost.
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
  for (const io::LiveLinkImportOptions& o :
       {io::LiveLinkImportOptions{}, io::LiveLinkImportOptions{io::LiveLinkConvention::flipped, io::BlinkDip::keep}}) {
    const io::LiveLinkGaze imported = io::import_livelink_gaze(*r, o);
    const io::GazeRecording& g = imported.recording;
    if (g.samples.size() != r->frames.size()) fuzz::broken("import_livelink_gaze lost frames");
    for (const std::string& w : imported.warnings)
      if (w.empty()) fuzz::broken("an empty warning");
    for (size_t i = 0; i < g.samples.size(); ++i) {
      const io::GazeSample& s = g.samples[i];
      if (!std::isfinite(s.t_s)) fuzz::broken("a non-finite time");
      if (i > 0 && !(s.t_s > g.samples[i - 1].t_s)) fuzz::broken("times do not increase");
      for (int e = 0; e < 2; ++e)
        if (!(std::abs(s.gaze.eye[size_t(e)].yaw_deg) <= 90) || !(std::abs(s.gaze.eye[size_t(e)].pitch_deg) <= 90))
          fuzz::broken("a frame's gaze is not a finite eye rotation within ±90°");
    }
  }
  return true;
}
