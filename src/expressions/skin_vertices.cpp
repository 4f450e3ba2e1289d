// Skin vertices of a rigged head.
#include "skin_vertices.hpp"

namespace palpebra::detail {

std::vector<uint8_t> skin_vertex_mask(const Head& head) {
  const Mesh& mesh = head.mesh;
  const size_t nv = mesh.positions.size();
  std::vector<uint8_t> eyeball(nv, 0), attached(nv, 0), skin(nv, 0);
  for (const EyeRig& e : head.rig.eyes) {
    for (uint32_t v : e.eyeball.vertices)
      if (v < nv) eyeball[v] = 1;
    for (const auto& a : e.attached)
      if (a[0] < nv) attached[a[0]] = 1;
  }
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const uint16_t p = mesh.part_of(f);
    const PartKind k = p < mesh.parts.size() ? mesh.parts[p].kind : PartKind::skin;
    if (k != PartKind::skin && k != PartKind::lid_margin && k != PartKind::canthal && k != PartKind::other) continue;
    const Triangle& t = mesh.triangles[f];
    bool ok = true;
    for (uint32_t v : t) ok = ok && v < nv && !eyeball[v] && !attached[v];
    if (!ok) continue;
    for (uint32_t v : t) skin[v] = 1;
  }
  return skin;
}

}  // namespace palpebra::detail
