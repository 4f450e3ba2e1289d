// palpebra/shapes/blend_clearance.hpp: does a linear blend of the base shapes
// keep the lids out of the eye when blinking while looking down?
//
// The combination shape-key rigs fail on (peers.md: "terrible
// interpenetrations" of blink with other shapes): a runtime blends eyeBlink and
// eyeLookDown linearly, with no correctives, and turns the eye down by the look
// weight times the shape's angle. Over a grid of weights (eyeBlink{Left,Right}
// = b, eyeLookDown{Left,Right} = d, both in [0, 1], the weights clamped as
// runtimes clamp them) the blend rest + b · blink + d · lookDown is measured
// against the globe turned to pitch −d · down_deg: the smallest signed
// clearance of the lid skin (measure_eye's min_clearance_mm, from each
// vertex's rest depth where the skin rests inside its globe). The contract is
// clearance >= 0 everywhere on the grid.
#pragma once

#include <vector>

#include "palpebra/shapes/eye_shape_set.hpp"

namespace palpebra {

// The contract's slack for float rounding (mm): positions near 50 mm from the
// origin are floats good to about 4e-6 mm.
inline constexpr double kBlendClearanceToleranceMm = 1e-4;

struct BlendClearance {
  std::vector<double> blink_weights, down_weights;
  // clearance_mm[b * down_weights.size() + d]: the smaller of the two eyes (mm).
  std::vector<double> clearance_mm;
  double min_clearance_mm = 0;
  double worst_blink = 0, worst_down = 0;
};

// `head` is the head the set was made on. Weights outside [0, 1] are clamped
// before blending (and reported as given).
BlendClearance blink_look_down_clearance(const Head& head, const EyeShapeSet& set,
                                         const std::vector<double>& blink_weights,
                                         const std::vector<double>& down_weights);

// The default grid: 0, 0.1, ..., 1 for both weights (121 blends).
BlendClearance blink_look_down_clearance(const Head& head, const EyeShapeSet& set);

}  // namespace palpebra
