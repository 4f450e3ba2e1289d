// palpebra/lids/contraction_table.hpp: eye rotation angle -> muscle contraction.
//
// A table of (θ_i, k_i), θ_1 < θ_2 < ... < θ_N the eye's vertical angle (pitch,
// degrees) and k_i the contraction of one lid's muscle that reproduces the lid
// displacement measured at θ_i (thesis eq. 3.9). Between rows k is linear in θ
// (thesis eq. 3.10):
//
//   k = (1 − (θ−θ_i)/(θ_{i+1}−θ_i)) · k_i + (θ−θ_i)/(θ_{i+1}−θ_i) · k_{i+1}
//
// Outside the table the end segments' slopes extrapolate, and the result is
// clamped to the muscle's range [k_min, k_max].
//
// Horizontal gaze is not in the table: the lid methods are separable. The
// table gives the vertical response k(pitch); the `palpebra` method adds a
// fixed geometric horizontal response (the lids turn with the eye by a ratio,
// and the cornea pushes the lid out where it passes), see palpebra_lids.cpp.
#pragma once

#include <string>
#include <vector>

#include "palpebra/error.hpp"

namespace palpebra {

struct ContractionTable {
  std::vector<double> pitch_deg;    // θ_i, strictly increasing
  std::vector<double> contraction;  // k_i (unit: see `unit`)
  std::vector<double> residual_mm;  // measured minus target lid displacement at θ_i after solving (may be empty)
  double k_min = -1e9, k_max = 1e9; // the muscle's range
  std::string unit;                 // "mm" (muscle contraction) or "deg" (margin rotation)
};

// Checks sizes, finiteness and strict increase of pitch_deg; the error says what is wrong.
Result<void> validate_contraction_table(const ContractionTable& t);

// k for eye pitch θ (degrees): thesis eq. 3.10 inside the table, end-segment
// slopes outside, clamped to [k_min, k_max]. An empty table gives 0, a one-row
// table its single k (clamped).
double contraction_at(const ContractionTable& t, double pitch_deg);

}  // namespace palpebra
