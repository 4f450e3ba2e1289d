// Validation of the per-frame lid state.
#include "palpebra/lids/lid_state.hpp"

#include <cmath>
#include <sstream>

namespace palpebra {

Result<LidState> validate_lid_state(const LidState& s) {
  for (Side side : {Side::left, Side::right}) {
    const EyeAngles& a = s.gaze[side];
    const std::pair<const char*, double> angles[] = {{"yaw_deg", a.yaw_deg}, {"pitch_deg", a.pitch_deg}};
    for (const auto& [name, value] : angles)
      if (!std::isfinite(value) || std::abs(value) > 90) {
        std::ostringstream m;
        m << "gaze." << side_name(side) << "." << name << ": expected a finite angle within ±90 degrees, got " << value;
        return Error{m.str()};
      }
    const double b = s.blink[static_cast<int>(side)];
    if (!std::isfinite(b) || b < 0 || b > 1) {
      std::ostringstream m;
      m << "blink." << side_name(side) << ": expected a value in [0, 1], got " << b;
      return Error{m.str()};
    }
    for (int lid = 0; lid < 2; ++lid) {
      const double p = s.lid_pitch(side, lid);
      if (!std::isfinite(p) || std::abs(p) > 90) {
        std::ostringstream m;
        m << "lid_pitch_deg." << side_name(side) << (lid == 0 ? ".upper" : ".lower")
          << ": expected a finite angle within ±90 degrees, got " << p;
        return Error{m.str()};
      }
    }
  }
  if (auto e = validate_expression(s.expression); !e) return Error{"expression: " + e.error().message};
  return s;
}

}  // namespace palpebra
