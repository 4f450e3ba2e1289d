// Internal to palpebra_io: the nesting depth of a JSON text, checked before any
// parser (nlohmann's, tinygltf's) or recursive walker sees it.
#pragma once

#include <string>
#include <string_view>

#include "palpebra/error.hpp"

namespace palpebra::io::detail {

// Fails, naming the line, when arrays/objects nest deeper than `max_depth`.
// Brackets inside strings do not count. Says nothing about JSON validity.
Result<void> check_nesting_depth(std::string_view text, const std::string& name, size_t max_depth);

}  // namespace palpebra::io::detail
