// The FACS action units palpebra makes, their names and muscles.
#include "palpebra/expressions/action_unit.hpp"

namespace palpebra {

int action_unit_number(ActionUnit au) {
  switch (au) {
    case ActionUnit::au1: return 1;
    case ActionUnit::au2: return 2;
    case ActionUnit::au4: return 4;
    case ActionUnit::au5: return 5;
    case ActionUnit::au6: return 6;
    case ActionUnit::au7: return 7;
    case ActionUnit::au9: return 9;
    case ActionUnit::au43: return 43;
    case ActionUnit::au45: return 45;
    case ActionUnit::au46: return 46;
  }
  return 0;
}

const char* action_unit_name(ActionUnit au) {
  switch (au) {
    case ActionUnit::au1: return "inner brow raiser";
    case ActionUnit::au2: return "outer brow raiser";
    case ActionUnit::au4: return "brow lowerer";
    case ActionUnit::au5: return "upper lid raiser";
    case ActionUnit::au6: return "cheek raiser";
    case ActionUnit::au7: return "lid tightener";
    case ActionUnit::au9: return "nose wrinkler";
    case ActionUnit::au43: return "eyes closed";
    case ActionUnit::au45: return "blink";
    case ActionUnit::au46: return "wink";
  }
  return "";
}

const char* action_unit_muscles(ActionUnit au) {
  switch (au) {
    case ActionUnit::au1: return "frontalis, medial part";
    case ActionUnit::au2: return "frontalis, lateral part";
    case ActionUnit::au4: return "corrugator supercilii, procerus, depressor supercilii";
    case ActionUnit::au5: return "levator palpebrae superioris";
    case ActionUnit::au6: return "orbicularis oculi, orbital part";
    case ActionUnit::au7: return "orbicularis oculi, palpebral part";
    case ActionUnit::au9: return "levator labii superioris alaeque nasi, procerus";
    case ActionUnit::au43:
    case ActionUnit::au45:
    case ActionUnit::au46: return "orbicularis oculi, palpebral part (closure)";
  }
  return "";
}

std::optional<ActionUnit> action_unit_from_number(int number) {
  for (ActionUnit au : kAllActionUnits)
    if (action_unit_number(au) == number) return au;
  return std::nullopt;
}

std::string supported_action_units() {
  std::string s;
  for (ActionUnit au : kAllActionUnits) {
    if (!s.empty()) s += ", ";
    s += std::to_string(action_unit_number(au));
  }
  return s;
}

}  // namespace palpebra
