// palpebra/evaluation/penetration_grid.hpp: how deep the lid skin goes inside
// the eye, over a grid of gazes and closures.
//
// At each (yaw, pitch, blink) both eyes are posed at that gaze and closure and
// the smallest signed distance of the lid skin from the globe (cornea turned to
// the gaze) is measured over clearance_vertices (measure_eye's
// min_clearance_mm), from each vertex's rest depth where the skin starts inside
// the globe (a scan whose skin rests partly inside its fitted globe). The
// penetration depth is max(0, −clearance): 0 when no skin vertex is deeper
// inside the eye than it rests. The grid's angles are used as given (no
// clamping to the eye's range).
#pragma once

#include <vector>

#include "palpebra/lids/eyelid_engine.hpp"

namespace palpebra {

struct PenetrationGrid {
  std::vector<double> yaw_deg, pitch_deg, blink;
  // depth_mm[(b · pitch.size() + p) · yaw.size() + y]: the deeper of the two eyes (mm, >= 0).
  std::vector<double> depth_mm;
  double max_depth_mm = 0;
  double worst_yaw_deg = 0, worst_pitch_deg = 0, worst_blink = 0;
  double min_clearance_mm = 0;  // the smallest signed clearance seen (may be > 0)

  double at(size_t b, size_t p, size_t y) const { return depth_mm[(b * pitch_deg.size() + p) * yaw_deg.size() + y]; }
};

// Evaluates `engine` on the grid yaw × pitch × blink.
PenetrationGrid penetration_grid(const EyelidEngine& engine, const std::vector<double>& yaw_deg,
                                 const std::vector<double>& pitch_deg, const std::vector<double>& blink);

// first, first + step, ..., up to last (inclusive within 1e-9).
std::vector<double> angle_steps(double first, double last, double step);

}  // namespace palpebra
