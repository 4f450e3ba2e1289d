// palpebra/expressions/action_unit.hpp: the FACS action units around the eyes
// that palpebra makes, and the muscles that make each (Ekman & Friesen, FACS).
//
//   AU1   inner brow raiser   frontalis, medial part           (Waters linear muscle)
//   AU2   outer brow raiser   frontalis, lateral part          (Waters linear muscle)
//   AU4   brow lowerer        corrugator supercilii, procerus,
//                             depressor supercilii             (Waters linear muscles)
//   AU5   upper lid raiser    levator palpebrae superioris: the lid muscle the
//                             gaze drives (added to its contraction)
//   AU6   cheek raiser        orbicularis oculi, orbital part  (Waters sphincter),
//                             and the lower lid it pushes up (lid drive)
//   AU7   lid tightener       orbicularis oculi, palpebral part (lid drive)
//   AU9   nose wrinkler       levator labii superioris alaeque nasi, with the
//                             procerus: the upper-face part only
//   AU43  eyes closed, AU45 blink, AU46 wink: closure of one eye (blink stage)
#pragma once

#include <array>
#include <optional>
#include <string>

namespace palpebra {

enum class ActionUnit { au1, au2, au4, au5, au6, au7, au9, au43, au45, au46 };
inline constexpr size_t kActionUnitCount = 10;
inline constexpr std::array<ActionUnit, kActionUnitCount> kAllActionUnits = {
    ActionUnit::au1, ActionUnit::au2, ActionUnit::au4,  ActionUnit::au5,  ActionUnit::au6,
    ActionUnit::au7, ActionUnit::au9, ActionUnit::au43, ActionUnit::au45, ActionUnit::au46};

// The FACS number (1, 2, 4, 5, 6, 7, 9, 43, 45, 46).
int action_unit_number(ActionUnit au);
// The FACS name ("inner brow raiser").
const char* action_unit_name(ActionUnit au);
// The muscles that make it ("frontalis, medial part").
const char* action_unit_muscles(ActionUnit au);
// The AU with this FACS number; nullopt when palpebra does not make it.
std::optional<ActionUnit> action_unit_from_number(int number);
// "1, 2, 4, 5, 6, 7, 9, 43, 45, 46": for error messages.
std::string supported_action_units();

}  // namespace palpebra
