// The closed seam over gazes and the fold count over a grid (closed_seam.hpp).
#include "palpebra/evaluation/closed_seam.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "palpebra/evaluation/flipped_triangles.hpp"

namespace palpebra {

ClosedSeamSummary closed_seam(const EyelidEngine& engine, const std::array<SeamProbe, 2>& probes,
                              const std::vector<SeamGaze>& gazes) {
  const Head& head = engine.head();
  ClosedSeamSummary out;
  Mesh posed = head.mesh;
  for (const SeamGaze& g : gazes) {
    LidState s;
    s.gaze = Gaze::both(g.yaw_deg, g.pitch_deg);
    s.blink = {1.0, 1.0};
    posed.positions = head.mesh.positions;
    engine.pose(s, posed);
    for (int e = 0; e < 2; ++e) {
      const SeamMeasurement m = measure_seam(probes[size_t(e)], posed, head.rig.eyes[size_t(e)], s.gaze.eye[size_t(e)]);
      const double gap = std::max(std::abs(m.gap_min_mm), std::abs(m.gap_max_mm));
      if (gap > out.max_gap_mm) out.max_gap_mm = gap, out.worst_gap = g;
      if (m.overhang_mm > out.max_overhang_mm) out.max_overhang_mm = m.overhang_mm, out.worst_overhang = g;
      if (m.standoff_mm > out.max_standoff_mm) out.max_standoff_mm = m.standoff_mm, out.worst_standoff = g;
    }
    ++out.poses;
  }
  return out;
}

FoldCount fold_count(const EyelidEngine& engine, const std::vector<double>& yaws, const std::vector<double>& pitches,
                     const std::vector<double>& blinks, const std::vector<std::pair<std::string, LidState>>& extra) {
  const Head& head = engine.head();
  FoldCount out;
  Mesh posed = head.mesh;
  auto count = [&](const LidState& s, const std::string& label) {
    posed.positions = head.mesh.positions;
    engine.pose(s, posed);
    const size_t n = count_flipped_triangles(head.mesh, posed);
    out.flipped_triangles += n;
    ++out.poses;
    if (n > out.worst_pose_flipped) out.worst_pose_flipped = n, out.worst_pose = label;
  };
  for (double b : blinks)
    for (double p : pitches)
      for (double y : yaws) {
        LidState s;
        s.gaze = Gaze::both(y, p);
        s.blink = {b, b};
        char label[96];
        std::snprintf(label, sizeof label, "yaw %g pitch %g blink %g", y, p, b);
        count(s, label);
      }
  for (const auto& [label, s] : extra) count(s, label);
  return out;
}

}  // namespace palpebra
