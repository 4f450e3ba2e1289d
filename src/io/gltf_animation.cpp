// Animated glTF export: eyes as rotating nodes, lids as sparse morph targets.
#include "palpebra/io/gltf_animation.hpp"

#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <sstream>

#include "gltf_buffer.hpp"
#include "part_material.hpp"
#include "palpebra/io/atomic_file.hpp"

namespace palpebra::io {

namespace {

constexpr double kMetresPerMm = 0.001;
constexpr int kArrayBuffer = TINYGLTF_TARGET_ARRAY_BUFFER, kElementArrayBuffer = TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER;

// The model's single binary buffer, through the shared builder.
struct BufferBuilder {
  tinygltf::Model& model;
  int view(const void* data, size_t bytes, int target = 0) { return gltf_buffer::add_view(model, data, bytes, target); }
  int accessor(int view, int component, int type, size_t count, std::vector<double> min = {},
               std::vector<double> max = {}) {
    return gltf_buffer::add_accessor(model, view, component, type, count, std::move(min), std::move(max));
  }
};

void bounds(const std::vector<float>& xyz, std::vector<double>& mn, std::vector<double>& mx) {
  mn.assign(3, std::numeric_limits<double>::infinity());
  mx.assign(3, -std::numeric_limits<double>::infinity());
  for (size_t i = 0; i < xyz.size(); ++i) {
    mn[i % 3] = std::min(mn[i % 3], double(xyz[i]));
    mx[i % 3] = std::max(mx[i % 3], double(xyz[i]));
  }
  if (xyz.empty()) mn = mx = {0, 0, 0};
}

int material_for(tinygltf::Model& model, const Part& part) {
  tinygltf::Material m;
  m.name = part.name;
  detail::set_part_colour(m, part.kind);
  model.materials.push_back(m);
  return int(model.materials.size() - 1);
}

// One glTF mesh from a vertex subset of `mesh`: shared vertex accessors, one
// primitive (index accessor) per part. Positions are relative to `origin` (mm).
struct SubMesh {
  std::vector<uint32_t> vertices;               // local -> mesh vertex
  std::vector<std::vector<uint32_t>> indices;   // per part, local indices
};

int add_mesh(BufferBuilder& bb, const Mesh& mesh, const SubMesh& sub, const Vec3& origin, const std::string& name,
             const std::vector<int>& materials, std::vector<int>* primitives_out = nullptr) {
  tinygltf::Model& model = bb.model;
  const size_t n = sub.vertices.size();
  std::vector<float> pos(n * 3), nrm, uv;
  for (size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) pos[i * 3 + c] = float((mesh.positions[sub.vertices[i]][c] - origin[c]) * kMetresPerMm);
  std::vector<double> mn, mx;
  bounds(pos, mn, mx);
  const int pos_acc = bb.accessor(bb.view(pos.data(), pos.size() * 4, kArrayBuffer), TINYGLTF_COMPONENT_TYPE_FLOAT,
                                  TINYGLTF_TYPE_VEC3, n, mn, mx);
  int nrm_acc = -1, uv_acc = -1;
  if (mesh.normals.size() == mesh.positions.size()) {
    nrm.resize(n * 3);
    for (size_t i = 0; i < n; ++i) {
      Vec3 v = mesh.normals[sub.vertices[i]];
      v = v.norm() > 0 ? Vec3(v.normalized()) : Vec3(Vec3::UnitZ());
      for (int c = 0; c < 3; ++c) nrm[i * 3 + c] = v[c];
    }
    nrm_acc = bb.accessor(bb.view(nrm.data(), nrm.size() * 4, kArrayBuffer), TINYGLTF_COMPONENT_TYPE_FLOAT,
                          TINYGLTF_TYPE_VEC3, n);
  }
  if (mesh.uvs.size() == mesh.positions.size()) {
    uv.resize(n * 2);
    for (size_t i = 0; i < n; ++i) {
      uv[i * 2] = mesh.uvs[sub.vertices[i]].x();
      uv[i * 2 + 1] = 1.0f - mesh.uvs[sub.vertices[i]].y();  // glTF's v points down
    }
    uv_acc = bb.accessor(bb.view(uv.data(), uv.size() * 4, kArrayBuffer), TINYGLTF_COMPONENT_TYPE_FLOAT,
                         TINYGLTF_TYPE_VEC2, n);
  }
  tinygltf::Mesh m;
  m.name = name;
  for (size_t p = 0; p < sub.indices.size(); ++p) {
    if (sub.indices[p].empty()) continue;
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    prim.attributes["POSITION"] = pos_acc;
    if (nrm_acc >= 0) prim.attributes["NORMAL"] = nrm_acc;
    if (uv_acc >= 0) prim.attributes["TEXCOORD_0"] = uv_acc;
    const auto& idx = sub.indices[p];
    const auto [lo, hi] = std::minmax_element(idx.begin(), idx.end());
    prim.indices = bb.accessor(bb.view(idx.data(), idx.size() * 4, kElementArrayBuffer),
                               TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, idx.size(), {double(*lo)},
                               {double(*hi)});
    prim.material = materials[p];
    m.primitives.push_back(prim);
  }
  model.meshes.push_back(m);
  if (primitives_out) primitives_out->push_back(int(model.meshes.size() - 1));
  return int(model.meshes.size() - 1);
}

// A clip's frame counts agree; the error says what does not.
Result<void> check_clip(const std::filesystem::path& path, const AnimationClip& clip) {
  const size_t frames = clip.eye_rotations.size();
  if (frames == 0) return Error{path.string() + ": the animation has no frames"};
  if (!(clip.fps > 0)) return Error{path.string() + ": the frame rate must be positive"};
  if (clip.weights.size() != frames) return Error{path.string() + ": weights and eye rotations differ in frame count"};
  if (!clip.pupil_mm.empty() && clip.pupil_mm.size() != frames)
    return Error{path.string() + ": pupil diameters and eye rotations differ in frame count"};
  const size_t K = clip.basis.deltas.size();
  for (const auto& w : clip.weights)
    if (w.size() != K) return Error{path.string() + ": a frame's weight count differs from the number of targets"};
  return {};
}

// The mesh split into three sub-meshes: 0 head, 1 left eye, 2 right eye, and
// each mesh vertex's local index in each (-1 where it is not used).
struct SplitMesh {
  std::array<SubMesh, 3> subs;
  std::vector<std::array<int32_t, 3>> local_of;
};

SplitMesh split_head_and_eyes(const Head& head) {
  const Mesh& mesh = head.mesh;
  // Which sub-mesh each vertex belongs to.
  std::vector<int> owner(mesh.positions.size(), 0);
  for (int e = 0; e < 2; ++e)
    for (uint32_t v : head.rig.eyes[e].eyeball.vertices) owner[v] = 1 + e;
  const size_t parts = std::max<size_t>(1, mesh.parts.size());
  SplitMesh split;
  std::array<SubMesh, 3>& subs = split.subs;
  std::vector<int> tri_owner(mesh.triangles.size());
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const Triangle& t = mesh.triangles[f];
    tri_owner[f] = (owner[t[0]] == owner[t[1]] && owner[t[1]] == owner[t[2]]) ? owner[t[0]] : 0;
  }
  // Local vertex numbering per sub-mesh, in mesh order (deterministic).
  std::vector<char> used(mesh.positions.size() * 3, 0);
  for (size_t f = 0; f < mesh.triangles.size(); ++f)
    for (uint32_t v : mesh.triangles[f]) used[v * 3 + size_t(tri_owner[f])] = 1;
  std::vector<std::array<int32_t, 3>>& local_of = split.local_of;
  local_of.assign(mesh.positions.size(), {-1, -1, -1});
  for (uint32_t v = 0; v < mesh.positions.size(); ++v)
    for (int s = 0; s < 3; ++s)
      if (used[v * 3 + size_t(s)]) {
        local_of[v][size_t(s)] = int32_t(subs[size_t(s)].vertices.size());
        subs[size_t(s)].vertices.push_back(v);
      }
  for (auto& s : subs) s.indices.assign(parts, {});
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const int s = tri_owner[f];
    for (uint32_t v : mesh.triangles[f]) subs[size_t(s)].indices[mesh.part_of(f)].push_back(uint32_t(local_of[v][size_t(s)]));
  }
  return split;
}

