// The lid margins as the shaders get them (lid_margins.hpp).
#include "lid_margins.hpp"

#include <algorithm>

namespace palpebra::render {

void sample_lid_margins(const Mesh& mesh, const HeadRig& rig, LidMarginSamples& out) {
  out.count = 0;
  for (const EyeRig& e : rig.eyes)
    if (e.upper_margin.size() < 2 || e.lower_margin.size() < 2) return;
  const int k = shaders::kMarginSamples;
  auto sample = [&](const std::vector<uint32_t>& m, std::array<Vec3, 2 * shaders::kMarginSamples>& samples, int eye) {
    for (int i = 0; i < k; ++i) {
      const float s = float(i) / float(k - 1) * float(m.size() - 1);
      const size_t a = std::min(static_cast<size_t>(s), m.size() - 2);
      const float t = s - float(a);
      samples[eye * k + i] = (1 - t) * mesh.positions[m[a]] + t * mesh.positions[m[a + 1]];
    }
  };
  for (int e = 0; e < 2; ++e) {
    for (uint32_t v : rig.eyes[e].upper_margin) if (v >= mesh.vertex_count()) return;
    for (uint32_t v : rig.eyes[e].lower_margin) if (v >= mesh.vertex_count()) return;
    sample(rig.eyes[e].upper_margin, out.upper, e);
    sample(rig.eyes[e].lower_margin, out.lower, e);
  }
  out.count = k;
}

}  // namespace palpebra::render
