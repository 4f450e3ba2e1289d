// Penetration depth of the lid skin into the globe over a gaze × closure grid,
// beyond each vertex's rest depth (measure_eye's min_clearance_mm).
#include "palpebra/evaluation/penetration_grid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "palpebra/lids/lid_measurements.hpp"

namespace palpebra {

std::vector<double> angle_steps(double first, double last, double step) {
  std::vector<double> out;
  if (!(step > 0)) return out;
  for (long i = 0;; ++i) {
    const double v = first + double(i) * step;
    if (v > last + 1e-9) break;
    out.push_back(v);
  }
  return out;
}

PenetrationGrid penetration_grid(const EyelidEngine& engine, const std::vector<double>& yaws,
                                 const std::vector<double>& pitches, const std::vector<double>& blinks) {
  const Head& head = engine.head();
  PenetrationGrid g;
  g.yaw_deg = yaws;
  g.pitch_deg = pitches;
  g.blink = blinks;
  g.depth_mm.assign(yaws.size() * pitches.size() * blinks.size(), 0.0);
  g.min_clearance_mm = std::numeric_limits<double>::infinity();
  const std::array<std::vector<uint32_t>, 2> clearance_sets{clearance_vertices(head.mesh, head.rig.eyes[0]),
                                                       clearance_vertices(head.mesh, head.rig.eyes[1])};
  Mesh posed = head.mesh;
  for (size_t b = 0; b < blinks.size(); ++b)
    for (size_t p = 0; p < pitches.size(); ++p)
      for (size_t y = 0; y < yaws.size(); ++y) {
        LidState s;
        s.gaze = Gaze::both(yaws[y], pitches[p]);
        s.blink = {blinks[b], blinks[b]};
        engine.pose(s, posed);
        double clearance = std::numeric_limits<double>::infinity();
        for (int e = 0; e < 2; ++e)
          clearance = std::min(clearance, measure_eye(head.mesh, posed, head.rig.eyes[e], s.gaze.eye[e], clearance_sets[e])
                                              .min_clearance_mm);
        const double depth = std::max(0.0, -clearance);
        g.depth_mm[(b * pitches.size() + p) * yaws.size() + y] = depth;
        g.min_clearance_mm = std::min(g.min_clearance_mm, clearance);
        if (depth > g.max_depth_mm) {
          g.max_depth_mm = depth;
          g.worst_yaw_deg = yaws[y];
          g.worst_pitch_deg = pitches[p];
          g.worst_blink = blinks[b];
        }
      }
  if (!std::isfinite(g.min_clearance_mm)) g.min_clearance_mm = 0;
  return g;
}

}  // namespace palpebra