// An empty model with its one buffer and a material per part of `mesh`.
std::vector<int> start_model(tinygltf::Model& model, const Mesh& mesh) {
  model.asset.version = "2.0";
  model.asset.generator = "palpebra 0.1.0";
  model.buffers.resize(1);
  const size_t parts = std::max<size_t>(1, mesh.parts.size());
  std::vector<int> materials;
  for (size_t p = 0; p < parts; ++p)
    materials.push_back(material_for(model, p < mesh.parts.size() ? mesh.parts[p] : Part{"default", PartKind::other}));
  return materials;
}

// The clip's morph basis as sparse POSITION targets of the head mesh (glTF
// metres), with their names in the mesh's extras.
void add_morph_targets(BufferBuilder& bb, int head_mesh, const AnimationClip& clip, const SplitMesh& split) {
  tinygltf::Model& model = bb.model;
  const size_t K = clip.basis.deltas.size();
  tinygltf::Mesh& hm = model.meshes[size_t(head_mesh)];
  std::vector<uint32_t> idx;
  std::vector<size_t> basis_slot;
  for (size_t i = 0; i < clip.basis.vertices.size(); ++i) {
    const int32_t l = split.local_of[clip.basis.vertices[i]][0];
    if (l >= 0) {
      idx.push_back(uint32_t(l));
      basis_slot.push_back(i);
    }
  }
  // Sparse indices must increase strictly.
  std::vector<size_t> order(idx.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return idx[a] < idx[b]; });
  std::vector<uint32_t> sorted_idx(idx.size());
  for (size_t i = 0; i < order.size(); ++i) sorted_idx[i] = idx[order[i]];
  const int idx_view = sorted_idx.empty() ? -1 : bb.view(sorted_idx.data(), sorted_idx.size() * 4);
  tinygltf::Value::Array names;
  std::vector<std::map<std::string, int>> targets;
  for (size_t k = 0; k < K; ++k) {
    std::vector<float> vals(sorted_idx.size() * 3);
    for (size_t i = 0; i < order.size(); ++i)
      for (int c = 0; c < 3; ++c) vals[i * 3 + size_t(c)] = float(clip.basis.deltas[k][basis_slot[order[i]]][c] * kMetresPerMm);
    std::vector<double> mn, mx;
    bounds(vals, mn, mx);
    for (int c = 0; c < 3; ++c) {  // the unlisted vertices are 0
      mn[size_t(c)] = std::min(mn[size_t(c)], 0.0);
      mx[size_t(c)] = std::max(mx[size_t(c)], 0.0);
    }
    tinygltf::Accessor a;
    a.bufferView = -1;
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.type = TINYGLTF_TYPE_VEC3;
    a.count = split.subs[0].vertices.size();
    a.minValues = mn;
    a.maxValues = mx;
    if (!sorted_idx.empty()) {
      a.sparse.isSparse = true;
      a.sparse.count = int(sorted_idx.size());
      a.sparse.indices.bufferView = idx_view;
      a.sparse.indices.byteOffset = 0;
      a.sparse.indices.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
      a.sparse.values.bufferView = bb.view(vals.data(), vals.size() * 4);
      a.sparse.values.byteOffset = 0;
    }
    model.accessors.push_back(a);
    targets.push_back({{"POSITION", int(model.accessors.size() - 1)}});
    names.emplace_back(clip.basis.names[k]);
  }
  for (auto& prim : hm.primitives) prim.targets = targets;
  if (K > 0) {
    hm.weights.assign(K, 0.0);
    tinygltf::Value::Object extras;
    extras["targetNames"] = tinygltf::Value(names);
    hm.extras = tinygltf::Value(extras);
  }
}

