#include "head_source.hpp"

namespace palpebra::cli {

void add_head_options(CLI::App& sub, HeadOptions& o) {
  sub.add_option("--head", o.head, "head: 'default' (the scanned ICT-FaceKit head), 'builtin' (the procedural head) or a mesh file (.obj, .gltf, .glb)")
      ->capture_default_str();
  sub.add_option("--units", o.units, "units of a head file: mm, cm or m (default: mm for OBJ, metres for glTF)")
      ->check(CLI::IsMember({"mm", "cm", "m"}));
  sub.add_option("--rig", o.rig, "rig file written by `palpebra rig` (default: rig the head on the fly)");
}

Result<Mesh> load_head_mesh(const HeadOptions& o) { return io::load_head_mesh(o); }

Result<Head> load_head(const HeadOptions& o) { return io::load_head(o); }

}  // namespace palpebra::cli
