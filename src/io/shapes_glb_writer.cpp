// The eye shape set as a .glb: the head with sparse ARKit-named morph targets,
// the eyeballs as separate nodes (palpebra/io/shapes_glb.hpp).
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>

#include "gltf_buffer.hpp"
#include "part_material.hpp"
#include "palpebra/io/atomic_file.hpp"
#include "palpebra/io/shapes_glb.hpp"

namespace palpebra::io {

namespace {

constexpr double kMetresPerMm = 0.001;

// A glTF vertex: one mesh vertex with one uv (a vertex on a UV seam has several).
struct SplitVertex {
  uint32_t vertex;
  Vec2 uv;
};

// One glTF mesh's vertices and, per part, its triangles' local indices.
struct SubMesh {
  std::vector<SplitVertex> vertices;
  std::vector<std::vector<uint32_t>> indices;       // per part
  std::vector<std::vector<uint32_t>> copies_of;     // per mesh vertex: its local copies (sorted)
};

std::vector<double> zeros3() { return {0.0, 0.0, 0.0}; }

int add_sub_mesh(tinygltf::Model& model, const Mesh& mesh, const SubMesh& sub, const Vec3& origin, const std::string& name,
                 const std::vector<int>& materials, bool flip_v) {
  const size_t n = sub.vertices.size();
  std::vector<float> pos(3 * n), nrm, uv;
  std::vector<double> lo(3, std::numeric_limits<double>::infinity()), hi(3, -std::numeric_limits<double>::infinity());
  for (size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      const float x = float((mesh.positions[sub.vertices[i].vertex][c] - origin[c]) * kMetresPerMm);
      pos[3 * i + size_t(c)] = x;
      lo[size_t(c)] = std::min<double>(lo[size_t(c)], x);
      hi[size_t(c)] = std::max<double>(hi[size_t(c)], x);
    }
  tinygltf::Primitive base;
  base.mode = TINYGLTF_MODE_TRIANGLES;
  base.attributes["POSITION"] = gltf_buffer::add_accessor(
      model, gltf_buffer::add_view(model, pos.data(), pos.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
      TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n, lo, hi);
  if (mesh.normals.size() == mesh.positions.size()) {
    nrm.resize(3 * n);
    for (size_t i = 0; i < n; ++i) {
      const Vec3 v = mesh.normals[sub.vertices[i].vertex];
      const float len = v.norm();
      const Vec3 u = std::isfinite(len) && len > 1e-12f ? Vec3(v / len) : Vec3(Vec3::UnitZ());
      for (int c = 0; c < 3; ++c) nrm[3 * i + size_t(c)] = u[c];
    }
    base.attributes["NORMAL"] = gltf_buffer::add_accessor(
        model, gltf_buffer::add_view(model, nrm.data(), nrm.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
        TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, n);
  }
  if (mesh.uvs.size() == mesh.positions.size() || !mesh.corner_uvs.empty()) {
    uv.resize(2 * n);
    for (size_t i = 0; i < n; ++i) {
      uv[2 * i] = sub.vertices[i].uv.x();
      uv[2 * i + 1] = flip_v ? 1.0f - sub.vertices[i].uv.y() : sub.vertices[i].uv.y();
    }
    base.attributes["TEXCOORD_0"] = gltf_buffer::add_accessor(
        model, gltf_buffer::add_view(model, uv.data(), uv.size() * 4, TINYGLTF_TARGET_ARRAY_BUFFER),
        TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC2, n);
  }
  tinygltf::Mesh m;
  m.name = name;
  for (size_t p = 0; p < sub.indices.size(); ++p) {
    const std::vector<uint32_t>& idx = sub.indices[p];
    if (idx.empty()) continue;
    tinygltf::Primitive prim = base;
    const auto [mn, mx] = std::minmax_element(idx.begin(), idx.end());
    prim.indices = gltf_buffer::add_accessor(
        model, gltf_buffer::add_view(model, idx.data(), idx.size() * 4, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
        TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, idx.size(), {double(*mn)}, {double(*mx)});
    prim.material = materials[p];
    m.primitives.push_back(prim);
  }
  model.meshes.push_back(m);
  return int(model.meshes.size() - 1);
}

tinygltf::Value number(double x) { return tinygltf::Value(x); }

tinygltf::Value info_extras(const EyeShapeSet& set, const ShapesFileInfo& info) {
  tinygltf::Value::Object o;
  o["generator"] = tinygltf::Value(std::string("palpebra shapes"));
  o["version"] = tinygltf::Value(info.version);
  o["method"] = tinygltf::Value(info.method);
  o["calibration"] = tinygltf::Value(info.calibration);
  o["set"] = tinygltf::Value(std::string(shape_set_kind_name(set.kind)));
  tinygltf::Value::Object angles;
  angles["eyeLookUp"] = number(set.angles.up_deg);
  angles["eyeLookDown"] = number(set.angles.down_deg);
  angles["eyeLookIn"] = number(set.angles.in_deg);
  angles["eyeLookOut"] = number(set.angles.out_deg);
  o["look_angles_deg"] = tinygltf::Value(angles);
  o["units"] = tinygltf::Value(std::string("metres; head frame +Y up, the face looks along +Z, +X is the head's left"));
  o["eyes_at_rest"] = tinygltf::Value(true);
  tinygltf::Value::Array targets;
  for (const EyeShape& s : set.shapes) {
    tinygltf::Value::Object t;
    t["name"] = tinygltf::Value(s.definition.name);
    t["side"] = tinygltf::Value(std::string(s.definition.side ? side_name(*s.definition.side) : "both"));
    if (s.definition.angle_deg > 0) t["angle_deg"] = number(s.definition.angle_deg);
    if (!s.definition.drivers.empty()) {
      // A corrective (shapes/correctives.hpp): what drives its weight.
      tinygltf::Value::Array drivers;
      for (const std::string& d : s.definition.drivers) drivers.emplace_back(d);
      t["drivers"] = tinygltf::Value(drivers);
      t["weight"] = tinygltf::Value(std::string(s.definition.kind == ShapeDefinition::Kind::in_between
                                                    ? "max(0, 1 - |2 w - 1|) of its driver's weight w"
                                                    : "the product of its drivers' weights"));
    }
    t["vertices"] = number(double(s.vertices.size()));
    targets.emplace_back(std::move(t));
  }
  o["targets"] = tinygltf::Value(targets);
  return tinygltf::Value(o);
}

}  // namespace

Result<std::string> encode_shapes_glb(const Head& head, const EyeShapeSet& set, const ShapesFileInfo& info) {
  const Mesh& mesh = head.mesh;
  if (Result<void> valid = validate_mesh(mesh); !valid)
    return Error{"cannot write the shapes: invalid mesh: " + valid.error().message + ", expected a valid mesh"};
  if (mesh.triangles.empty()) return Error{"cannot write the shapes: the mesh has no triangles, expected at least one"};
  const size_t nv = mesh.vertex_count();
  for (const EyeShape& s : set.shapes) {
    if (s.vertices.size() != s.deltas.size())
      return Error{"cannot write the shapes: " + s.definition.name + ": expected one delta per vertex"};
    for (size_t i = 0; i < s.vertices.size(); ++i)
      if (s.vertices[i] >= nv || (i > 0 && s.vertices[i] <= s.vertices[i - 1]) || !s.deltas[i].allFinite())
        return Error{"cannot write the shapes: " + s.definition.name + ": vertex " + std::to_string(s.vertices[i]) +
                     ", expected strictly increasing vertices < " + std::to_string(nv) + " with finite deltas"};
  }

  // Which glTF mesh each triangle goes to: 0 head, 1 left eye, 2 right eye
  // (a triangle all of whose corners turn with that eye).
  std::vector<int> owner(nv, 0);
  for (int e = 0; e < 2; ++e)
    for (uint32_t v : head.rig.eyes[size_t(e)].eyeball.vertices)
      if (v < nv) owner[v] = 1 + e;
  const size_t parts = std::max<size_t>(1, mesh.parts.size());
  std::array<SubMesh, 3> subs;
  std::array<std::map<std::pair<uint32_t, std::pair<float, float>>, uint32_t>, 3> local;
  for (SubMesh& s : subs) {
    s.indices.assign(parts, {});
    s.copies_of.assign(nv, {});
  }
  for (size_t f = 0; f < mesh.triangle_count(); ++f) {
    const Triangle& t = mesh.triangles[f];
    const int o = (owner[t[0]] == owner[t[1]] && owner[t[1]] == owner[t[2]]) ? owner[t[0]] : 0;
    SubMesh& sub = subs[size_t(o)];
    for (int c = 0; c < 3; ++c) {
      const Vec2 uv = corner_uv(mesh, f, c);
      const auto key = std::pair{t[size_t(c)], std::pair{uv.x(), uv.y()}};
      auto [it, added] = local[size_t(o)].emplace(key, uint32_t(sub.vertices.size()));
      if (added) {
        sub.vertices.push_back({t[size_t(c)], uv});
        sub.copies_of[t[size_t(c)]].push_back(it->second);
      }
      sub.indices[mesh.part_of(f)].push_back(it->second);
    }
  }

  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "palpebra " + info.version;
  model.buffers.resize(1);
  std::vector<int> materials;
  for (size_t p = 0; p < parts; ++p) {
    const Part part = p < mesh.parts.size() ? mesh.parts[p] : Part{"default", PartKind::other};
    tinygltf::Material m;
    m.name = part.name;
    detail::set_part_colour(m, part.kind);
    tinygltf::Value::Object extras;
    extras["palpebra_part_kind"] = tinygltf::Value(std::string(part_kind_name(part.kind)));
    m.extras = tinygltf::Value(std::move(extras));
    model.materials.push_back(m);
    materials.push_back(int(model.materials.size() - 1));
  }
  // Only materials a primitive uses (the validator warns of unused ones).
  const int head_mesh = add_sub_mesh(model, mesh, subs[0], Vec3::Zero(), "head", materials, info.flip_v);

  // The targets, one sparse POSITION accessor each, on every head primitive.
  {
    tinygltf::Mesh& hm = model.meshes[size_t(head_mesh)];
    std::vector<std::map<std::string, int>> targets;
    tinygltf::Value::Array names;
    for (const EyeShape& s : set.shapes) {
      std::vector<std::pair<uint32_t, Vec3>> entries;
      for (size_t i = 0; i < s.vertices.size(); ++i)
        for (uint32_t l : subs[0].copies_of[s.vertices[i]]) entries.emplace_back(l, s.deltas[i]);
      std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      tinygltf::Accessor a;
      a.bufferView = -1;
      a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
      a.type = TINYGLTF_TYPE_VEC3;
      a.count = subs[0].vertices.size();
      a.minValues = zeros3();  // the vertices not listed are 0
      a.maxValues = zeros3();
      if (!entries.empty()) {
        std::vector<uint32_t> idx(entries.size());
        std::vector<float> vals(3 * entries.size());
        for (size_t i = 0; i < entries.size(); ++i) {
          idx[i] = entries[i].first;
          for (int c = 0; c < 3; ++c) {
            const float x = float(entries[i].second[c] * kMetresPerMm);
            vals[3 * i + size_t(c)] = x;
            a.minValues[size_t(c)] = std::min<double>(a.minValues[size_t(c)], x);
            a.maxValues[size_t(c)] = std::max<double>(a.maxValues[size_t(c)], x);
          }
        }
        a.sparse.isSparse = true;
        a.sparse.count = int(entries.size());
        a.sparse.indices.bufferView = gltf_buffer::add_view(model, idx.data(), idx.size() * 4);
        a.sparse.indices.byteOffset = 0;
        a.sparse.indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
        a.sparse.values.bufferView = gltf_buffer::add_view(model, vals.data(), vals.size() * 4);
        a.sparse.values.byteOffset = 0;
      }
      model.accessors.push_back(a);
      targets.push_back({{"POSITION", int(model.accessors.size() - 1)}});
      names.emplace_back(s.definition.name);
    }
    for (auto& prim : hm.primitives) prim.targets = targets;
    tinygltf::Value::Object extras;
    if (!targets.empty()) {
      hm.weights.assign(targets.size(), 0.0);
      extras["targetNames"] = tinygltf::Value(names);
    }
    extras["palpebra"] = info_extras(set, info);
    hm.extras = tinygltf::Value(std::move(extras));
  }
  std::array<int, 2> eye_mesh{-1, -1};
  for (int e = 0; e < 2; ++e)
    if (!subs[size_t(1 + e)].vertices.empty())
      eye_mesh[size_t(e)] = add_sub_mesh(model, mesh, subs[size_t(1 + e)], head.rig.eyes[size_t(e)].eyeball.centre,
                                         e == 0 ? "eye_left" : "eye_right", materials, info.flip_v);
  // Drop the materials no primitive uses, renumbering the rest.
  {
    std::vector<int> used(model.materials.size(), 0);
    for (const auto& m : model.meshes)
      for (const auto& p : m.primitives) used[size_t(p.material)] = 1;
    std::vector<int> renumber(model.materials.size(), -1);
    std::vector<tinygltf::Material> kept;
    for (size_t i = 0; i < model.materials.size(); ++i)
      if (used[i]) {
        renumber[i] = int(kept.size());
        kept.push_back(model.materials[i]);
      }
    model.materials = std::move(kept);
    for (auto& m : model.meshes)
      for (auto& p : m.primitives) p.material = renumber[size_t(p.material)];
  }
  // The input's own materials and textures, by name.
  {
    std::map<std::string, int> image_of;  // encoded bytes -> texture index (each image once)
    const auto texture = [&](const EncodedImage& img) {
      auto it = image_of.find(img.bytes);
      if (it != image_of.end()) return it->second;
      tinygltf::Image gi;
      gi.mimeType = img.mime_type;
      gi.bufferView = gltf_buffer::add_view(model, img.bytes.data(), img.bytes.size());
      model.images.push_back(gi);
      tinygltf::Texture t;
      t.source = int(model.images.size() - 1);
      model.textures.push_back(t);
      const int index = int(model.textures.size() - 1);
      image_of.emplace(img.bytes, index);
      return index;
    };
    for (tinygltf::Material& m : model.materials) {
      const auto src = std::find_if(info.materials.begin(), info.materials.end(),
                                    [&](const SourceMaterial& s) { return s.name == m.name; });
      if (src == info.materials.end()) continue;
      m.pbrMetallicRoughness.baseColorFactor.assign(src->base_color.begin(), src->base_color.end());
      m.pbrMetallicRoughness.metallicFactor = src->metallic;
      m.pbrMetallicRoughness.roughnessFactor = src->roughness;
      m.alphaMode = src->alpha_mode;
      if (src->alpha_mode == "MASK") m.alphaCutoff = src->alpha_cutoff;
      m.doubleSided = src->double_sided;
      if (src->base_color_texture) m.pbrMetallicRoughness.baseColorTexture.index = texture(*src->base_color_texture);
      if (src->normal_texture) m.normalTexture.index = texture(*src->normal_texture);
    }
  }

  tinygltf::Node root, head_node;
  root.name = "palpebra";
  head_node.name = "head";
  head_node.mesh = head_mesh;
  model.nodes.push_back(root);
  model.nodes.push_back(head_node);
  model.nodes[0].children.push_back(1);
  for (int e = 0; e < 2; ++e) {
    if (eye_mesh[size_t(e)] < 0) continue;
    const Eyeball& eye = head.rig.eyes[size_t(e)].eyeball;
    tinygltf::Node n;
    n.name = e == 0 ? "eye_left" : "eye_right";
    n.mesh = eye_mesh[size_t(e)];
    n.translation = {eye.centre.x() * kMetresPerMm, eye.centre.y() * kMetresPerMm, eye.centre.z() * kMetresPerMm};
    tinygltf::Value::Object extras;
    tinygltf::Value::Array dir{number(eye.primary_direction.x()), number(eye.primary_direction.y()),
                               number(eye.primary_direction.z())};
    extras["primary_direction"] = tinygltf::Value(dir);
    n.extras = tinygltf::Value(std::move(extras));
    model.nodes.push_back(n);
    model.nodes[0].children.push_back(int(model.nodes.size() - 1));
  }
  tinygltf::Scene scene;
  scene.name = "palpebra";
  scene.nodes.push_back(0);
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  while (model.buffers[0].data.size() % 4) model.buffers[0].data.push_back(0);

  std::ostringstream out;
  tinygltf::TinyGLTF writer;
  bool ok = false;
  try {
    ok = writer.WriteGltfSceneToStream(&model, out, false, true);
  } catch (const std::exception& e) {
    return Error{std::string("cannot write the shapes: ") + e.what()};
  }
  if (!ok || !out) return Error{"cannot write the shapes: tinygltf failed to serialise the model"};
  return out.str();
}

Result<void> write_shapes_glb(const std::filesystem::path& path, const Head& head, const EyeShapeSet& set,
                              const ShapesFileInfo& info) {
  Result<std::string> bytes = encode_shapes_glb(head, set, info);
  if (!bytes) return Error{path.string() + ": " + bytes.error().message};
  return write_bytes_atomically(path, *bytes);
}

}  // namespace palpebra::io
