// palpebra/io/state_csv.hpp: one row per animation frame, for analysis tools.
//
// Columns: t_s, then per eye (left, right): yaw_deg, pitch_deg, blink,
// upper_lid_mm, lower_lid_mm, aperture_mm (as `pose --json` measures them), then
// per side (left, right) the expression's action-unit intensities in [0, 1]
// (left_au1, left_au2, left_au4, left_au5, left_au6, left_au7, left_au9,
// left_au43, left_au45, left_au46, then right_au1 ...; docs/expressions.md),
// then left_pupil_mm and right_pupil_mm (pupil diameter, behaviour/pupil.hpp),
// then events ("saccade|blink", empty when nothing started in that frame).
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "palpebra/error.hpp"
#include "palpebra/expressions/expression_state.hpp"

namespace palpebra::io {

struct StateRow {
  double t_s = 0;
  struct Eye {
    double yaw_deg = 0, pitch_deg = 0, blink = 0;
    double upper_lid_mm = 0, lower_lid_mm = 0, aperture_mm = 0;
  };
  std::array<Eye, 2> eyes;  // left, right
  Expression expression;    // the frame's action units, per side
  std::array<double, 2> pupil_mm{4, 4};  // left, right pupil diameter (mm)
  std::string events;
};

// Writes the rows atomically, numbers with 6 decimals (deterministic).
Result<void> write_state_csv(const std::filesystem::path& path, const std::vector<StateRow>& rows);

}  // namespace palpebra::io
