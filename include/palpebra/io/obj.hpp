// palpebra/io/obj.hpp: Wavefront OBJ, read and written.
//
// Reading: `v`, `vt`, `vn` and `f` (triangles, quads and n-gons, fan-triangulated;
// `v`, `v/vt`, `v//vn`, `v/vt/vn`; negative indices count back from the last one
// read). `usemtl` names a face's part; without one the `g` / `o` name does; else
// the part is "default". A part's kind is guessed from its name
// (part_kind_from_name) unless the file carries palpebra's own comment
//   # palpebra-part-kind <kind> <part name>
// which the writer emits so kinds round-trip. `mtllib`, `s`, `l`, `p`, comments and
// unknown keywords are ignored, as OBJ readers do.
//
// The mesh is welded exactly as the file is: mesh vertex i is the file's `v` number
// i + 1, so vertex indices match the file (and its blendshape siblings). A vertex's
// uv is the first `vt` a face uses with it; its normal likewise. Where faces give
// one vertex different uvs (a UV seam), every triangle corner keeps its own in
// Mesh::corner_uvs (the vertices stay welded). When some used
// vertex has no `vn`, normals are recomputed (compute_normals).
//
// Errors read "<name>:<line>: <what is wrong>, expected <what>".
#pragma once

#include <filesystem>
#include <istream>
#include <ostream>
#include <string>
#include <string_view>

#include "palpebra/error.hpp"
#include "palpebra/geometry/mesh.hpp"
#include "palpebra/io/mesh_file.hpp"

namespace palpebra::io {

// Parses OBJ text. `name` is used in error messages (usually the file path).
// Coordinates are multiplied by millimetres_per(options.units or mm).
Result<Mesh> parse_obj(std::string_view text, const std::string& name, const MeshLoadOptions& options = {});
// Reads the whole stream, then parse_obj.
Result<Mesh> read_obj(std::istream& in, const std::string& name, const MeshLoadOptions& options = {});
// Reads an OBJ file ("<file>: cannot open: ..." when it cannot be read).
Result<Mesh> load_obj(const std::filesystem::path& path, const MeshLoadOptions& options = {});

// Writes OBJ text: positions converted from mm to `units`, vt / vn when the mesh
// has them (with corner_uvs: one vt per distinct corner uv, in order of first use), one `g` + `usemtl` per run of triangles of one part, faces v/vt/vn.
// Floats are written in their shortest exact form, so reading back gives the
// same floats bit for bit (units mm). Fails on an invalid mesh (validate_mesh).
Result<void> write_obj(const Mesh& mesh, std::ostream& out, Units units = Units::mm);
// write_obj into a file, atomically (write_file_atomically).
Result<void> save_obj(const Mesh& mesh, const std::filesystem::path& path, Units units = Units::mm);

}  // namespace palpebra::io
