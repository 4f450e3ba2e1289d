// Lash parts drawn as cards (lash_cards.hpp).
#include "lash_cards.hpp"

#include <algorithm>
#include <limits>

namespace palpebra::render {

void mark_lash_cards(const Mesh& mesh, std::vector<PartDraw>& parts) {
  for (size_t p = 0; p < parts.size() && !mesh.parts.empty(); ++p) {
    if (mesh.parts[p].kind != PartKind::lashes) continue;
    std::vector<float> shortest;
    for (size_t t = 0; t < mesh.triangle_count(); ++t) {
      if (mesh.part_of(t) != p) continue;
      const Triangle& tri = mesh.triangles[t];
      float e = std::numeric_limits<float>::max();
      for (int k = 0; k < 3; ++k) e = std::min(e, (mesh.positions[tri[k]] - mesh.positions[tri[(k + 1) % 3]]).norm());
      shortest.push_back(e);
    }
    if (shortest.empty()) continue;
    std::nth_element(shortest.begin(), shortest.begin() + shortest.size() / 2, shortest.end());
    if (shortest[shortest.size() / 2] > 0.25f) {
      parts[p].shade = shaders::shade_lash_card;
      parts[p].role = Role::transparent;
    }
  }
}

}  // namespace palpebra::render
