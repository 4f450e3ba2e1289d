// One pass over a JSON text counting '[' / '{' nesting outside strings.
#include "nesting_depth.hpp"

#include "palpebra/io/load_limits.hpp"

namespace palpebra::io::detail {

Result<void> check_nesting_depth(std::string_view text, const std::string& name, size_t max_depth) {
  size_t depth = 0, line = 1;
  bool in_string = false, escaped = false;
  for (char c : text) {
    if (c == '\n') ++line;
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth)
        return Error{name + ":" + std::to_string(line) + ": " +
                     over_limit("arrays/objects nest " + std::to_string(depth) + " deep", "nesting_depth", max_depth)};
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return {};
}

}  // namespace palpebra::io::detail
