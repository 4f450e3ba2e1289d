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
#include <map>
#include <sstream>

#include "palpebra/io/atomic_file.hpp"
#include "palpebra/io/gltf.hpp"
#include "gltf_buffer.hpp"

namespace palpebra::io {

namespace {

using gltf_buffer::add_accessor;
using gltf_buffer::add_view;

}  // namespace

Result<std::string> encode_gltf(const Mesh& mesh, GltfContainer container, const GltfWriteOptions& options) {
  if (const Result<void> ok = validate_mesh(mesh); !ok)
    return Error{"cannot write glTF: invalid mesh: " + ok.error().message + ", expected a valid mesh"};
  if (mesh.triangles.empty()) return Error{"cannot write glTF: the mesh has no triangles, expected at least one"};
  const size_t nv = mesh.vertex_count();
  if (nv > std::numeric_limits<uint32_t>::max()) return Error{"cannot write glTF: too many vertices, expected < 2^32"};
  for (const MorphTarget& t : options.targets) {
    const std::string where = "cannot write glTF: morph target '" + t.name + "'";
    if (t.vertices.size() != t.deltas.size())
      return Error{where + ": " + std::to_string(t.vertices.size()) + " vertices and " + std::to_string(t.deltas.size()) +
                   " deltas, expected one delta per vertex"};
    for (size_t i = 0; i < t.vertices.size(); ++i) {
      if (t.vertices[i] >= nv)
        return Error{where + ": vertex " + std::to_string(t.vertices[i]) + " is out of range, expected < " + std::to_string(nv)};
      if (i > 0 && t.vertices[i] <= t.vertices[i - 1])
        return Error{where + ": vertex " + std::to_string(t.vertices[i]) + " after " + std::to_string(t.vertices[i - 1]) +
                     ", expected strictly increasing vertices"};
      if (!t.deltas[i].allFinite()) return Error{where + ": a delta is not finite, expected finite deltas"};
    }
  }
  // Millimetre floats under a 0.001 node scale, or metres.
  const double unit = options.millimetre_node ? 1.0 : 0.001;
  const bool short_indices = options.compact_indices && nv <= std::numeric_limits<uint16_t>::max();
  const int index_type = short_indices ? TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT : TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  // Indices as 4- or 2-byte integers.
  const auto index_bytes = [&](const std::vector<uint32_t>& idx) {
    std::vector<unsigned char> b(idx.size() * (short_indices ? 2 : 4));
    for (size_t i = 0; i < idx.size(); ++i) {
      if (short_indices) {
        const uint16_t h = static_cast<uint16_t>(idx[i]);
        std::memcpy(b.data() + 2 * i, &h, 2);
      } else {
        std::memcpy(b.data() + 4 * i, &idx[i], 4);
      }
    }
    return b;
  };

  tinygltf::Model m;
  m.asset.version = "2.0";
  m.asset.generator = "palpebra";
  m.buffers.emplace_back();

  // Positions in metres, with the min/max the spec requires.
  std::vector<float> pos(3 * nv);
  std::vector<double> lo(3, std::numeric_limits<double>::infinity()), hi(3, -std::numeric_limits<double>::infinity());
  for (size_t v = 0; v < nv; ++v)
    for (int c = 0; c < 3; ++c) {
      const float x = static_cast<float>(mesh.positions[v][c] * unit);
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
  gm.name = options.name;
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
    const std::vector<unsigned char> ib = index_bytes(indices[p]);
    prim.indices = add_accessor(m, add_view(m, ib.data(), ib.size(), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER), index_type,
                                TINYGLTF_TYPE_SCALAR, indices[p].size());
    gm.primitives.push_back(prim);
  }
  // Morph targets: one sparse POSITION accessor each (zeros but for its vertices),
  // shared by every primitive; min/max over all its elements, as the spec wants.
  if (!options.targets.empty()) {
    std::vector<std::map<std::string, int>> targets;
    tinygltf::Value::Array names;
    for (const MorphTarget& t : options.targets) {
      tinygltf::Accessor a;
      a.bufferView = -1;
      a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
      a.type = TINYGLTF_TYPE_VEC3;
      a.count = nv;
      a.minValues.assign(3, 0.0);
      a.maxValues.assign(3, 0.0);
      std::vector<float> vals(3 * t.deltas.size());
      for (size_t i = 0; i < t.deltas.size(); ++i)
        for (int c = 0; c < 3; ++c) {
          const float x = static_cast<float>(t.deltas[i][c] * unit);
          vals[3 * i + size_t(c)] = x;
          a.minValues[size_t(c)] = std::min<double>(a.minValues[size_t(c)], x);
          a.maxValues[size_t(c)] = std::max<double>(a.maxValues[size_t(c)], x);
        }
      if (!t.vertices.empty()) {
        const std::vector<unsigned char> ib = index_bytes(t.vertices);
        a.sparse.isSparse = true;
        a.sparse.count = static_cast<int>(t.vertices.size());
        a.sparse.indices.bufferView = add_view(m, ib.data(), ib.size());
        a.sparse.indices.byteOffset = 0;
        a.sparse.indices.componentType = index_type;
        a.sparse.values.bufferView = add_view(m, vals.data(), vals.size() * 4);
        a.sparse.values.byteOffset = 0;
      }
      m.accessors.push_back(a);
      targets.push_back({{"POSITION", static_cast<int>(m.accessors.size() - 1)}});
      names.emplace_back(t.name);
    }
    for (auto& prim : gm.primitives) prim.targets = targets;
    gm.weights.assign(options.targets.size(), 0.0);
    tinygltf::Value::Object extras;
    extras["targetNames"] = tinygltf::Value(names);
    gm.extras = tinygltf::Value(std::move(extras));
  }
  while (m.buffers[0].data.size() % 4) m.buffers[0].data.push_back(0);
  m.meshes.push_back(gm);
  tinygltf::Node node;
  node.mesh = 0;
  node.name = options.name;
  if (options.millimetre_node) node.scale = {0.001, 0.001, 0.001};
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
