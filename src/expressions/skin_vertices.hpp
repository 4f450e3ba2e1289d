// Private to src/expressions: which vertices are skin (the same test as the lid
// regions: skin-like parts, not an eyeball's, not attached to a lid).
#pragma once

#include <cstdint>
#include <vector>

#include "palpebra/head/head_rig.hpp"

namespace palpebra::detail {

// 1 per skin vertex of head.mesh.
std::vector<uint8_t> skin_vertex_mask(const Head& head);

}  // namespace palpebra::detail