// The animated nodes: each eye's and each pupil's (-1 where there is none).
struct SceneNodes {
  std::array<int, 2> eye{-1, -1}, pupil{-1, -1};
};

// The pupils: a node per eye at the pupil (on the optical axis, at the corneal
// apex less the anterior chamber's ~3 mm), a child of the eye's node so that it
// turns with the eye; its scale is the diameter over kPupilReferenceMm.
std::array<int, 2> add_pupil_nodes(tinygltf::Model& model, const Head& head, const std::array<int, 2>& eye_node) {
  std::array<int, 2> pupil_node{-1, -1};
  for (int e = 0; e < 2; ++e) {
    if (eye_node[size_t(e)] < 0) continue;
    const Eyeball& b = head.rig.eyes[size_t(e)].eyeball;
    const Vec3 at = b.optical_axis.normalized() * std::max(b.apex_distance_mm() - 3.0f, 0.5f * b.radius_mm);
    tinygltf::Node n;
    n.name = e == 0 ? "pupil_left" : "pupil_right";
    n.translation = {at.x() * kMetresPerMm, at.y() * kMetresPerMm, at.z() * kMetresPerMm};
    n.extras = tinygltf::Value(tinygltf::Value::Object{{"pupil_reference_mm", tinygltf::Value(double(kPupilReferenceMm))}});
    model.nodes.push_back(n);
    pupil_node[size_t(e)] = int(model.nodes.size() - 1);
    model.nodes[size_t(eye_node[size_t(e)])].children.push_back(pupil_node[size_t(e)]);
  }
  return pupil_node;
}

