// `palpebra evaluate`: closed seam and folds per method (evaluation_seam.hpp).
#include "evaluation_seam.hpp"

#include <cmath>

#include "palpebra/evaluation/closed_seam.hpp"
#include "palpebra/evaluation/penetration_grid.hpp"
#include "palpebra/expressions/emotion.hpp"

namespace palpebra::cli {

using nlohmann::json;

namespace {
double r3(double v) { return std::round(v * 1000.0) / 1000.0; }
json gaze_json(const SeamGaze& g) { return {{"yaw_deg", g.yaw_deg}, {"pitch_deg", g.pitch_deg}}; }
}  // namespace

const char* closed_seam_definition() {
  return "blink 1 on both eyes at primary gaze, yaw +-20 deg and pitch -30 ... +25 deg (5 deg steps), both eyes "
         "measured on the visible lid edge (pose --json's margin_loop): max_gap_mm is the largest |upper minus lower "
         "edge height| (eye frame) at 25 samples between the canthi, either way; max_overhang_mm how far upper-lid "
         "skin hangs below the seam (along the globe); max_standoff_mm how far the lid skin stands off the turned "
         "globe beyond its rest clearance";
}

const char* folds_definition() {
  return "triangles of the whole head whose normal turned more than 90 deg from rest, summed over yaw and pitch "
         "-40 ... +40 deg in 5 deg steps x blink {0, 0.5, 1} (867 poses) plus the six emotions at intensity 1";
}

Result<SeamAndFolds> seam_and_folds(const std::vector<const EyelidEngine*>& engines) {
  SeamAndFolds out;
  out.closed_seam = json::object();
  out.folds = json::object();
  if (engines.empty()) return out;
  Result<std::array<SeamProbe, 2>> probes = make_seam_probes(engines.front()->head());
  if (!probes) return probes.error();
  std::vector<SeamGaze> gazes{{0, 0}, {20, 0}, {-20, 0}};
  for (double p : angle_steps(-30, 25, 5))
    if (p != 0) gazes.push_back({0, p});
  const std::vector<double> grid = angle_steps(-40, 40, 5);
  for (const EyelidEngine* e : engines) {
    const ClosedSeamSummary c = closed_seam(*e, *probes, gazes);
    out.closed_seam[lid_method_name(e->method())] = {
        {"max_gap_mm", r3(c.max_gap_mm)},         {"max_overhang_mm", r3(c.max_overhang_mm)},
        {"max_standoff_mm", r3(c.max_standoff_mm)}, {"worst_gap_at", gaze_json(c.worst_gap)},
        {"worst_overhang_at", gaze_json(c.worst_overhang)}, {"worst_standoff_at", gaze_json(c.worst_standoff)},
        {"poses", c.poses}};
    std::vector<std::pair<std::string, LidState>> emotions;
    if (e->expressions_available())
      for (Emotion em : kAllEmotions) {
        LidState s;
        s.expression = emotion_expression(em, 1.0).value();
        emotions.emplace_back(emotion_name(em), s);
      }
    const FoldCount f = fold_count(*e, grid, grid, {0.0, 0.5, 1.0}, emotions);
    out.folds[lid_method_name(e->method())] = {{"flipped_triangles", f.flipped_triangles},
                                               {"poses", f.poses},
                                               {"emotions", emotions.size()},
                                               {"worst_pose_flipped", f.worst_pose_flipped},
                                               {"worst_pose", f.worst_pose}};
  }
  return out;
}

}  // namespace palpebra::cli
