// Blink x look-down, blended linearly from the base shapes, against the globe
// turned down by the look weight (shapes/blend_clearance.hpp).
#include "palpebra/shapes/blend_clearance.hpp"

#include <algorithm>
#include <array>
#include <limits>

#include "palpebra/lids/lid_measurements.hpp"

namespace palpebra {

BlendClearance blink_look_down_clearance(const Head& head, const EyeShapeSet& set,
                                         const std::vector<double>& blink_weights,
                                         const std::vector<double>& down_weights) {
  BlendClearance r;
  r.blink_weights = blink_weights;
  r.down_weights = down_weights;
  r.clearance_mm.assign(blink_weights.size() * down_weights.size(), 0.0);
  r.min_clearance_mm = std::numeric_limits<double>::infinity();
  const Mesh& rest = head.mesh;
  const std::array<std::vector<uint32_t>, 2> sets{clearance_vertices(rest, head.rig.eyes[0]),
                                                  clearance_vertices(rest, head.rig.eyes[1])};
  std::vector<uint32_t> moved;
  for (const EyeShape& s : set.shapes) moved.insert(moved.end(), s.vertices.begin(), s.vertices.end());
  Mesh blended = rest;
  for (size_t b = 0; b < blink_weights.size(); ++b)
    for (size_t d = 0; d < down_weights.size(); ++d) {
      const double wb = std::clamp(blink_weights[b], 0.0, 1.0), wd = std::clamp(down_weights[d], 0.0, 1.0);
      std::vector<double> w(set.shapes.size(), 0.0);
      for (size_t k = 0; k < set.shapes.size(); ++k) {
        const ShapeDefinition::Kind kind = set.shapes[k].definition.kind;
        if (kind == ShapeDefinition::Kind::blink) w[k] = wb;
        if (kind == ShapeDefinition::Kind::look_down) w[k] = wd;
      }
      blend_shapes(set, w, blended);
      double clearance = std::numeric_limits<double>::infinity();
      for (int e = 0; e < 2; ++e) {
        EyeAngles turned;
        turned.pitch_deg = -wd * set.angles.down_deg;
        clearance = std::min(clearance, measure_eye(rest, blended, head.rig.eyes[size_t(e)], turned, sets[size_t(e)])
                                            .min_clearance_mm);
      }
      r.clearance_mm[b * down_weights.size() + d] = clearance;
      if (clearance < r.min_clearance_mm) {
        r.min_clearance_mm = clearance;
        r.worst_blink = blink_weights[b];
        r.worst_down = down_weights[d];
      }
      for (uint32_t v : moved) blended.positions[v] = rest.positions[v];
    }
  if (r.clearance_mm.empty()) r.min_clearance_mm = 0;
  return r;
}

BlendClearance blink_look_down_clearance(const Head& head, const EyeShapeSet& set) {
  std::vector<double> steps;
  for (int i = 0; i <= 10; ++i) steps.push_back(0.1 * i);
  return blink_look_down_clearance(head, set, steps, steps);
}

}  // namespace palpebra
