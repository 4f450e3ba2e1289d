// BASELINE: dense blendshape evaluation, as production face rigs do it (see
// dense_blendshapes.hpp). Written the way a careful implementation would be:
// contiguous float arrays, one fused multiply-add pass per shape, which the
// compiler vectorises.
#include "baselines/dense_blendshapes.hpp"

#include <algorithm>

namespace palpebra {

Result<DenseBlendshapes> make_dense_blendshapes(const Mesh& neutral, std::span<const Mesh> targets,
                                                std::span<const std::string> names) {
  if (names.size() != targets.size())
    return Error{"dense blendshapes: " + std::to_string(targets.size()) + " targets but " +
                 std::to_string(names.size()) + " names"};
  DenseBlendshapes s;
  s.vertex_count = neutral.vertex_count();
  s.rest.resize(3 * s.vertex_count);
  for (size_t v = 0; v < s.vertex_count; ++v)
    for (int c = 0; c < 3; ++c) s.rest[3 * v + c] = neutral.positions[v][c];
  for (size_t i = 0; i < targets.size(); ++i) {
    const Mesh& t = targets[i];
    if (t.vertex_count() != s.vertex_count)
      return Error{"dense blendshapes: target '" + names[i] + "' has " + std::to_string(t.vertex_count()) +
                   " vertices; expected " + std::to_string(s.vertex_count) + " (the neutral's)"};
    std::vector<float> d(3 * s.vertex_count);
    for (size_t v = 0; v < s.vertex_count; ++v)
      for (int c = 0; c < 3; ++c) d[3 * v + c] = t.positions[v][c] - neutral.positions[v][c];
    s.deltas.push_back(std::move(d));
    s.names.push_back(names[i]);
  }
  return s;
}

void evaluate_dense_blendshapes(const DenseBlendshapes& s, std::span<const float> weights, std::span<float> out) {
  const size_t n = std::min(out.size(), s.rest.size());
  float* __restrict o = out.data();
  std::copy_n(s.rest.data(), n, o);
  const size_t shapes = std::min(weights.size(), s.deltas.size());
  for (size_t i = 0; i < shapes; ++i) {
    const float w = weights[i];
    const float* __restrict d = s.deltas[i].data();
    for (size_t j = 0; j < n; ++j) o[j] += w * d[j];
  }
}

}  // namespace palpebra
