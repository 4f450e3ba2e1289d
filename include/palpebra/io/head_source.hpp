// palpebra/io/head_source.hpp: where a program's head comes from, one place for
// the `palpebra` commands and the viewer: "default", the shipped scanned head
// (ICT-FaceKit, palpebra/io/scanned_head.hpp, found as data_dir.hpp says),
// "builtin", the procedural head, or a mesh file (OBJ / glTF, in the given
// units), rigged by a rig file from `palpebra rig` or, without one,
// automatically (palpebra/auto_rig/auto_rig.hpp).
#pragma once

#include <string>

#include "palpebra/error.hpp"
#include "palpebra/head/head_rig.hpp"

namespace palpebra::io {

struct HeadSource {
  std::string head = "default";  // "default" (the scanned head), "builtin" (the procedural head), or a mesh file (.obj, .gltf, .glb)
  std::string units;             // "", "mm", "cm" or "m" ("": mm for OBJ, metres for glTF); a head file's only
  std::string rig;               // a rig file from `palpebra rig --out`; empty: rig on the fly
};

// True for "builtin", the procedural head (palpebra/builtin_head/builtin_head.hpp).
bool is_builtin_head(const std::string& head);
// True for "default", the shipped scanned head.
bool is_default_head(const std::string& head);

// The mesh alone (no rig), in millimetres. Errors name the file (and line or
// field); bad units name --units. --units applies to a head file only.
Result<Mesh> load_head_mesh(const HeadSource& source);

// The mesh and its rig: read from `source.rig` (checked against the mesh, see
// rig_file.hpp) or found by the auto-rig; "<file>: cannot rig this head: ..."
// when the auto-rig fails. The built-in head without a rig file is its own
// generated rig; the scanned head is auto-rigged like any file. Normals are
// computed when the file has none.
Result<Head> load_head(const HeadSource& source);

}  // namespace palpebra::io
