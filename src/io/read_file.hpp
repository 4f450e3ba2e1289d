// Internal to palpebra_io: whole-file reading and quoting for error messages.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "palpebra/error.hpp"
#include "palpebra/io/load_limits.hpp"

namespace palpebra::io::detail {

// The file's bytes, or "<file>: cannot open: <reason>", or (past `max_bytes`)
// an error naming the file_bytes limit.
Result<std::string> read_file_bytes(const std::filesystem::path& path,
                                    size_t max_bytes = default_load_limits().max_file_bytes);

// `text` quoted for an error message: at most `max` characters, control and
// non-ASCII bytes written as \xNN so a hostile file cannot garble the terminal.
std::string quote(std::string_view text, size_t max = 40);

}  // namespace palpebra::io::detail
