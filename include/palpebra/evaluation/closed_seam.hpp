// palpebra/evaluation/closed_seam.hpp: how well the lids close, over gazes, and
// how many triangles fold, over a gaze × closure grid.
//
// Closed seam: at blink 1 (both eyes), at each gaze, both eyes are measured
// with measure_seam (seam_measurement.hpp); the summary keeps the largest
// |margin gap| (the upper and the lower visible edge apart either way), the
// largest overhang and the largest standoff, and where each was.
// Folds: count_flipped_triangles (flipped_triangles.hpp) of the whole head,
// summed over every pose of a yaw × pitch × blink grid and extra states (the
// emotions), and the worst single pose.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "palpebra/error.hpp"
#include "palpebra/lids/eyelid_engine.hpp"
#include "palpebra/lids/seam_measurement.hpp"

namespace palpebra {

struct SeamGaze {
  double yaw_deg = 0, pitch_deg = 0;
};

struct ClosedSeamSummary {
  double max_gap_mm = 0, max_overhang_mm = 0, max_standoff_mm = 0;
  SeamGaze worst_gap, worst_overhang, worst_standoff;
  size_t poses = 0;
};

// The closed seam of `engine` at blink 1 over `gazes`.
ClosedSeamSummary closed_seam(const EyelidEngine& engine, const std::array<SeamProbe, 2>& probes,
                              const std::vector<SeamGaze>& gazes);

struct FoldCount {
  size_t flipped_triangles = 0;  // summed over the poses
  size_t poses = 0;
  size_t worst_pose_flipped = 0;  // the most in one pose
  std::string worst_pose;         // "yaw Y pitch P blink B" or the extra state's label
};

// Flipped triangles of `engine` over yaws × pitches × blinks, then over each
// labelled extra state.
FoldCount fold_count(const EyelidEngine& engine, const std::vector<double>& yaws, const std::vector<double>& pitches,
                     const std::vector<double>& blinks,
                     const std::vector<std::pair<std::string, LidState>>& extra = {});

}  // namespace palpebra
