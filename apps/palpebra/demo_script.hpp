// The demo's script (`palpebra demo`): 20 s by default of the head listening,
// looking around, reading, blinking at downgaze, surprised and thinking, as a
// behaviour spec, and the name of the segment under way at each time (the
// video's caption shows it as the mode).
#pragma once

#include <string>
#include <vector>

#include "palpebra/behaviour/behaviour_spec.hpp"

namespace palpebra::cli {

struct DemoSegment {
  double t_s = 0;     // the segment starts
  std::string mode;   // "listening", "looking around", "reading", "blink at downgaze", "surprise", "thinking"
};

struct DemoScript {
  BehaviourSpec spec;
  std::vector<DemoSegment> segments;  // by start time, the first at 0
};

// The script for `duration_s` seconds (default 20: every segment; shorter
// clips end early) at `fps`, with the idle gaze and blinks from `seed`, the
// pupils adapted to `light_cd_m2`. Points are placed about `eyes_mid`, the
// eyes' midpoint in the head frame (mm): reading happens on a page 35 cm in
// front of the eyes and 20 degrees below.
DemoScript demo_script(const Vec3& eyes_mid, double duration_s, double fps, uint64_t seed, double light_cd_m2);

// The segment under way at t (the last that started at or before t).
const std::string& demo_mode_at(const DemoScript& script, double t_s);

}  // namespace palpebra::cli
