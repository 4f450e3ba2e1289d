// glTF 2.0 writer: one shared vertex block, one primitive (and material) per part.
//
// Buffer layout (one buffer, 4-byte aligned views):
//   view 0  POSITION    #V x VEC3 float, metres   (ARRAY_BUFFER)
//   view 1  NORMAL      #V x VEC3 float, unit     (ARRAY_BUFFER, when the mesh has normals)
//   view 2  TEXCOORD_0  #V x VEC2 float           (ARRAY_BUFFER, when the mesh has uvs)
//   view k  indices of part k, uint32             (ELEMENT_ARRAY_BUFFER)
// Sharing the attribute accessors between primitives is what lets the reader keep
// the mesh welded (see palpebra/io/gltf.hpp).
#include <tiny_gltf.h>

#include <cstring>
#include <limits>
#include <sstream>

#include "palpebra/io/atomic_file.hpp"
#include "palpebra/io/gltf.hpp"
#include "gltf_buffer.hpp"

namespace palpebra::io {

namespace {

using gltf_buffer::add_accessor;
using gltf_buffer::add_view;

}  // namespace

Result<std::string> encode_gltf(const Mesh& mesh, GltfContainer container) {
  if (const Result<void> ok = validate_mesh(mesh); !ok)
    return Error{"cannot write glTF: invalid mesh: " + ok.error().message + ", expected a valid mesh"};
  if (mesh.triangles.empty()) return Error{"cannot write glTF: the mesh has no triangles, expected at least one"};
  const size_t nv = mesh.vertex_count();
  if (nv > std::numeric_limits<uint32_t>::max()) return Error{"cannot write glTF: too many vertices, expected < 2^32"};

  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "palpebra";
  m.buffers.emplace_back();

  // Positions in metres, with the min/max the spec requires.
  std::vector<float> pos(3 * nv);
  std::vector<double> lo(3, std::numeric_limits<double>::infinity()), hi(3, -std::numeric_limits<double>::infinity());
  for (size_t v = 0; v < nv; ++v)
    for (int c = 0; c < 3; ++c) {
      const float x = static_cast<float>(mesh.positions[v][c] * 0.001);
      pos[3 * v + c] = x;
      lo[c] = std::min<double>(lo[c], x);
      hi[c] = std::max<double>(hi[c], x);
    }
  const int pos_acc = add_accessor(m, add_view(m, pos.data(), pos.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
                                   TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, nv);
  m.accessors[pos_acc].minValues = lo;
  m.accessors[pos_acc].maxValues = hi;

  int nrm_acc = -1, uv_acc = -1;
  if (!mesh.normals.empty()) {
    std::vector<float> nrm(3 * nv);
    for (size_t v = 0; v < nv; ++v) {
      Vec3 n = mesh.normals[v];
      const float len = n.norm();
      n = (std::isfinite(len) && len > 1e-12f) ? Vec3(n / len) : Vec3(Vec3::UnitZ());  // glTF wants unit normals
      for (int c = 0; c < 3; ++c) nrm[3 * v + c] = n[c];
    }
    nrm_acc = add_accessor(m, add_view(m, nrm.data(), nrm.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
                           TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, nv);
  }
  if (!mesh.uvs.empty()) {
    std::vector<float> uv(2 * nv);
    for (size_t v = 0; v < nv; ++v) {
      if (!mesh.uvs[v].allFinite()) return Error{"cannot write glTF: uv of vertex " + std::to_string(v) + " is not finite, expected finite uvs"};
      uv[2 * v] = mesh.uvs[v].x();
      uv[2 * v + 1] = mesh.uvs[v].y();
    }
    uv_acc = add_accessor(m, add_view(m, uv.data(), uv.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
                          TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, nv);
  }

  // One primitive per part that has triangles, in part order.
  const size_t np = std::max<size_t>(mesh.parts.size(), 1);
  std::vector<std::vector<uint32_t>> indices(np);
  for (size_t f = 0; f < mesh.triangle_count(); ++f)
    for (uint32_t v : mesh.triangles[f]) indices[mesh.part_of(f)].push_back(v);
  tinygltf::Mesh gm;
  gm.name = "palpebra";
  for (size_t p = 0; p < np; ++p) {
    if (indices[p].empty()) continue;
    tinygltf::Material mat;
    const Part part = p < mesh.parts.size() ? mesh.parts[p] : Part{"default", PartKind::other};
    mat.name = part.name;
    mat.doubleSided = false;
    tinygltf::Value::Object extras;
    extras["palpebra_part_kind"] = tinygltf::Value(std::string(part_kind_name(part.kind)));
    mat.extras = tinygltf::Value(std::move(extras));
    m.materials.push_back(mat);

    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.material = static_cast<int>(m.materials.size() - 1);
    prim.attributes["POSITION"] = pos_acc;
    if (nrm_acc >= 0) prim.attributes["NORMAL"] = nrm_acc;
    if (uv_acc >= 0) prim.attributes["TEXCOORD_0"] = uv_acc;
    prim.indices = add_accessor(m, add_view(m, indices[p].data(), indices[p].size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                                TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, indices[p].size());
    gm.primitives.push_back(prim);
  }
  while (m.buffers[0].data.size() % 4) m.buffers[0].data.push_back(0);
  m.meshes.push_back(gm);
  tinygltf::Node node;
  node.mesh = 0;
  node.name = "palpebra";
  m.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes.push_back(0);
  m.scenes.push_back(scene);
  m.defaultScene = 0;

  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  bool ok = false;
  try {
    ok = writer.WriteGltfSceneToStream(&m, out, /*prettyPrint=*/container == GltfContainer::json,
                                       /*writeBinary=*/container == GltfContainer::binary);
  } catch (const std::exception& e) {
    return Error{std::string("cannot write glTF: ") + e.what()};
  }
  if (!ok || !out) return Error{"cannot write glTF: tinygltf failed to serialise the model"};
  return out.str();
}

Result<void> save_gltf(const Mesh& mesh, const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  auto bytes = encode_gltf(mesh, ext == ".glb" ? GltfContainer::binary : GltfContainer::json);
  if (!bytes) return Error{path.string() + ": " + bytes.error().message};
  return write_bytes_atomically(path, *bytes);
}

}  // namespace palpebra::io
