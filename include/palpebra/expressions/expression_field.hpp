// palpebra/expressions/expression_field.hpp: the skin displacement each brow
// and cheek action unit makes at intensity 1, per vertex, precomputed.
//
// The channels are AU1, AU2, AU4, AU6 (its orbital, cheek part) and AU9, each
// per side: 10 channels. Channel c's field at vertex P is the sum of its
// muscles' displacements (thesis eq. 3.1 for the linear muscles, Waters'
// sphincter for AU6) at their intensity-1 contractions, evaluated on the rest
// mesh and weighted by the side weight (FaceMuscles::side_weight). The
// displacement of an expression is Σ_c intensity_c · field_c(P): linear in the
// intensities, as Waters' muscles are in k.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "palpebra/expressions/expression_state.hpp"
#include "palpebra/expressions/face_muscles.hpp"

namespace palpebra {

inline constexpr size_t kSkinChannelCount = 10;
inline constexpr std::array<ActionUnit, 5> kSkinActionUnits = {ActionUnit::au1, ActionUnit::au2, ActionUnit::au4,
                                                              ActionUnit::au6, ActionUnit::au9};
// The channel of a skin AU on a side; nullopt for the lid and closure AUs.
std::optional<size_t> skin_channel(ActionUnit au, Side side);

struct ExpressionField {
  std::vector<uint32_t> vertices;                           // skin vertices any channel moves, sorted
  std::vector<std::array<Vec3, kSkinChannelCount>> unit;     // per entry: displacement per unit intensity (mm)
  // The channel intensities of `e` (index by skin_channel).
  static std::array<float, kSkinChannelCount> intensities(const Expression& e);
};

// Builds the field on the rest mesh of `head` for the placed muscles. Only
// skin-like vertices move (not eyeballs, not attached parts); a vertex is kept
// when some channel moves it by more than 1e-3 mm.
ExpressionField build_expression_field(const Head& head, const FaceMuscles& muscles);

}  // namespace palpebra
