// The shipped scanned head (ICT-FaceKit): made from the kit's OBJs, read back from the .glb.
#include "palpebra/io/scanned_head.hpp"

#include "palpebra/io/data_dir.hpp"
#include "palpebra/io/mesh_file.hpp"
#include "palpebra/io/obj.hpp"

namespace palpebra::io {

Result<MeshWithTargets> load_ict_kit(const std::filesystem::path& folder) {
  MeshLoadOptions cm;
  cm.units = Units::cm;
  Result<Mesh> neutral = load_obj(folder / "generic_neutral_mesh.obj", cm);
  if (!neutral) return neutral.error();
  MeshWithTargets kit;
  kit.mesh = std::move(*neutral);
  for (std::string_view name : kIctEyeShapes) {
    const std::filesystem::path file = folder / (std::string(name) + ".obj");
    Result<Mesh> shape = load_obj(file, cm);
    if (!shape) return shape.error();
    if (shape->positions.size() != kit.mesh.positions.size())
      return Error{file.string() + ": " + std::to_string(shape->positions.size()) + " vertices, expected the neutral mesh's " +
                   std::to_string(kit.mesh.positions.size()) + " (the same topology)"};
    MorphTarget t{std::string(name), {}, {}};
    for (uint32_t v = 0; v < shape->positions.size(); ++v) {
      const Vec3 d = shape->positions[v] - kit.mesh.positions[v];
      if (d.isZero(0)) continue;
      t.vertices.push_back(v);
      t.deltas.push_back(d);
    }
    kit.targets.push_back(std::move(t));
  }
  return kit;
}

Result<std::string> encode_ict_asset(const MeshWithTargets& kit) {
  GltfWriteOptions o;
  o.targets = kit.targets;
  o.compact_indices = true;
  o.millimetre_node = true;
  o.name = "ict-facekit";
  return encode_gltf(kit.mesh, GltfContainer::binary, o);
}

Result<Mesh> target_mesh(const MeshWithTargets& head, std::string_view name) {
  for (const MorphTarget& t : head.targets) {
    if (t.name != name) continue;
    Mesh m = head.mesh;
    for (size_t i = 0; i < t.vertices.size(); ++i) m.positions[t.vertices[i]] += t.deltas[i];
    compute_normals(m);
    return m;
  }
  return Error{"no morph target '" + std::string(name) + "', expected one of the head's " +
               std::to_string(head.targets.size()) + " targets"};
}

Result<MeshWithTargets> load_scanned_head() {
  Result<std::filesystem::path> file = find_shipped_head(std::string(kScannedHeadFile));
  if (!file) return file.error();
  Result<MeshWithTargets> head = load_gltf_with_targets(*file);
  if (!head) return head.error();
  if (head->mesh.positions.size() != kIctVertexCount)
    return Error{file->string() + ": " + std::to_string(head->mesh.positions.size()) + " vertices, expected the kit's " +
                 std::to_string(kIctVertexCount)};
  if (head->targets.size() != kIctEyeShapes.size())
    return Error{file->string() + ": " + std::to_string(head->targets.size()) + " morph targets, expected the kit's " +
                 std::to_string(kIctEyeShapes.size()) + " eye shapes"};
  for (size_t k = 0; k < kIctEyeShapes.size(); ++k)
    if (head->targets[k].name != kIctEyeShapes[k])
      return Error{file->string() + ": morph target " + std::to_string(k) + " is '" + head->targets[k].name +
                   "', expected '" + std::string(kIctEyeShapes[k]) + "'"};
  return head;
}

}  // namespace palpebra::io
