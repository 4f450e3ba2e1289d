// The per-vertex displacement fields of the skin action units.
#include "palpebra/expressions/expression_field.hpp"

#include "skin_vertices.hpp"

namespace palpebra {

std::optional<size_t> skin_channel(ActionUnit au, Side side) {
  for (size_t i = 0; i < kSkinActionUnits.size(); ++i)
    if (kSkinActionUnits[i] == au) return 2 * i + size_t(side);
  return std::nullopt;
}

std::array<float, kSkinChannelCount> ExpressionField::intensities(const Expression& e) {
  std::array<float, kSkinChannelCount> w{};
  for (size_t i = 0; i < kSkinActionUnits.size(); ++i)
    for (Side s : {Side::left, Side::right}) w[2 * i + size_t(s)] = float(e.at(kSkinActionUnits[i], s));
  return w;
}

ExpressionField build_expression_field(const Head& head, const FaceMuscles& fm) {
  ExpressionField field;
  const std::vector<uint8_t> skin = detail::skin_vertex_mask(head);
  for (uint32_t v = 0; v < skin.size(); ++v) {
    if (!skin[v]) continue;
    const Vec3& p = head.mesh.positions[v];
    const float x = fm.frame.to_local(p).x();
    std::array<Vec3, kSkinChannelCount> d;
    d.fill(Vec3::Zero());
    bool moves = false;
    for (Side s : {Side::left, Side::right}) {
      const float w = fm.side_weight(s, x);
      if (w == 0) continue;
      const SideMuscles& m = fm.sides[size_t(s)];
      auto lin = [&](const LinearMuscle& mu, double k) { return Vec3(w * mu.displacement(p, k)); };
      const Vec3 central = float(kFrontalisCentralShare) * lin(m.frontalis_central, m.k_frontalis_central);
      const Vec3 au1 = lin(m.frontalis_medial, m.k_frontalis_medial) + central;
      const Vec3 au2 = lin(m.frontalis_lateral, m.k_frontalis_lateral) + central;
      const Vec3 procerus = lin(m.procerus, m.k_procerus);
      const Vec3 au4 = lin(m.corrugator, m.k_corrugator) + procerus + lin(m.depressor_supercilii, m.k_depressor);
      const Vec3 au6 = w * m.orbicularis_orbital.displacement(p, m.k_orbicularis_orbital);
      const Vec3 au9 = lin(m.levator_alaeque_nasi, m.k_levator_alaeque_nasi) + float(kAu9ProcerusShare) * procerus;
      const Vec3 per_au[5] = {au1, au2, au4, au6, au9};
      for (size_t i = 0; i < 5; ++i) {
        d[2 * i + size_t(s)] = per_au[i];
        if (per_au[i].squaredNorm() > 1e-6f) moves = true;
      }
    }
    if (!moves) continue;
    field.vertices.push_back(v);
    field.unit.push_back(d);
  }
  return field;
}

}  // namespace palpebra
