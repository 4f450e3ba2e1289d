// Internal: how each part of the mesh is drawn (part_draws.cpp): its shading
// kind, mask label and role, and its range of the element buffer (the
// triangles grouped by part).
#pragma once

#include <cstdint>
#include <vector>

#include "palpebra/geometry/mesh.hpp"
#include "palpebra/render/mask_label.hpp"
#include "shaders.hpp"

namespace palpebra::render {

// How a part is drawn.
enum class Role { opaque, transparent, hidden };

struct PartDraw {
  uint32_t first = 0;  // first index in the element buffer
  uint32_t count = 0;  // index count
  int shade = shaders::shade_other;
  MaskLabel label = MaskLabel::other;
  Role role = Role::opaque;
};

// The shading, label and role of a part from its kind (and, for parts of kind
// other, its name: occlusion/blend shells are hidden, tear films wet and clear).
PartDraw classify(const Part& part);

// The element buffer and one draw per part (a mesh without parts is one skin part).
struct PartRanges {
  std::vector<uint32_t> indices;
  std::vector<PartDraw> parts;
};
PartRanges group_triangles_by_part(const Mesh& mesh);

}  // namespace palpebra::render
