// palpebra/io/gaze_csv.hpp: recorded gaze from a plain CSV file.
//
// Columns: t_s,yaw_deg,pitch_deg[,yaw_r_deg,pitch_r_deg][,blink], with a header
// line naming them. yaw_deg/pitch_deg are the left eye's (or both eyes' when the
// right eye's columns are absent); blink is a closure in [0, 1]. Times must
// increase strictly. Lines starting with '#' are comments.
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "palpebra/error.hpp"
#include "palpebra/eyes/gaze.hpp"
#include "palpebra/io/load_limits.hpp"

namespace palpebra::io {

struct GazeSample {
  double t_s = 0;
  Gaze gaze;
  std::array<double, 2> blink{0, 0};  // meaningful only when the recording has blinks
};

struct GazeRecording {
  std::vector<GazeSample> samples;
  bool has_blink = false;  // the file carried a blink column
};

// Limits a CSV reader enforces, so a hostile file cannot exhaust memory; by
// default the process-wide file_bytes and csv_rows limits (load_limits.hpp).
struct CsvLimits {
  size_t max_bytes = default_load_limits().max_file_bytes;
  size_t max_rows = default_load_limits().max_csv_rows;
};

Result<GazeRecording> read_gaze_csv(const std::filesystem::path& path, const CsvLimits& limits = {});
// Parses CSV text; `name` is used in messages.
Result<GazeRecording> parse_gaze_csv(const std::string& name, std::string text, const CsvLimits& limits = {});

}  // namespace palpebra::io
