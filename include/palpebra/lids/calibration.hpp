// palpebra/lids/calibration.hpp: lid-displacement targets -> contraction tables.
//
// The thesis measures a person's lid displacement d_i at vertical eye angles θ_i
// and converts each to a contraction k_i (thesis eqs. 3.8, 3.9). Here a target
// set gives, per row, the eye's pitch and the wanted vertical displacement of the
// upper and lower lid margin midpoints (mm, + up, from rest; as measure_eye
// measures them). calibrate() solves, on the loaded head, for every method, eye
// and lid, the contraction that makes the posed head reproduce each row, by
// iteration on the measured displacement (the lid methods are not all linear in
// k: the palpebra method's lids slide on arcs and are held off the globe).
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "palpebra/error.hpp"
#include "palpebra/head/head_rig.hpp"
#include "palpebra/lids/contraction_table.hpp"
#include "palpebra/lids/lid_method.hpp"

namespace palpebra {

struct CalibrationRow {
  double pitch_deg = 0;  // eye's vertical angle, + up
  double upper_mm = 0;   // upper margin midpoint Y displacement from rest, + up
  double lower_mm = 0;   // lower margin midpoint Y displacement from rest, + up
};

struct CalibrationTargets {
  std::string name;                  // "thesis", "physiological", or the caller's label
  std::vector<CalibrationRow> rows;  // strictly increasing pitch_deg
};

// Table 4.2's person column: upper +1.8 mm at +15°, −2.9 mm at −15°; lower +1.2
// mm at +15°, −1.5 mm at −15°; 0 at 0°.
CalibrationTargets thesis_targets();

// A curve from −40° to +40° in 5° steps from physiology.md; the derivation is in
// calibration_targets.cpp.
CalibrationTargets physiological_targets();

// Validates caller rows (e.g. from a CSV): every value finite, pitch strictly
// increasing and within ±60°, displacements within ±20 mm, at least one row.
// Errors name the row (1-based) and the field.
Result<CalibrationTargets> targets_from_rows(std::string name, std::vector<CalibrationRow> rows);

// "thesis" or "physiological".
Result<CalibrationTargets> targets_by_name(std::string_view name);

// One eye's tables: one per lid muscle.
struct EyeCalibration {
  ContractionTable upper;  // the levator-side muscle (upper lid)
  ContractionTable lower;  // the retractor-side muscle (lower lid)
};

// One method's tables, per eye (index by Side).
struct MethodCalibration {
  LidMethod method = LidMethod::palpebra;
  std::array<EyeCalibration, 2> eyes;
};

// The result of calibration: plain data, serialisable as it stands.
struct Calibration {
  std::string targets_name;             // which target set was solved
  std::vector<CalibrationRow> targets;  // its rows
  std::vector<MethodCalibration> methods;

  // The tables for `method`, or nullptr.
  const MethodCalibration* find(LidMethod method) const;
};

// Solves the tables for `method` on `head` so that posing at each target pitch
// (yaw 0, blink 0) reproduces the row's upper and lower displacement within
// 0.05 mm (the residuals are stored). eyeball-only gets empty tables. Errors
// name the eye, lid and row that cannot be reached within the muscle's range.
Result<Calibration> calibrate(const Head& head, LidMethod method, const CalibrationTargets& targets);
// The same for several methods at once (one Calibration holding each).
Result<Calibration> calibrate(const Head& head, const std::vector<LidMethod>& methods,
                              const CalibrationTargets& targets);

// Checks a calibration read from a file: every table valid (validate_contraction_table),
// no method twice; the error says what is wrong ("methods[1] (eye-muscle).left.upper: ...").
Result<void> validate_calibration(const Calibration& c);

}  // namespace palpebra
