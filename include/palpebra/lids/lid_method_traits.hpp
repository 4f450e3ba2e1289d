// palpebra/lids/lid_method_traits.hpp: what each lid method is, in one table.
//
// Everything that differs between the methods is a field here: its name, the
// unit and range of its lid muscles' contraction k (thesis eq. 3.10), the lid
// model its set-up places (and so its gaze-stage deformation), how its lids
// close in a blink, and when its lids are kept on the globe. The engine, the
// calibration and the apps read these fields instead of naming methods.
#pragma once

#include <array>

#include "palpebra/lids/lid_method.hpp"

namespace palpebra {

// The lid model a method's set-up places and its gaze stage moves.
enum class LidModel {
  none,            // the lids stay put
  globe_arcs,      // lids turn on arcs about the eye's centre (ours, palpebra_lids.cpp)
  linear_muscles,  // a Waters linear muscle per lid (thesis eqs. 3.1-3.3)
  eye_muscles,     // the thesis's eye muscle per lid (thesis eqs. 3.5-3.7)
};

// How the lids close in a blink (blink_closure.cpp).
enum class LidClosure {
  geodesic,   // closure weight falls off along the skin's geodesics
  sphincter,  // the orbicularis oculi sphincter's field (Waters)
};

// When the lid skin is pushed out of the globe (lid_globe_contact.cpp).
enum class LidContact {
  always,         // every frame, fully
  while_blinking, // with the blink's strength (0 open)
};

struct LidMethodTraits {
  LidMethod method;
  const char* name;     // as the CLI and the files spell it
  const char* summary;  // one line, for help texts
  // The contraction k of the lid muscles: unit ("deg", "mm"; "none" when the
  // lids have no muscles) and the range calibration searches.
  const char* contraction_unit;
  double k_min, k_max;
  LidModel model;
  LidClosure closure;
  LidContact contact;

  // Whether the gaze moves the lids (and so the method has contraction tables).
  constexpr bool moves_lids() const { return model != LidModel::none; }
  // Whether the lids are driven by a displacement field per unit k
  // (rest + k_upper·unit_upper + k_lower·unit_lower, thesis eqs. 3.1, 3.5).
  constexpr bool muscle_field() const {
    return model == LidModel::linear_muscles || model == LidModel::eye_muscles;
  }
  // The contact stage's strength for a blink in [0, 1].
  constexpr double contact_strength(double blink) const { return contact == LidContact::always ? 1.0 : blink; }
};

// Every method, in the order the CLI lists them (the enum's order).
inline constexpr std::array<LidMethodTraits, 4> kLidMethodTraits = {{
    {LidMethod::eyeball_only, "eyeball-only", "the lids stay put (they still blink)", "none", 0, 0, LidModel::none,
     LidClosure::geodesic, LidContact::while_blinking},
    {LidMethod::waters_linear, "waters-linear", "a Waters linear muscle per lid (thesis eqs. 3.1-3.3)", "mm", -40, 40,
     LidModel::linear_muscles, LidClosure::sphincter, LidContact::while_blinking},
    {LidMethod::eye_muscle, "eye-muscle", "the thesis's eye muscle per lid (thesis eqs. 3.5-3.7)", "mm", -30, 30,
     LidModel::eye_muscles, LidClosure::sphincter, LidContact::while_blinking},
    {LidMethod::palpebra, "palpebra",
     "lids slide over the globe on arcs, follow horizontal gaze, never enter the globe", "deg", -60, 60,
     LidModel::globe_arcs, LidClosure::geodesic, LidContact::always},
}};

constexpr const LidMethodTraits& lid_method_traits(LidMethod m) { return kLidMethodTraits[static_cast<size_t>(m)]; }

// All methods, and those whose lids follow the gaze (all but eyeball-only).
constexpr std::array<LidMethod, 4> all_lid_methods() {
  std::array<LidMethod, 4> a{};
  for (size_t i = 0; i < a.size(); ++i) a[i] = kLidMethodTraits[i].method;
  return a;
}
constexpr std::array<LidMethod, 3> lid_moving_methods() {
  std::array<LidMethod, 3> a{};
  size_t n = 0;
  for (const LidMethodTraits& t : kLidMethodTraits)
    if (t.moves_lids()) a[n++] = t.method;
  return a;
}

// The table's order is the enum's (lid_method_traits indexes by it).
static_assert([] {
  for (size_t i = 0; i < kLidMethodTraits.size(); ++i)
    if (static_cast<size_t>(kLidMethodTraits[i].method) != i) return false;
  return true;
}());
static_assert([] {
  size_t n = 0;
  for (const LidMethodTraits& t : kLidMethodTraits) n += t.moves_lids() ? 1 : 0;
  return n == 3;
}());

}  // namespace palpebra
