// The body the behaviour-spec targets share (behaviour_json.cpp,
// behaviour_toml.cpp): a spec that loads has passed validate(), so the
// behaviour engine must accept it and run: its first frames are stepped and
// must be finite, with blinks in [0, 1].
#pragma once

#include <cmath>
#include <string_view>

#include "fuzz_support.hpp"
#include "palpebra/behaviour/behaviour_engine.hpp"

namespace palpebra::fuzz {

// `r` is the loader's answer for the input named `name`; true when it loaded.
inline bool check_behaviour_spec(const Result<BehaviourSpec>& r, std::string_view name) {
  if (failed_properly(r, name)) return false;
  static const auto eyes = average_adult_eyes();
  Result<BehaviourEngine> engine = BehaviourEngine::create(*r, eyes);
  if (!engine) broken("a spec that loaded was refused by the engine: " + engine.error().message);
  for (int i = 0; i < 90 && !engine->done(); ++i) {
    const FrameState f = engine->step();
    for (int e = 0; e < 2; ++e) {
      const EyeAngles& a = f.gaze.eye[size_t(e)];
      if (!std::isfinite(a.yaw_deg) || !std::isfinite(a.pitch_deg) || !std::isfinite(f.blink[size_t(e)]))
        broken("a frame has a non-finite gaze or blink");
      if (f.blink[size_t(e)] < 0 || f.blink[size_t(e)] > 1) broken("blink outside [0, 1]");
    }
  }
  return true;
}

}  // namespace palpebra::fuzz
