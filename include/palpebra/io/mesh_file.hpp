// palpebra/io/mesh_file.hpp: load and save meshes by file extension.
//
// OBJ (.obj, with its groups/materials as parts) and glTF 2.0 (.gltf, .glb).
// palpebra works in millimetres: OBJ files are read as millimetres unless told
// otherwise, glTF files in their own metres. Errors name the file and the line
// (OBJ) or the field (glTF) and say what was expected. Extensions are matched
// case-insensitively; anything else is refused with the list of supported ones.
// The format-specific readers and writers are in palpebra/io/obj.hpp and gltf.hpp.
#pragma once

#include <filesystem>
#include <optional>
#include <string_view>

#include "palpebra/error.hpp"
#include "palpebra/geometry/mesh.hpp"
#include "palpebra/io/load_limits.hpp"

namespace palpebra::io {

enum class Units { mm, cm, m };
std::optional<Units> units_from_name(std::string_view s);  // "mm" | "cm" | "m"
double millimetres_per(Units u);

struct MeshLoadOptions {
  std::optional<Units> units;  // unset: mm for OBJ, m for glTF
  LoadLimits limits = default_load_limits();  // file size, vertex and triangle counts (load_limits.hpp)
};

Result<Mesh> load_mesh(const std::filesystem::path& path, const MeshLoadOptions& options = {});
// Writes atomically: OBJ in millimetres, glTF in metres (its own unit).
Result<void> save_mesh(const Mesh& mesh, const std::filesystem::path& path);

}  // namespace palpebra::io