// The scene: a root (node 0) holding the head (node 1) and the eyes at their
// centres, with the pupils' nodes when the clip carries pupil diameters.
SceneNodes add_scene(tinygltf::Model& model, const Head& head, int head_mesh, const std::array<int, 2>& eye_mesh,
                     const AnimationClip& clip) {
  tinygltf::Node root, head_node;
  root.name = "palpebra";
  head_node.name = "head";
  head_node.mesh = head_mesh;
  model.nodes.push_back(root);
  model.nodes.push_back(head_node);
  model.nodes[0].children.push_back(1);
  std::array<int, 2> eye_node{-1, -1};
  for (int e = 0; e < 2; ++e) {
    if (eye_mesh[size_t(e)] < 0) continue;
    tinygltf::Node n;
    n.name = e == 0 ? "eye_left" : "eye_right";
    n.mesh = eye_mesh[size_t(e)];
    const Vec3& c = head.rig.eyes[size_t(e)].eyeball.centre;
    n.translation = {c.x() * kMetresPerMm, c.y() * kMetresPerMm, c.z() * kMetresPerMm};
    model.nodes.push_back(n);
    eye_node[size_t(e)] = int(model.nodes.size() - 1);
    model.nodes[0].children.push_back(eye_node[size_t(e)]);
  }
  SceneNodes nodes;
  nodes.eye = eye_node;
  if (!clip.pupil_mm.empty()) nodes.pupil = add_pupil_nodes(model, head, eye_node);
  tinygltf::Scene scene;
  scene.name = "palpebra";
  scene.nodes.push_back(0);
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  return nodes;
}

// One channel of the animation: `output` sampled at the frame times `input`.
void add_channel(tinygltf::Animation& anim, int input, int output, int node, const char* path) {
  tinygltf::AnimationSampler s;
  s.input = input;
  s.output = output;
  s.interpolation = "LINEAR";
  anim.samplers.push_back(s);
  tinygltf::AnimationChannel ch;
  ch.sampler = int(anim.samplers.size() - 1);
  ch.target_node = node;
  ch.target_path = path;
  anim.channels.push_back(ch);
}

