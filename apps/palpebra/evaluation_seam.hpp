// `palpebra evaluate`: the closed seam (blink 1 over a set of gazes) and the
// folds (flipped triangles over the gaze × closure grid plus the six
// emotions) of each method on one head, as the report's JSON
// (closed_seam.<method>, folds.<head>.<method>).
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "palpebra/error.hpp"
#include "palpebra/lids/eyelid_engine.hpp"

namespace palpebra::cli {

struct SeamAndFolds {
  nlohmann::json closed_seam;  // per method: max_gap_mm, max_overhang_mm, max_standoff_mm, worst gazes
  nlohmann::json folds;        // per method: flipped_triangles (summed over the poses), poses, worst pose
};

// Gazes: primary, yaw ±20° and pitch −30° … +25° in 5° steps. Fold grid: yaw
// and pitch ±40° in 5° steps × blink {0, 0.5, 1}, then the six emotions at
// intensity 1 (where the engine has its expression muscles).
Result<SeamAndFolds> seam_and_folds(const std::vector<const EyelidEngine*>& engines);

// The definitions the report prints beside the numbers.
const char* closed_seam_definition();
const char* folds_definition();

}  // namespace palpebra::cli
