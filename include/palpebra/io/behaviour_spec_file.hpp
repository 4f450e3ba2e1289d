// palpebra/io/behaviour_spec_file.hpp: behaviour specs from TOML or JSON files.
//
// The format is documented, with a commented example, in docs/behaviour-spec.md.
// Every key is optional except what an event needs; unknown keys are errors
// (they are usually typos). Errors name the file, the line (TOML) and the
// field: "scene.toml:14: timeline[1].point_mm: expected an array of 3 numbers (mm)".
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "palpebra/behaviour/behaviour_spec.hpp"
#include "palpebra/error.hpp"
#include "palpebra/io/load_limits.hpp"

namespace palpebra::io {

// Parses TOML text; `name` (usually the file name) prefixes error messages.
// The result has passed validate().
Result<BehaviourSpec> parse_behaviour_spec_toml(std::string_view text, const std::string& name,
                                                const LoadLimits& limits = default_load_limits());
// Parses JSON text with the same fields (JSON has no comments; lines are given
// for syntax errors, field paths for everything else).
Result<BehaviourSpec> parse_behaviour_spec_json(std::string_view text, const std::string& name,
                                                const LoadLimits& limits = default_load_limits());
// Reads a .toml or .json file (chosen by extension).
Result<BehaviourSpec> load_behaviour_spec(const std::filesystem::path& path,
                                          const LoadLimits& limits = default_load_limits());

}  // namespace palpebra::io
