// The shape set as .glb (palpebra/io/shapes_glb.hpp), read back by palpebra's
// own glTF reader: ARKit names in order, sparse targets, the eyes as separate
// nodes, the extras, and vertices split at UV seams with the targets following.
#include <gtest/gtest.h>

#include <map>
#include <tiny_gltf.h>

#include "palpebra/builtin_head/builtin_head.hpp"
#include "palpebra/io/gltf.hpp"
#include "palpebra/io/shapes_glb.hpp"

namespace palpebra::io {
namespace {

const Head& head() {
  static const Head h = make_builtin_head();
  return h;
}

const EyeShapeSet& eyes_set() {
  static const EyelidEngine e = *EyelidEngine::create(head(), LidMethod::palpebra);
  static const EyeShapeSet s = *make_eye_shape_set(e, ShapeSetKind::eyes, LookAngles{});
  return s;
}

tinygltf::Model parse(const std::string& bytes) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  EXPECT_TRUE(loader.LoadBinaryFromMemory(&m, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                          unsigned(bytes.size())))
      << err;
  return m;
}

// Contract: a node per eyeball ("eye_left" at the left eye's centre, metres),
// the head's targets named as the set in its order, stored sparse (fewer
// entries than vertices), the extras naming angles, method, calibration, version.
TEST(ShapesGlb, LayoutNamesSparseTargetsAndExtras) {
  ShapesFileInfo info;
  info.method = "palpebra";
  info.calibration = "thesis";
  Result<std::string> bytes = encode_shapes_glb(head(), eyes_set(), info);
  ASSERT_TRUE(bytes) << bytes.error().message;
  const tinygltf::Model m = parse(*bytes);
  std::map<std::string, const tinygltf::Node*> nodes;
  for (const auto& n : m.nodes) nodes[n.name] = &n;
  ASSERT_TRUE(nodes.count("head") && nodes.count("eye_left") && nodes.count("eye_right"));
  const Vec3 c = head().rig.eyes[0].eyeball.centre;
  ASSERT_EQ(nodes["eye_left"]->translation.size(), 3u);
  EXPECT_NEAR(nodes["eye_left"]->translation[0], c.x() * 0.001, 1e-9);
  EXPECT_GT(nodes["eye_left"]->translation[0], 0.0);  // +X is the head's left
  const tinygltf::Mesh& hm = m.meshes[size_t(nodes["head"]->mesh)];
  const auto& names = hm.extras.Get("targetNames");
  ASSERT_EQ(names.ArrayLen(), eyes_set().shapes.size());
  for (size_t k = 0; k < eyes_set().shapes.size(); ++k)
    EXPECT_EQ(names.Get(int(k)).Get<std::string>(), eyes_set().shapes[k].definition.name);
  for (const auto& prim : hm.primitives) {
    ASSERT_EQ(prim.targets.size(), eyes_set().shapes.size());
    const tinygltf::Accessor& a = m.accessors[size_t(prim.targets[0].at("POSITION"))];
    EXPECT_TRUE(a.sparse.isSparse);
    EXPECT_LT(size_t(a.sparse.count), a.count / 4);
  }
  const auto& p = hm.extras.Get("palpebra");
  EXPECT_EQ(p.Get("method").Get<std::string>(), "palpebra");
  EXPECT_EQ(p.Get("calibration").Get<std::string>(), "thesis");
  EXPECT_EQ(p.Get("version").Get<std::string>(), "0.1.0");
  EXPECT_DOUBLE_EQ(p.Get("look_angles_deg").Get("eyeLookDown").GetNumberAsDouble(), 30.0);
  // The eye meshes carry no targets (the eyes turn by their nodes).
  EXPECT_TRUE(m.meshes[size_t(nodes["eye_left"]->mesh)].primitives[0].targets.empty());
}

// Read back by palpebra's reader (node transforms applied, mm): every target
// moves each read-back vertex by the delta of the source vertex at its rest
// position, the eyeballs' vertices by nothing; with a UV seam added (every
// other triangle's corners shifted in uv) the vertices split (more glTF
// vertices than mesh vertices) and each copy carries its vertex's delta.
TEST(ShapesGlb, TargetsFollowTheSeamSplit) {
  Head seamed = head();
  Mesh& mesh = seamed.mesh;
  mesh.corner_uvs.resize(3 * mesh.triangle_count());
  for (size_t f = 0; f < mesh.triangle_count(); ++f)
    for (int c = 0; c < 3; ++c)
      mesh.corner_uvs[3 * f + size_t(c)] = mesh.uvs[mesh.triangles[f][size_t(c)]] + (f % 2 ? Vec2(0.25f, 0) : Vec2(0, 0));
  for (const Head* h : {&head(), static_cast<const Head*>(&seamed)}) {
    Result<std::string> bytes = encode_shapes_glb(*h, eyes_set(), ShapesFileInfo{});
    ASSERT_TRUE(bytes) << bytes.error().message;
    Result<MeshWithTargets> back = parse_gltf_with_targets(*bytes, "shapes.glb", ".");
    ASSERT_TRUE(back) << back.error().message;
    if (h == &seamed) {
      EXPECT_GT(back->mesh.vertex_count(), mesh.vertex_count());
    } else {
      EXPECT_EQ(back->mesh.vertex_count(), mesh.vertex_count());
    }
    // Source vertex by rest position (the built-in head has no coincident vertices... of different deltas).
    std::map<std::array<float, 3>, uint32_t> source;
    for (uint32_t v = 0; v < h->mesh.vertex_count(); ++v)
      source[{h->mesh.positions[v].x(), h->mesh.positions[v].y(), h->mesh.positions[v].z()}] = v;
    ASSERT_EQ(back->targets.size(), eyes_set().shapes.size());
    for (size_t k = 0; k < back->targets.size(); ++k) {
      const EyeShape& s = eyes_set().shapes[k];
      EXPECT_EQ(back->targets[k].name, s.definition.name);
      std::map<uint32_t, Vec3> delta;
      for (size_t i = 0; i < s.vertices.size(); ++i) delta[s.vertices[i]] = s.deltas[i];
      std::map<uint32_t, Vec3> read;
      for (size_t i = 0; i < back->targets[k].vertices.size(); ++i) read[back->targets[k].vertices[i]] = back->targets[k].deltas[i];
      size_t checked = 0;
      for (uint32_t v = 0; v < back->mesh.vertex_count(); ++v) {
        const Vec3 p = back->mesh.positions[v];
        // The nearest source vertex (float metres -> mm rounding).
        auto it = source.lower_bound({p.x() - 1e-3f, -1e9f, -1e9f});
        uint32_t best = UINT32_MAX;
        float bd = 1e-2f;
        for (; it != source.end() && it->first[0] <= p.x() + 1e-3f; ++it) {
          const float d = (h->mesh.positions[it->second] - p).norm();
          if (d < bd) bd = d, best = it->second;
        }
        ASSERT_NE(best, UINT32_MAX) << "read-back vertex " << v << " has no source vertex";
        const Vec3 want = delta.count(best) ? delta[best] : Vec3::Zero();
        const Vec3 got = read.count(v) ? read[v] : Vec3::Zero();
        EXPECT_LT((want - got).norm(), 1e-4f) << s.definition.name << " vertex " << v;
        ++checked;
      }
      EXPECT_EQ(checked, back->mesh.vertex_count());
      if (h == &seamed) break;  // one target is enough for the split copies
    }
  }
}

}  // namespace
}  // namespace palpebra::io
