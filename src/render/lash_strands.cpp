// The coordinates lash cards are shaded in (lash_strands.hpp).
#include "lash_strands.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace palpebra::render {
namespace {

uint32_t find(std::vector<uint32_t>& parent, uint32_t v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];
  return v;
}

}  // namespace

void set_lash_card_coordinates(const Mesh& mesh, const std::vector<PartDraw>& parts,
                               const std::array<EyeShade, 2>& eyes, std::vector<Vec2>& uvs) {
  const size_t n = mesh.vertex_count();
  if (uvs.size() != n) uvs.assign(n, Vec2::Zero());
  std::vector<char> card(n, 0);
  std::vector<uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const size_t p = mesh.part_of(t);
    if (p >= parts.size() || parts[p].shade != shaders::shade_lash_card) continue;
    const Triangle& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      card[tri[k]] = 1;
      parent[find(parent, tri[k])] = find(parent, tri[(k + 1) % 3]);
    }
  }
  // Per card: its eye, and its vertices' heights above that globe.
  struct Card {
    float lo = 1e30f, hi = -1e30f;
    int eye = 0;
    int index = 0;
  };
  std::vector<int> card_of(n, -1);
  std::vector<Card> cards;
  for (uint32_t v = 0; v < n; ++v) {
    if (!card[v]) continue;
    const uint32_t root = find(parent, v);
    if (card_of[root] < 0) {
      card_of[root] = int(cards.size());
      Card c;
      const Vec3& x = mesh.positions[v];
      c.eye = (x - eyes[0].centre).squaredNorm() <= (x - eyes[1].centre).squaredNorm() ? 0 : 1;
      c.index = int(cards.size());
      cards.push_back(c);
    }
    card_of[v] = card_of[root];
    Card& c = cards[size_t(card_of[v])];
    const float h = (mesh.positions[v] - eyes[size_t(c.eye)].centre).norm() - eyes[size_t(c.eye)].radius;
    c.lo = std::min(c.lo, h);
    c.hi = std::max(c.hi, h);
  }
  for (uint32_t v = 0; v < n; ++v) {
    if (!card[v]) continue;
    const Card& c = cards[size_t(card_of[v])];
    const EyeShade& e = eyes[size_t(c.eye)];
    const Vec3 rel = mesh.positions[v] - e.centre;
    const Vec3 right = e.up.cross(e.axis).normalized();
    const float phi = std::atan2(rel.dot(e.up), rel.dot(right));  // about the eye's axis
    const float h = rel.norm() - e.radius;
    const float s = phi * e.radius + 0.37f * float(c.index);
    const float t = c.hi > c.lo ? (h - c.lo) / (c.hi - c.lo) : 0.f;
    uvs[v] = Vec2(s, t);
  }
}

}  // namespace palpebra::render