// The animation: each eye node's rotation, each pupil node's scale and the
// head's morph weights per frame.
void add_animation(BufferBuilder& bb, const AnimationClip& clip, const SceneNodes& nodes) {
  const std::array<int, 2>& eye_node = nodes.eye;
  const size_t frames = clip.eye_rotations.size();
  const size_t K = clip.basis.deltas.size();
  std::vector<float> times(frames);
  for (size_t f = 0; f < frames; ++f) times[f] = float(double(f) / clip.fps);
  tinygltf::Animation anim;
  anim.name = "palpebra";
  const int t_acc = bb.accessor(bb.view(times.data(), times.size() * 4), TINYGLTF_COMPONENT_TYPE_FLOAT,
                                TINYGLTF_TYPE_SCALAR, frames, {double(times.front())}, {double(times.back())});
  for (int e = 0; e < 2; ++e) {
    if (eye_node[size_t(e)] < 0) continue;
    std::vector<float> q(frames * 4);
    for (size_t f = 0; f < frames; ++f) {
      Quat r = clip.eye_rotations[f][size_t(e)].normalized();
      q[f * 4] = r.x();
      q[f * 4 + 1] = r.y();
      q[f * 4 + 2] = r.z();
      q[f * 4 + 3] = r.w();
    }
    add_channel(anim, t_acc,
                bb.accessor(bb.view(q.data(), q.size() * 4), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC4, frames),
                eye_node[size_t(e)], "rotation");
  }
  for (int e = 0; e < 2; ++e) {
    if (nodes.pupil[size_t(e)] < 0) continue;
    std::vector<float> sc(frames * 3);
    for (size_t f = 0; f < frames; ++f)
      for (int k = 0; k < 3; ++k) sc[f * 3 + size_t(k)] = clip.pupil_mm[f][size_t(e)] / kPupilReferenceMm;
    add_channel(anim, t_acc,
                bb.accessor(bb.view(sc.data(), sc.size() * 4), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, frames),
                nodes.pupil[size_t(e)], "scale");
  }
  if (K > 0) {
    std::vector<float> w(frames * K);
    for (size_t f = 0; f < frames; ++f)
      for (size_t k = 0; k < K; ++k) w[f * K + k] = clip.weights[f][k];
    add_channel(anim, t_acc,
                bb.accessor(bb.view(w.data(), w.size() * 4), TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_SCALAR,
                            frames * K),
                1, "weights");
  }
  bb.model.animations.push_back(anim);
}

}  // namespace

Result<void> write_animated_glb(const std::filesystem::path& path, const Head& head, const AnimationClip& clip) {
  if (Result<void> ok = check_clip(path, clip); !ok) return ok;
  const SplitMesh split = split_head_and_eyes(head);
  tinygltf::Model model;
  const std::vector<int> materials = start_model(model, head.mesh);
  BufferBuilder bb{model};
  const int head_mesh = add_mesh(bb, head.mesh, split.subs[0], Vec3::Zero(), "head", materials);
  add_morph_targets(bb, head_mesh, clip, split);
  std::array<int, 2> eye_mesh{-1, -1};
  for (int e = 0; e < 2; ++e)
    if (!split.subs[size_t(1 + e)].vertices.empty())
      eye_mesh[size_t(e)] = add_mesh(bb, head.mesh, split.subs[size_t(1 + e)], head.rig.eyes[size_t(e)].eyeball.centre,
                                     e == 0 ? "eye_left" : "eye_right", materials);
  add_animation(bb, clip, add_scene(model, head, head_mesh, eye_mesh, clip));
  tinygltf::TinyGLTF writer;
  std::ostringstream out;
  if (!writer.WriteGltfSceneToStream(&model, out, false, true))
    return Error{path.string() + ": the glTF writer failed"};
  return write_bytes_atomically(path, out.str());
}

namespace {

// Reads a float accessor (no sparse) into a flat vector, with bounds checks.
Result<std::vector<float>> read_floats(const tinygltf::Model& m, int index, int components, const std::string& what) {
  if (index < 0 || size_t(index) >= m.accessors.size()) return Error{what + ": accessor index out of range"};
  const tinygltf::Accessor& a = m.accessors[size_t(index)];
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) return Error{what + ": expected float components"};
  if (a.bufferView < 0 || size_t(a.bufferView) >= m.bufferViews.size()) return Error{what + ": missing bufferView"};
  const tinygltf::BufferView& v = m.bufferViews[size_t(a.bufferView)];
  if (v.buffer < 0 || size_t(v.buffer) >= m.buffers.size()) return Error{what + ": missing buffer"};
  const auto& data = m.buffers[size_t(v.buffer)].data;
  const size_t stride = v.byteStride ? v.byteStride : size_t(components) * 4;
  const size_t start = v.byteOffset + a.byteOffset;
  if (a.count > 0 && (start + (a.count - 1) * stride + size_t(components) * 4 > data.size() ||
                      a.byteOffset + (a.count - 1) * stride + size_t(components) * 4 > v.byteLength))
    return Error{what + ": the accessor runs past the end of its buffer"};
  std::vector<float> out(a.count * size_t(components));
  for (size_t i = 0; i < a.count; ++i) std::memcpy(&out[i * size_t(components)], &data[start + i * stride], size_t(components) * 4);
  return out;
}

}  // namespace

