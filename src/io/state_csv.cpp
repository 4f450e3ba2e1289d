#include "palpebra/io/state_csv.hpp"

#include <cmath>
#include <cstdio>

#include "palpebra/expressions/action_unit.hpp"
#include "palpebra/io/atomic_file.hpp"

namespace palpebra::io {

Result<void> write_state_csv(const std::filesystem::path& path, const std::vector<StateRow>& rows) {
  return write_file_atomically(path, [&](std::ostream& out) -> Result<void> {
    out << "t_s";
    for (const char* e : {"left", "right"})
      for (const char* c : {"yaw_deg", "pitch_deg", "blink", "upper_lid_mm", "lower_lid_mm", "aperture_mm"})
        out << ',' << e << '_' << c;
    for (const char* side : {"left", "right"})
      for (ActionUnit au : kAllActionUnits) out << ',' << side << "_au" << action_unit_number(au);
    out << ",left_pupil_mm,right_pupil_mm,events\n";
    char buf[64];
    for (const StateRow& r : rows) {
      std::snprintf(buf, sizeof buf, "%.6f", r.t_s);
      out << buf;
      for (const StateRow::Eye& e : r.eyes)
        for (double v : {e.yaw_deg, e.pitch_deg, e.blink, e.upper_lid_mm, e.lower_lid_mm, e.aperture_mm}) {
          std::snprintf(buf, sizeof buf, ",%.6f", std::abs(v) < 5e-7 ? 0.0 : v);  // no "-0.000000"
          out << buf;
        }
      for (Side side : {Side::left, Side::right})
        for (ActionUnit au : kAllActionUnits) {
          std::snprintf(buf, sizeof buf, ",%.6f", r.expression.at(au, side));
          out << buf;
        }
      for (double d : r.pupil_mm) {
        std::snprintf(buf, sizeof buf, ",%.6f", d);
        out << buf;
      }
      out << ',' << r.events << '\n';
    }
    return {};
  });
}

}  // namespace palpebra::io
