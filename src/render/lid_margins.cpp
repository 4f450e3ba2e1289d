// The lid margins as the shaders get them (lid_margins.hpp).
#include "lid_margins.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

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
  for (int e = 0; e < 2; ++e) {
    out.upper_fit[e] = fit_margin(&out.upper[e * k], k);
    out.lower_fit[e] = fit_margin(&out.lower[e * k], k);
  }
}

MarginFit fit_margin(const Vec3* samples, int count) {
  MarginFit f;
  float lo = samples[0].x(), hi = lo;
  for (int i = 0; i < count; ++i) {
    lo = std::min(lo, samples[i].x());
    hi = std::max(hi, samples[i].x());
  }
  f.centre_x = 0.5f * (lo + hi);
  f.half_width = std::max(0.5f * (hi - lo), 1e-3f);
  Eigen::Matrix4d ata = Eigen::Matrix4d::Zero();
  Eigen::Vector4d aty = Eigen::Vector4d::Zero();
  for (int i = 0; i < count; ++i) {
    const double t = (double(samples[i].x()) - f.centre_x) / f.half_width;
    const Eigen::Vector4d row(1, t, t * t, t * t * t);
    ata += row * row.transpose();
    aty += row * double(samples[i].y());
  }
  // A tiny ridge keeps a degenerate margin (all samples at one x) solvable.
  ata.diagonal().array() += 1e-9;
  const Eigen::Vector4d c = ata.ldlt().solve(aty);
  f.coeff = c.cast<float>();
  return f;
}

}  // namespace palpebra::render
