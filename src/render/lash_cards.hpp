// Internal: lash parts drawn as cards (lash_cards.cpp). Thin geometric strands
// are drawn as they are; wide cards (scanned heads texture their lashes onto
// strips) get procedural strands, blended.
#pragma once

#include <vector>

#include "part_draws.hpp"

namespace palpebra::render {

// Marks each lash part of `mesh` whose median shortest triangle edge is over
// 0.25 mm as a lash card (shade_lash_card, transparent). `parts` is one draw
// per mesh part (group_triangles_by_part).
void mark_lash_cards(const Mesh& mesh, std::vector<PartDraw>& parts);

}  // namespace palpebra::render
