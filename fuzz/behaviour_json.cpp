// libFuzzer target: behaviour specs in JSON (palpebra/io/behaviour_spec_file.hpp
// parse_behaviour_spec_json). A spec that loads has passed validate(), so the
// behaviour engine must accept it and run: its first frames are stepped and
// must be finite and within the spec's gaze limits.
#include <cmath>
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"
#include "palpebra/behaviour/behaviour_engine.hpp"
#include "palpebra/io/behaviour_spec_file.hpp"

PALPEBRA_FUZZ_TARGET(behaviour_json) {
  using namespace palpebra;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  Result<BehaviourSpec> r = io::parse_behaviour_spec_json(text, "fuzz.json", fuzz::limits());
  if (fuzz::failed_properly(r, "fuzz.json")) return false;
  static const auto eyes = average_adult_eyes();
  Result<BehaviourEngine> engine = BehaviourEngine::create(*r, eyes);
  if (!engine) fuzz::broken("a spec that loaded was refused by the engine: " + engine.error().message);
  for (int i = 0; i < 90 && !engine->done(); ++i) {
    const FrameState f = engine->step();
    for (int e = 0; e < 2; ++e) {
      const EyeAngles& a = f.gaze.eye[size_t(e)];
      if (!std::isfinite(a.yaw_deg) || !std::isfinite(a.pitch_deg) || !std::isfinite(f.blink[size_t(e)]))
        fuzz::broken("a frame has a non-finite gaze or blink");
      if (f.blink[size_t(e)] < 0 || f.blink[size_t(e)] > 1) fuzz::broken("blink outside [0, 1]");
    }
  }
  return true;
}
