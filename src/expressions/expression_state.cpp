// Validation and composition of action-unit intensities.
#include "palpebra/expressions/expression_state.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace palpebra {

bool Expression::is_zero() const {
  for (const auto& sides : intensity)
    if (sides[0] != 0 || sides[1] != 0) return false;
  return true;
}

double Expression::closure(Side side) const {
  return std::max({at(ActionUnit::au43, side), at(ActionUnit::au45, side), at(ActionUnit::au46, side)});
}

Result<Expression> validate_expression(const Expression& e) {
  for (ActionUnit au : kAllActionUnits)
    for (Side side : {Side::left, Side::right}) {
      const double v = e.at(au, side);
      if (!std::isfinite(v) || v < 0 || v > 1) {
        std::ostringstream m;
        m << "AU" << action_unit_number(au) << "." << side_name(side) << " (" << action_unit_name(au)
          << "): expected an intensity in [0, 1], got " << v;
        return Error{m.str()};
      }
    }
  return e;
}

double combined_blink(double b, double c) {
  b = std::clamp(b, 0.0, 1.0);
  c = std::clamp(c, 0.0, 1.0);
  if (c == 0) return b;  // exactly the behaviour's blink (bit for bit)
  return 1 - (1 - b) * (1 - c);
}

Expression combine_expressions(const Expression& a, const Expression& b) {
  Expression r;
  for (size_t i = 0; i < kActionUnitCount; ++i)
    for (size_t s = 0; s < 2; ++s) r.intensity[i][s] = std::clamp(a.intensity[i][s] + b.intensity[i][s], 0.0, 1.0);
  return r;
}

Expression scale_expression(const Expression& e, double k) {
  Expression r;
  for (size_t i = 0; i < kActionUnitCount; ++i)
    for (size_t s = 0; s < 2; ++s) r.intensity[i][s] = std::clamp(e.intensity[i][s] * k, 0.0, 1.0);
  return r;
}

}  // namespace palpebra
