// Internal: the lid margins as the shaders get them (lid_margins.cpp), for the
// upper lid's soft shadow on the globe: each eye's upper and lower margin
// polyline resampled to kMarginSamples points.
#pragma once

#include <array>

#include "palpebra/geometry/mesh.hpp"
#include "palpebra/head/head_rig.hpp"
#include "shaders.hpp"

namespace palpebra::render {

struct LidMarginSamples {
  std::array<Vec3, 2 * shaders::kMarginSamples> upper{}, lower{};  // eye 0's samples, then eye 1's
  int count = 0;  // samples per margin; 0 when the rig has no usable margins
};

// Resamples the rig's margins at `mesh`'s current positions into `out`. A rig
// whose margins have under 2 vertices, or name a vertex out of range, sets
// count to 0.
void sample_lid_margins(const Mesh& mesh, const HeadRig& rig, LidMarginSamples& out);

}  // namespace palpebra::render
