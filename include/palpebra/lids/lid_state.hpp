// palpebra/lids/lid_state.hpp: what the eyelid engine consumes each frame, and
// its validation.
#pragma once

#include <array>
#include <optional>

#include "palpebra/error.hpp"
#include "palpebra/eyes/gaze.hpp"
#include "palpebra/expressions/expression_state.hpp"

namespace palpebra {

struct LidState {
  Gaze gaze;                          // per-eye yaw/pitch (degrees), already within range
  std::array<double, 2> blink{0, 0};  // closure per eye in [0, 1] (index by Side): 0 open, 1 closed
  // The vertical eye angle (deg, + up) each lid follows, [eye][0 upper, 1 lower].
  // Unset, the lids follow the eye's pitch. Lid saccades set it (the behaviour
  // engine's FrameState::lid_pitch_deg): during a saccade the lids lag the eye,
  // then settle on it. It drives the gaze -> contraction tables (thesis eq. 3.10).
  std::optional<std::array<std::array<double, 2>, 2>> lid_pitch_deg;
  // The FACS action units around the eyes (docs/expressions.md). All zero (the
  // default): the gaze-only pose, bit for bit.
  Expression expression;

  // The angle lid `lid` (0 upper, 1 lower) of eye `side` follows now.
  double lid_pitch(Side side, int lid) const {
    return lid_pitch_deg ? (*lid_pitch_deg)[size_t(side)][size_t(lid)] : gaze[side].pitch_deg;
  }
};

// Checks a state before posing: every angle finite and within ±90° (pose expects
// angles inside the eye's range; clamp with clamp_gaze first), every blink
// finite and in [0, 1], every action unit intensity finite and in [0, 1]. The
// error names the field ("blink.right: expected a value in [0, 1], got 1.5";
// "expression: AU5.left (upper lid raiser): expected an intensity in [0, 1], got nan").
Result<LidState> validate_lid_state(const LidState& state);

}  // namespace palpebra
