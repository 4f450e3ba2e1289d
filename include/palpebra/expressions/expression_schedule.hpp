// palpebra/expressions/expression_schedule.hpp: expressions over time, with
// onset and offset ramps (the behaviour spec's [[expression]] entries).
//
// An event holds a peak expression (an emotion preset or an AU list). From
// t_s it rises over onset_s to the peak, holds for hold_s (infinite: to the
// end of the clip), then falls over offset_s to zero. The ramps are C1
// smoothsteps (FACS onset/apex/offset). Overlapping events add, each AU
// intensity clamped to [0, 1].
#pragma once

#include <limits>
#include <vector>

#include "palpebra/error.hpp"
#include "palpebra/expressions/expression_state.hpp"

namespace palpebra {

struct ExpressionEvent {
  double t_s = 0;                                        // onset starts (s)
  Expression peak;                                       // at the apex
  double onset_s = 0.25;                                 // ramp up (s, >= 0)
  double hold_s = std::numeric_limits<double>::infinity();  // apex (s, >= 0; infinity: to the end)
  double offset_s = 0.5;                                 // ramp down (s, >= 0)
};

// The envelope of one event at time t, in [0, 1].
double expression_envelope(const ExpressionEvent& e, double t_s);
// The expression at time t (sum of the events' envelope × peak, clamped).
Expression expression_at(const std::vector<ExpressionEvent>& events, double t_s);

// Checks one event (finite non-negative ramps, finite start, a valid peak);
// the error names the field with `prefix` ("expression[1].onset_s: ...").
Result<void> validate_expression_event(const ExpressionEvent& e, const std::string& prefix);

}  // namespace palpebra
