// The head a program works on: the shipped scanned head, the built-in one or a
// file, with a saved or automatic rig.
#include "palpebra/io/head_source.hpp"

#include "palpebra/head/auto_rig.hpp"
#include "palpebra/head/builtin_head.hpp"
#include "palpebra/io/mesh_file.hpp"
#include "palpebra/io/rig_file.hpp"
#include "palpebra/io/scanned_head.hpp"

namespace palpebra::io {

bool is_builtin_head(const std::string& head) { return head == "builtin"; }

bool is_default_head(const std::string& head) { return head == "default"; }

Result<Mesh> load_head_mesh(const HeadSource& s) {
  if (is_builtin_head(s.head)) return make_builtin_head().mesh;
  if (is_default_head(s.head)) {
    Result<MeshWithTargets> scanned = load_scanned_head();
    if (!scanned) return scanned.error();
    return std::move(scanned->mesh);
  }
  MeshLoadOptions options;
  if (!s.units.empty()) {
    options.units = units_from_name(s.units);
    if (!options.units) return Error{"--units '" + s.units + "': expected mm, cm or m"};
  }
  return load_mesh(s.head, options);
}

Result<Head> load_head(const HeadSource& s) {
  if (is_builtin_head(s.head) && s.rig.empty()) return make_builtin_head();
  Result<Mesh> mesh = load_head_mesh(s);
  if (!mesh) return mesh.error();
  Head head;
  head.mesh = std::move(*mesh);
  if (!s.rig.empty()) {
    Result<HeadRig> rig = read_rig_json(s.rig, head.mesh);
    if (!rig) return rig.error();
    head.rig = std::move(*rig);
  } else {
    Result<HeadRig> rig = auto_rig(head.mesh);
    if (!rig)
      return Error{(is_default_head(s.head) ? std::string(kScannedHeadFile) : s.head) +
                   ": cannot rig this head: " + rig.error().message};
    head.rig = std::move(*rig);
  }
  if (head.mesh.normals.size() != head.mesh.positions.size()) compute_normals(head.mesh);
  return head;
}

}  // namespace palpebra::io
