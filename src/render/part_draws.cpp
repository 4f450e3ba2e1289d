// How each part of the mesh is drawn (part_draws.hpp).
#include "part_draws.hpp"

#include <algorithm>
#include <cctype>
#include <string>

namespace palpebra::render {
namespace {

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

}  // namespace

PartDraw classify(const Part& part) {
  PartDraw d;
  const std::string n = lower(part.name);
  auto has = [&](const char* s) { return n.find(s) != std::string::npos; };
  d.label = mask_label_of(part.kind);
  switch (part.kind) {
    case PartKind::skin: d.shade = shaders::shade_skin; break;
    case PartKind::sclera: d.shade = shaders::shade_sclera; break;
    case PartKind::iris: d.shade = shaders::shade_iris; break;
    case PartKind::pupil: d.shade = shaders::shade_pupil; break;
    case PartKind::cornea: d.shade = shaders::shade_cornea; d.role = Role::transparent; break;
    case PartKind::lid_margin: d.shade = shaders::shade_lid_margin; break;
    case PartKind::lashes: d.shade = shaders::shade_lashes; break;
    case PartKind::teeth: d.shade = shaders::shade_other; break;
    case PartKind::canthal:
    case PartKind::other:
      d.shade = shaders::shade_other;
      // Scanned heads carry helper shells around the eye: occlusion and blend
      // shells are textured shadows we replace with our own; hide them. Tear
      // films are drawn as a clear wet layer.
      if (has("occlusion") || has("blend") || has("shadow")) d.role = Role::hidden;
      if (has("lacrimal") || has("tear") || has("fluid") || has("wet")) {
        d.shade = shaders::shade_wet_film;
        d.role = Role::transparent;
      }
      break;
  }
  return d;
}

PartRanges group_triangles_by_part(const Mesh& mesh) {
  const size_t part_count = std::max<size_t>(mesh.parts.size(), 1);
  std::vector<std::vector<uint32_t>> by_part(part_count);
  for (size_t t = 0; t < mesh.triangle_count(); ++t) {
    const uint16_t p = std::min<uint16_t>(mesh.part_of(t), static_cast<uint16_t>(part_count - 1));
    by_part[p].insert(by_part[p].end(), mesh.triangles[t].begin(), mesh.triangles[t].end());
  }
  PartRanges out;
  for (size_t p = 0; p < part_count; ++p) {
    PartDraw d = mesh.parts.empty() ? classify(Part{"mesh", PartKind::skin}) : classify(mesh.parts[p]);
    d.first = static_cast<uint32_t>(out.indices.size());
    d.count = static_cast<uint32_t>(by_part[p].size());
    out.indices.insert(out.indices.end(), by_part[p].begin(), by_part[p].end());
    out.parts.push_back(d);
  }
  return out;
}

}  // namespace palpebra::render