Result<LoadedAnimation> read_animated_gltf(const std::filesystem::path& path) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  const std::string ext = path.extension().string();
  const bool ok = (ext == ".glb" || ext == ".GLB") ? loader.LoadBinaryFromFile(&model, &err, &warn, path.string())
                                                   : loader.LoadASCIIFromFile(&model, &err, &warn, path.string());
  if (!ok) return Error{path.string() + ": cannot read glTF: " + (err.empty() ? "unknown error" : err)};
  if (model.animations.empty()) return Error{path.string() + ": animations: expected one animation, found none"};
  const tinygltf::Animation& anim = model.animations[0];
  LoadedAnimation out;
  for (size_t c = 0; c < anim.channels.size(); ++c) {
    const auto& ch = anim.channels[c];
    const std::string where = path.string() + ": animations[0].channels[" + std::to_string(c) + "]";
    if (ch.sampler < 0 || size_t(ch.sampler) >= anim.samplers.size()) return Error{where + ".sampler: out of range"};
    if (ch.target_node < 0 || size_t(ch.target_node) >= model.nodes.size()) return Error{where + ".target.node: out of range"};
    const auto& s = anim.samplers[size_t(ch.sampler)];
    Result<std::vector<float>> times = read_floats(model, s.input, 1, where + " input");
    if (!times) return times.error();
    if (times->size() > out.times_s.size()) out.times_s.assign(times->begin(), times->end());
    out.frame_count = std::max(out.frame_count, times->size());
    if (!times->empty()) out.duration_s = std::max(out.duration_s, double(times->back()));
    const std::string& node = model.nodes[size_t(ch.target_node)].name;
    if (ch.target_path == "rotation" && (node == "eye_left" || node == "eye_right")) {
      Result<std::vector<float>> q = read_floats(model, s.output, 4, where + " output");
      if (!q) return q.error();
      auto& dst = out.eye_rotations[node == "eye_left" ? 0 : 1];
      for (size_t i = 0; i + 3 < q->size(); i += 4) dst.emplace_back((*q)[i + 3], (*q)[i], (*q)[i + 1], (*q)[i + 2]);
    } else if (ch.target_path == "scale" && (node == "pupil_left" || node == "pupil_right")) {
      Result<std::vector<float>> v = read_floats(model, s.output, 3, where + " output");
      if (!v) return v.error();
      auto& dst = out.pupil_mm[node == "pupil_left" ? 0 : 1];
      for (size_t i = 0; i + 2 < v->size(); i += 3) dst.push_back((*v)[i] * kPupilReferenceMm);
    } else if (ch.target_path == "weights") {
      Result<std::vector<float>> w = read_floats(model, s.output, 1, where + " output");
      if (!w) return w.error();
      const size_t n = times->size();
      if (n == 0 || w->size() % n) return Error{where + " output: weight count is not a multiple of the keyframes"};
      const size_t k = w->size() / n;
      for (size_t f = 0; f < n; ++f) out.weights.emplace_back(w->begin() + long(f * k), w->begin() + long((f + 1) * k));
    }
  }
  for (const auto& m : model.meshes)
    if (m.extras.Has("targetNames")) {
      const auto& names = m.extras.Get("targetNames");
      for (size_t i = 0; i < names.ArrayLen(); ++i) out.target_names.push_back(names.Get(int(i)).Get<std::string>());
    }
  return out;
}

}  // namespace palpebra::io
