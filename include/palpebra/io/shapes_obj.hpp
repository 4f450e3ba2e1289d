// palpebra/io/shapes_obj.hpp: a head and its eye shape set as a folder of OBJ
// files, one per shape, that load as shape keys (Blender) or blend shapes (Maya).
//
//   FOLDER/neutral.obj           the rest head
//   FOLDER/<target>.obj          rest + the shape's delta (eyeBlinkLeft.obj, ...),
//                                the eyes at rest
// Every file has the same `v` lines in the same order and count as the input,
// in the input's units; an OBJ input's other lines (vt, vn, f, g, usemtl,
// comments) are copied byte for byte, only the `v` coordinates change. A head
// that was not an OBJ (glTF, the built-in head) is written by write_obj.
//
// The folder is written whole or not at all: every file is made in memory
// first, then written into a temporary folder beside FOLDER that is renamed to
// it. An existing FOLDER gets its files replaced one by one, atomically each.
#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "palpebra/error.hpp"
#include "palpebra/head/head_rig.hpp"
#include "palpebra/io/mesh_file.hpp"
#include "palpebra/shapes/eye_shape_set.hpp"

namespace palpebra::io {

// `text` (an OBJ file's, named `name` in errors) with its k-th `v` line's
// three coordinates replaced by positions_mm[k] in `units` (shortest exact float
// text); anything after the third coordinate on the line (w, colours) and
// every other line are kept byte for byte. Errors when the file's `v` count
// differs from positions_mm.size().
Result<std::string> replace_obj_positions(std::string_view text, const std::string& name,
                                          std::span<const Vec3> positions_mm, Units units);

struct ShapesObjSource {
  std::optional<std::filesystem::path> obj_file;  // the input OBJ, whose lines are kept
  Units units = Units::mm;                        // the input's units (written back in them)
};

Result<void> write_shapes_obj_folder(const std::filesystem::path& folder, const Head& head, const EyeShapeSet& set,
                                     const ShapesObjSource& source);

}  // namespace palpebra::io
