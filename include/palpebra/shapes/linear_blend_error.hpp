// palpebra/shapes/linear_blend_error.hpp: how far a runtime's linear blend of
// the exported shapes is from the engine, between the shapes' angles and in
// blink x look combinations.
//
// A glTF, VRM or ARKit runtime shows rest + sum_k w_k · delta_k with the eye
// turned by its own transform; the engine poses the lids from the muscles
// (nonlinear in the angle, and blink and gaze interact). For each case of a
// grid the engine's pose and the linear blend of the set (weights from
// arkit_weights: the angle over the shape's angle, clamped to [0, 1]) are
// compared vertex by vertex over the vertices either moves, the eyeball
// vertices excluded (both leave them at rest; the runtime turns them).
//
//   in_between     one axis at a time, at 1/4, 1/2 and 3/4 of each look angle
//                  (up, down, and yaw both ways), blink 0
//   combinations   blink 1/2 and 1 with each full look angle and each half one;
//                  and the four diagonal gazes at half the angles, blink 0
//
// Per case: RMS and max of |engine − blend| (mm). Per family: the RMS over all
// its cases' vertices and the worst vertex, with the case it occurs in.
#pragma once

#include <string>
#include <vector>

#include "palpebra/shapes/eye_shape_set.hpp"

namespace palpebra {

struct BlendErrorCase {
  std::string label;  // "pitch -15 deg", "blink 1, pitch -30 deg", "yaw 15, pitch 15 deg"
  LidState state;
  double rms_mm = 0, max_mm = 0;
};

struct BlendErrorFamily {
  std::vector<BlendErrorCase> cases;
  double rms_mm = 0, max_mm = 0;
  std::string worst;  // the label of the case with max_mm
};

struct LinearBlendError {
  BlendErrorFamily in_between, combinations;
};

// The grid above, posed on the engine the set was made from.
LinearBlendError linear_blend_error(const EyelidEngine& engine, const EyeShapeSet& set);

// One case: the engine at `state` against the blend of `set` at arkit_weights(set, state).
BlendErrorCase blend_error_case(const EyelidEngine& engine, const EyeShapeSet& set, const LidState& state,
                                std::string label);

}  // namespace palpebra
