// palpebra/expressions/expression_state.hpp: the intensities of the action units
// around the eyes, per side, and their validation.
//
// Each AU has an intensity in [0, 1] for each side (index by Side: 0 = the
// head's left, +X). For the brow and cheek AUs (1, 2, 4, 6, 9) the side is the
// side of the face the muscle lies on; for the lid AUs (5, 6's lower lid, 7) and
// the closures (43, 45, 46) it is the eye. All zero is no expression: the
// eyelid engine then gives exactly its gaze-only output.
#pragma once

#include <array>

#include "palpebra/error.hpp"
#include "palpebra/expressions/action_unit.hpp"
#include "palpebra/geometry/vec.hpp"

namespace palpebra {

struct Expression {
  std::array<std::array<double, 2>, kActionUnitCount> intensity{};  // [au][side]

  double& at(ActionUnit au, Side side) { return intensity[size_t(au)][size_t(side)]; }
  double at(ActionUnit au, Side side) const { return intensity[size_t(au)][size_t(side)]; }
  // Sets both sides.
  void set(ActionUnit au, double value) { intensity[size_t(au)] = {value, value}; }
  // True when every intensity is exactly 0.
  bool is_zero() const;
  // The closure the expression asks of one eye: max(AU43, AU45, AU46).
  double closure(Side side) const;
};

// Every intensity finite and in [0, 1]. The error names the AU and side
// ("AU5.left: expected an intensity in [0, 1], got 1.5").
Result<Expression> validate_expression(const Expression& e);

// The blink the eye gets when the behaviour's blink b meets the expression's
// closure c (AU43/45/46): 1 − (1 − b)(1 − c). Either alone passes unchanged,
// both at 1 give 1, and it never exceeds 1.
double combined_blink(double behaviour_blink, double expression_closure);

// a + b, each intensity clamped to [0, 1] (layering expressions).
Expression combine_expressions(const Expression& a, const Expression& b);
// Every intensity of e times s (clamped to [0, 1]).
Expression scale_expression(const Expression& e, double s);

}  // namespace palpebra
