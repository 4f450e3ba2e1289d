// libFuzzer target: behaviour specs in TOML (palpebra/io/behaviour_spec_file.hpp
// parse_behaviour_spec_toml), checked by the body the spec targets share
// (behaviour_spec_target.hpp).
#include <cstdint>
#include <string_view>

#include "behaviour_spec_target.hpp"
#include "palpebra/io/behaviour_spec_file.hpp"

PALPEBRA_FUZZ_TARGET(behaviour_toml) {
  using namespace palpebra;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  return fuzz::check_behaviour_spec(io::parse_behaviour_spec_toml(text, "fuzz.toml", fuzz::limits()), "fuzz.toml");
}
