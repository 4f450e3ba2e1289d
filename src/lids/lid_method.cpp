// The lid methods' names, read from their traits table (lid_method_traits.hpp).
#include "palpebra/lids/lid_method.hpp"

#include "palpebra/lids/lid_method_traits.hpp"

namespace palpebra {

const char* lid_method_name(LidMethod m) {
  const auto i = static_cast<size_t>(m);
  return i < kLidMethodTraits.size() ? kLidMethodTraits[i].name : "?";
}

Result<LidMethod> lid_method_from_name(std::string_view name) {
  for (const LidMethodTraits& t : kLidMethodTraits)
    if (name == t.name) return t.method;
  return Error{"unknown lid method '" + std::string(name) + "'; expected one of " + lid_method_list()};
}

std::string lid_method_list() {
  std::string s;
  for (const LidMethodTraits& t : kLidMethodTraits) {
    if (!s.empty()) s += ", ";
    s += t.name;
  }
  return s;
}

}  // namespace palpebra
