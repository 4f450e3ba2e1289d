// Internal: the coordinates lash cards are shaded in (lash_strands.cpp).
//
// A lash card (a scanned head's textured strip of lashes, lash_cards.hpp) is
// drawn with procedural strands: curved, tapered hairs that run from the
// card's root edge (at the lid margin, nearest the globe) to its tip and thin
// to nothing there, never broken along their length. Each card vertex gets
// (s, t) in place of its UV: s the position along the lid in millimetres (arc
// length about the eye's axis, shifted per card so stacked cards do not
// repeat one another's strands), t in [0, 1] from the card's root (0) to
// its tip (1), from the vertex's height above the globe.
#pragma once

#include <array>
#include <vector>

#include "eye_shading.hpp"
#include "part_draws.hpp"

namespace palpebra::render {

// `uvs` (one per vertex; the mesh's, or zeros) with the lash-card vertices'
// replaced by (s, t). Cards are the connected pieces of the parts `parts`
// marks shade_lash_card; parts[p] is mesh part p.
void set_lash_card_coordinates(const Mesh& mesh, const std::vector<PartDraw>& parts,
                               const std::array<EyeShade, 2>& eyes, std::vector<Vec2>& uvs);

}  // namespace palpebra::render
