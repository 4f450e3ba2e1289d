// Eye sockets: the skin behind the lid opening (see
// palpebra/auto_rig/part_classification.hpp, classify_eye_sockets).
#include <algorithm>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <unordered_set>

#include "palpebra/auto_rig/part_classification.hpp"

namespace palpebra {

namespace {
constexpr float kOrbitReachMm = 12.f;  // beyond the globe's outermost surface (auto_rig's attachment reach)

uint64_t edge_key(uint32_t a, uint32_t b) { return (uint64_t(std::min(a, b)) << 32) | std::max(a, b); }

float reach_mm(const Eyeball& e) { return std::max(e.radius_mm, e.profile ? e.profile->max_radius_mm() : 0.f) + kOrbitReachMm; }
}  // namespace

Mesh classify_eye_sockets(const Mesh& mesh, const std::array<Eyeball, 2>& eyes,
                          const std::array<std::array<const std::vector<uint32_t>*, 2>, 2>& margins,
                          size_t* triangles) {
  std::unordered_set<uint64_t> blocked;
  for (const auto& eye : margins)
    for (const std::vector<uint32_t>* m : eye)
      for (size_t k = 0; m && k + 1 < m->size(); ++k) blocked.insert(edge_key((*m)[k], (*m)[k + 1]));
  std::vector<char> eyeball(mesh.vertex_count(), 0);
  for (const Eyeball& e : eyes)
    for (uint32_t v : e.vertices)
      if (v < eyeball.size()) eyeball[v] = 1;
  // Skin triangles, and which of them lie within an orbit.
  const size_t nf = mesh.triangle_count();
  std::vector<char> skin(nf, 0), near(nf, 0);
  std::unordered_map<uint64_t, std::vector<uint32_t>> by_edge;
  for (size_t f = 0; f < nf; ++f) {
    const uint16_t p = mesh.part_of(f);
    const PartKind k = p < mesh.parts.size() ? mesh.parts[p].kind : PartKind::other;
    const Triangle& t = mesh.triangles[f];
    if ((k != PartKind::skin && k != PartKind::lid_margin) || eyeball[t[0]] || eyeball[t[1]] || eyeball[t[2]]) continue;
    skin[f] = 1;
    bool all_near = true;
    for (uint32_t v : t) {
      bool in = false;
      for (const Eyeball& e : eyes) in = in || (mesh.positions[v] - e.centre).norm() <= reach_mm(e);
      all_near = all_near && in;
    }
    near[f] = all_near ? 1 : 0;
    for (int i = 0; i < 3; ++i) by_edge[edge_key(t[size_t(i)], t[size_t((i + 1) % 3)])].push_back(uint32_t(f));
  }
  // Flood from the skin beyond both orbits, never across a margin edge.
  std::vector<char> reached(nf, 0);
  std::vector<uint32_t> stack;
  for (size_t f = 0; f < nf; ++f)
    if (skin[f] && !near[f]) reached[f] = 1, stack.push_back(uint32_t(f));
  while (!stack.empty()) {
    const uint32_t f = stack.back();
    stack.pop_back();
    const Triangle& t = mesh.triangles[f];
    for (int i = 0; i < 3; ++i) {
      const uint64_t key = edge_key(t[size_t(i)], t[size_t((i + 1) % 3)]);
      if (blocked.count(key)) continue;
      for (uint32_t g : by_edge[key])
        if (!reached[g]) reached[g] = 1, stack.push_back(g);
    }
  }
  Mesh out = mesh;
  size_t found = 0;
  if (triangles) *triangles = 0;
  if (mesh.parts.size() + 2 > std::numeric_limits<uint16_t>::max()) return out;  // part indices are 16-bit
  uint16_t part = 0;
  for (size_t f = 0; f < nf; ++f) {
    if (!skin[f] || reached[f] || !near[f]) continue;
    if (found == 0) {
      if (out.parts.empty()) out.parts.push_back(Part{"default", PartKind::other});
      if (out.triangle_part.size() != nf) out.triangle_part.assign(nf, 0);
      part = out.add_part(kEyeSocketPartName, PartKind::canthal);
    }
    out.triangle_part[f] = part;
    ++found;
  }
  if (triangles) *triangles = found;
  return out;
}

}  // namespace palpebra
