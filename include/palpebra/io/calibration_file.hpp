// palpebra/io/calibration_file.hpp: calibration tables as JSON, targets as CSV.
//
// Calibration JSON (written by `palpebra calibrate --out`, read by every
// command's --calibration):
// {
//   "format": "palpebra-calibration", "version": 1,
//   "targets": {"name": "thesis", "rows": [[pitch_deg, upper_mm, lower_mm], ...]},
//   "methods": [
//     {"method": "eye-muscle",
//      "left":  {"upper": TABLE, "lower": TABLE},
//      "right": {"upper": TABLE, "lower": TABLE}}, ...
//   ]
// }
// TABLE = {"unit": "mm", "k_min": a, "k_max": b, "pitch_deg": [...],
//          "contraction": [...], "residual_mm": [...]}
//
// Target CSV: a header `pitch_deg,upper_mm,lower_mm`, then one row per angle.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "palpebra/error.hpp"
#include "palpebra/io/load_limits.hpp"
#include "palpebra/lids/calibration.hpp"

namespace palpebra::io {

Result<void> write_calibration_json(const std::filesystem::path& path, const Calibration& calibration);
// Errors name the JSON field ("methods[0].left.upper.pitch_deg: expected ...").
// Tables must hold finite numbers, contractions and k_min/k_max within ±1000,
// angles within ±90° increasing by at least 1e-6° (so eq. 3.10 stays finite).
Result<Calibration> read_calibration_json(const std::filesystem::path& path,
                                          const LoadLimits& limits = default_load_limits());
// The same from memory; `name` (usually the file's path) prefixes messages.
Result<Calibration> parse_calibration_json(std::string_view text, const std::string& name,
                                           const LoadLimits& limits = default_load_limits());

// Reads `pitch_deg,upper_mm,lower_mm` rows; errors name the line and column.
// The targets are named after the file's stem.
Result<CalibrationTargets> read_calibration_targets_csv(const std::filesystem::path& path,
                                                        const LoadLimits& limits = default_load_limits());
// The same from memory; `name` prefixes messages and its stem names the targets.
Result<CalibrationTargets> parse_calibration_targets_csv(const std::string& name, std::string text,
                                                         const LoadLimits& limits = default_load_limits());

}  // namespace palpebra::io
