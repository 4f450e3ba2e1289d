// palpebra/expressions/expression_text.hpp: the command-line and spec syntax
// for action units and emotions.
//
//   action units   "1:0.5,5:1,7R:0.3"  comma-separated AU:intensity; the AU is
//                  its FACS number, optionally followed by L or R (the head's
//                  own left / right side) for one side only; without a side
//                  both sides get the intensity. Intensities in [0, 1].
//   emotion        "surprise:0.8" (name:intensity) or "surprise" (intensity 1).
// Errors name the item and say what was expected; an unknown AU lists the
// supported ones.
#pragma once

#include <string>
#include <string_view>

#include "palpebra/error.hpp"
#include "palpebra/expressions/emotion.hpp"
#include "palpebra/expressions/expression_state.hpp"

namespace palpebra {

// Parses an AU list into an expression (unset AUs 0). A repeated AU/side takes
// the last value.
Result<Expression> parse_action_units(std::string_view text);
// Parses "name[:intensity]".
Result<Expression> parse_emotion(std::string_view text);
// "1:0.5,5L:1": the non-zero intensities, per side where the sides differ
// (shortest round-trip decimal); "" for no expression.
std::string format_action_units(const Expression& e);

}  // namespace palpebra
