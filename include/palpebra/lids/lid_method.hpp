// palpebra/lids/lid_method.hpp: the selectable ways of moving the lids. What
// each one is (name, contraction unit and range, lid model, closure, contact)
// is in one table, lid_method_traits.hpp.
#pragma once

#include <string>
#include <string_view>

#include "palpebra/error.hpp"

namespace palpebra {

enum class LidMethod {
  eyeball_only,   // the lids stay put: the thesis's baseline
  waters_linear,  // Waters linear muscles on the lids, driven by the gaze table
  eye_muscle,     // the thesis's eye muscle model (thesis eqs. 3.5-3.11)
  palpebra,       // ours: lids slide on the globe, horizontal gaze, geodesic falloff
};

const char* lid_method_name(LidMethod m);
// The method of a name, or "unknown lid method 'x'; expected one of eyeball-only, ...".
Result<LidMethod> lid_method_from_name(std::string_view name);
// "eyeball-only, waters-linear, eye-muscle, palpebra"
std::string lid_method_list();

}  // namespace palpebra
