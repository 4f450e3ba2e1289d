// Internal: the lid margins as the shaders get them (lid_margins.cpp), for the
// upper lid's soft shadow on the globe: each eye's upper and lower margin
// polyline resampled to kMarginSamples points.
#pragma once

#include <array>

#include "palpebra/geometry/mesh.hpp"
#include "palpebra/head/head_rig.hpp"
#include "shaders.hpp"

namespace palpebra::render {

// A margin's height as a cubic in x across its span, for the shaders: with
// t = (x - centre_x) / half_width, y = c0 + c1 t + c2 t^2 + c3 t^3 for |t| <= 1
// (least squares through the samples). One polynomial per fragment costs a
// few multiplies, where walking the 16-point polyline cost a loop with a
// gather per step (llvmpipe shades 8 fragments at once, each possibly of the
// other eye).
struct MarginFit {
  Eigen::Vector4f coeff = Eigen::Vector4f::Zero();
  float centre_x = 0, half_width = 1;
};

struct LidMarginSamples {
  std::array<Vec3, 2 * shaders::kMarginSamples> upper{}, lower{};  // eye 0's samples, then eye 1's
  int count = 0;  // samples per margin; 0 when the rig has no usable margins
  std::array<MarginFit, 2> upper_fit{}, lower_fit{};  // per eye, when count > 0
};

// The cubic through `count` samples (x, y of each point).
MarginFit fit_margin(const Vec3* samples, int count);

// Resamples the rig's margins at `mesh`'s current positions into `out`. A rig
// whose margins have under 2 vertices, or name a vertex out of range, sets
// count to 0.
void sample_lid_margins(const Mesh& mesh, const HeadRig& rig, LidMarginSamples& out);

}  // namespace palpebra::render
