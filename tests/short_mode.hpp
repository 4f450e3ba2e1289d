// The suites' short form (issue #16): PALPEBRA_TEST_SHORT=1, which the
// sanitizer stage sets (scripts/test.sh asan), runs the CLI suite and the soak
// on smaller inputs that take the same code paths (a shorter clip, a coarser
// grid, fewer repetitions); every contract is still checked. Unit suites have
// no short form: they always run in full.
#pragma once

#include <cstdlib>
#include <string_view>

namespace palpebra::test {

inline bool short_mode() {
  const char* v = std::getenv("PALPEBRA_TEST_SHORT");
  return v != nullptr && *v != '\0' && std::string_view(v) != "0";
}

}  // namespace palpebra::test
