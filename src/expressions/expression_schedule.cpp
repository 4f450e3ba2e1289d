// Expressions scheduled over time with onset and offset ramps.
#include "palpebra/expressions/expression_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace palpebra {

namespace {
double smooth(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}
}  // namespace

double expression_envelope(const ExpressionEvent& e, double t) {
  const double u = t - e.t_s;
  if (u < 0) return 0;
  if (u < e.onset_s) return smooth(u / e.onset_s);
  const double after_hold = u - e.onset_s - e.hold_s;  // -inf with an endless hold
  if (!(after_hold > 0)) return 1;
  if (after_hold >= e.offset_s) return 0;
  return 1 - smooth(after_hold / e.offset_s);
}

Expression expression_at(const std::vector<ExpressionEvent>& events, double t) {
  Expression x;
  for (const ExpressionEvent& e : events) {
    const double w = expression_envelope(e, t);
    if (w > 0) x = combine_expressions(x, scale_expression(e.peak, w));
  }
  return x;
}

Result<void> validate_expression_event(const ExpressionEvent& e, const std::string& prefix) {
  auto bad = [&](const char* field, const char* what, double v) {
    std::ostringstream m;
    m << prefix << "." << field << ": " << what << ", got " << v;
    return Error{m.str()};
  };
  if (!std::isfinite(e.t_s)) return bad("t_s", "expected a finite time (s)", e.t_s);
  if (!std::isfinite(e.onset_s) || e.onset_s < 0) return bad("onset_s", "expected a finite duration >= 0 (s)", e.onset_s);
  if (std::isnan(e.hold_s) || e.hold_s < 0) return bad("hold_s", "expected a duration >= 0 (s)", e.hold_s);
  if (!std::isfinite(e.offset_s) || e.offset_s < 0)
    return bad("offset_s", "expected a finite duration >= 0 (s)", e.offset_s);
  if (auto v = validate_expression(e.peak); !v) return Error{prefix + ": " + v.error().message};
  return {};
}

}  // namespace palpebra
