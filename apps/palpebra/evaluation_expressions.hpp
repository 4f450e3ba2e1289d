// `palpebra evaluate`, section 6: the six basic emotions on the built-in head
// (palpebra method), a picture per emotion and what each does, measured.
#pragma once

#include <filesystem>
#include <ostream>

#include <nlohmann/json.hpp>

#include "evaluation_sections.hpp"

namespace palpebra::cli {

// Renders neutral + each emotion at intensity 1 (camera "face") into one grid
// PNG `file` in `dir`, and measures per emotion the left eye's upper-lid rise,
// aperture change and the medial/lateral brow rise (mm, face frame).
Result<nlohmann::json> expressions_section(const BuiltinSetup& s, const std::filesystem::path& dir, const std::string& file);
// Its Markdown.
void expressions_md(std::ostream& s, const nlohmann::json& section);

}  // namespace palpebra::cli
