// glTF 2.0 reader and writer: the contract of palpebra/io/gltf.hpp (round trips
// through .gltf and .glb keep geometry, welding and parts; node transforms; every
// accessor checked, errors naming the JSON field; uris kept inside the folder; the
// writer's output passes the Khronos validator; morph targets and sparse accessors
// (glTF 2.0 sections 3.7.2.2 and 3.6.2.3) written and read back).
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <nlohmann/json.hpp>
#include <random>

#include "io_test_support.hpp"
#include "palpebra/io/gltf.hpp"
#include "palpebra/io/mesh_file.hpp"

namespace palpebra {
namespace {

using nlohmann::json;
using test::TempDir;

std::string base64(const std::string& bytes) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    uint32_t n = (uint8_t(bytes[i]) << 16) | (uint8_t(bytes[i + 1]) << 8) | uint8_t(bytes[i + 2]);
    out += {t[n >> 18], t[(n >> 12) & 63], t[(n >> 6) & 63], t[n & 63]};
  }
  if (i + 1 == bytes.size()) {
    uint32_t n = uint8_t(bytes[i]) << 16;
    out += {t[n >> 18], t[(n >> 12) & 63], '=', '='};
  } else if (i + 2 == bytes.size()) {
    uint32_t n = (uint8_t(bytes[i]) << 16) | (uint8_t(bytes[i + 1]) << 8);
    out += {t[n >> 18], t[(n >> 12) & 63], t[(n >> 6) & 63], '='};
  }
  return out;
}

template <class T>
void append(std::string& buf, std::initializer_list<T> values) {
  for (T v : values) buf.append(reinterpret_cast<const char*>(&v), sizeof v);
}

// A hand-made glTF: one triangle (metres), indexed, in node 0 of scene 0.
//   accessor 0 POSITION (3 x VEC3 float, bytes 0..36), accessor 1 indices (3 x uint16, bytes 36..42)
struct Handmade {
  json doc;
  std::string bin;
  Handmade() {
    append<float>(bin, {0.01f, 0.02f, 0.03f, 0.04f, 0.02f, 0.03f, 0.01f, 0.05f, 0.03f});
    append<uint16_t>(bin, {0, 1, 2});
    bin.append(2, '\0');
    doc = json::parse(R"({
      "asset": {"version": "2.0"},
      "scene": 0,
      "scenes": [{"nodes": [0]}],
      "nodes": [{"mesh": 0}],
      "meshes": [{"name": "tri", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
      "accessors": [
        {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0.01, 0.02, 0.03], "max": [0.04, 0.05, 0.03]},
        {"bufferView": 1, "componentType": 5123, "count": 3, "type": "SCALAR"}],
      "bufferViews": [
        {"buffer": 0, "byteOffset": 0, "byteLength": 36},
        {"buffer": 0, "byteOffset": 36, "byteLength": 6}],
      "buffers": [{"byteLength": 44}]
    })");
  }
  std::string text() const {
    json d = doc;
    if (!d["buffers"][0].contains("uri")) d["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64(bin);
    return d.dump();
  }
  Result<Mesh> parse(const io::MeshLoadOptions& o = {}) const { return io::parse_gltf(text(), "hand.gltf", ".", o); }
};

void set_float(std::string& bin, size_t at, float v) { std::memcpy(bin.data() + at, &v, 4); }

TEST(GltfRoundTrip, GltfAndGlbKeepGeometryWeldingAndPartsWithKinds) {
  const Mesh m = test::make_parts_mesh();
  TempDir dir("gltf_round_trip");
  for (const char* name : {"parts.gltf", "parts.glb", "PARTS.GLB"}) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(io::save_mesh(m, dir / name).ok());
    auto back = io::load_mesh(dir / name);
    ASSERT_TRUE(back.ok()) << back.error().message;
    // The writer shares one vertex block between the primitives, so the reader
    // keeps the mesh welded with the same vertex numbering.
    ASSERT_EQ(back->vertex_count(), m.vertex_count());
    EXPECT_EQ(back->triangles, m.triangles);
    for (size_t v = 0; v < m.vertex_count(); ++v) {
      EXPECT_LE((back->positions[v] - m.positions[v]).norm(), 1e-5f) << "vertex " << v;
      EXPECT_EQ(back->uvs[v], m.uvs[v]);
      EXPECT_LE((back->normals[v] - m.normals[v]).norm(), 1e-6f);
    }
    test::expect_same_geometry_per_part(m, *back, 1e-5f);
    EXPECT_EQ(back->parts[back->find_part("Widget part")].kind, PartKind::lashes);  // from extras, not the name
  }
  EXPECT_EQ(dir.files(), (std::set<std::string>{"PARTS.GLB", "parts.glb", "parts.gltf"}));
}

TEST(GltfWriter, FileIsInMetresAndGlbHasTheMagic) {
  const Mesh m = test::make_parts_mesh();
  auto glb = io::encode_gltf(m, io::GltfContainer::binary);
  ASSERT_TRUE(glb.ok());
  EXPECT_EQ(glb->substr(0, 4), "glTF");
  auto text = io::encode_gltf(m, io::GltfContainer::json);
  ASSERT_TRUE(text.ok());
  json doc = json::parse(*text);
  // POSITION min/max are in metres: the mesh spans about -10 .. 52 mm in x.. y.
  const auto& pos = doc["accessors"][doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"].get<int>()];
  EXPECT_NEAR(pos["max"][1].get<double>(), 0.059, 1e-6);
  EXPECT_EQ(doc["materials"].size(), 4u);
  EXPECT_EQ(doc["materials"][1]["extras"]["palpebra_part_kind"], "sclera");
  // Read as millimetres on request: 1000 times the default.
  auto as_m = io::parse_gltf(*text, "x.gltf", ".", {});
  auto as_mm = io::parse_gltf(*text, "x.gltf", ".", {io::Units::mm});
  ASSERT_TRUE(as_m.ok() && as_mm.ok());
  EXPECT_NEAR(as_mm->positions[3].x() * 1000, as_m->positions[3].x(), 1e-3);
}

// Two sparse morph targets on the parts mesh: "lift" moves vertices 1, 4 and 9,
// "push" vertex 0 only.
std::vector<io::MorphTarget> two_targets() {
  return {{"lift", {1, 4, 9}, {Vec3(0, 1.5f, 0), Vec3(0.25f, 2, 0), Vec3(0, 0, -3)}}, {"push", {0}, {Vec3(0, 0, 0.75f)}}};
}

// Writing targets and reading them back keeps their names, vertices and deltas
// (mm), in metres and under the millimetre node, in .gltf and .glb; with compact
// indices and the millimetre node the positions are the mesh's own floats.
TEST(GltfRoundTrip, MorphTargetsComeBackWithTheirNamesVerticesAndDeltas) {
  const Mesh m = test::make_parts_mesh();
  for (bool mm_node : {false, true})
    for (auto container : {io::GltfContainer::json, io::GltfContainer::binary}) {
      SCOPED_TRACE(std::string(mm_node ? "mm node, " : "metres, ") + (container == io::GltfContainer::json ? "json" : "glb"));
      io::GltfWriteOptions o;
      o.targets = two_targets();
      o.compact_indices = mm_node;
      o.millimetre_node = mm_node;
      auto bytes = io::encode_gltf(m, container, o);
      ASSERT_TRUE(bytes.ok()) << bytes.error().message;
      auto back = io::parse_gltf_with_targets(*bytes, "t.gltf", ".");
      ASSERT_TRUE(back.ok()) << back.error().message;
      ASSERT_EQ(back->mesh.vertex_count(), m.vertex_count());
      EXPECT_EQ(back->mesh.triangles, m.triangles);
      if (mm_node) EXPECT_EQ(back->mesh.positions, m.positions);
      ASSERT_EQ(back->targets.size(), 2u);
      const std::vector<io::MorphTarget> wanted = two_targets();
      for (size_t k = 0; k < 2; ++k) {
        const io::MorphTarget& want = wanted[k];
        EXPECT_EQ(back->targets[k].name, want.name);
        EXPECT_EQ(back->targets[k].vertices, want.vertices);
        for (size_t i = 0; i < want.deltas.size(); ++i)
          EXPECT_LE((back->targets[k].deltas[i] - want.deltas[i]).norm(), 1e-6f);
      }
      if (container == io::GltfContainer::json) {
        const json doc = json::parse(*bytes);
        const auto& acc = doc["accessors"][doc["meshes"][0]["primitives"][0]["targets"][0]["POSITION"].get<int>()];
        EXPECT_EQ(acc["sparse"]["count"], 3);
        EXPECT_EQ(acc["sparse"]["indices"]["componentType"], mm_node ? 5123 : 5125);
        EXPECT_EQ(doc["meshes"][0]["extras"]["targetNames"], json::array({"lift", "push"}));
      }
    }
}

// A target with vertices out of order, out of range or without a delta each is refused.
TEST(GltfWriter, BadTargetsAreRefusedNamingTheTarget) {
  const Mesh m = test::make_parts_mesh();
  io::GltfWriteOptions o;
  o.targets = {{"bad", {4, 2}, {Vec3::Zero(), Vec3::Zero()}}};
  auto unsorted = io::encode_gltf(m, io::GltfContainer::json, o);
  ASSERT_FALSE(unsorted.ok());
  EXPECT_NE(unsorted.error().message.find("morph target 'bad': vertex 2 after 4, expected strictly increasing"),
            std::string::npos) << unsorted.error().message;
  o.targets = {{"far", {100000}, {Vec3::Zero()}}};
  auto far = io::encode_gltf(m, io::GltfContainer::json, o);
  ASSERT_FALSE(far.ok());
  EXPECT_NE(far.error().message.find("vertex 100000 is out of range"), std::string::npos) << far.error().message;
  o.targets = {{"short", {1, 2}, {Vec3::Zero()}}};
  EXPECT_FALSE(io::encode_gltf(m, io::GltfContainer::json, o).ok());
}

// A sparse POSITION accessor (glTF 2.0 section 3.6.2.3): the base elements with
// the listed ones replaced.
TEST(GltfReader, SparsePositionsReplaceTheListedElements) {
  Handmade h;
  const size_t idx_at = h.bin.size();
  append<uint8_t>(h.bin, {2, 0, 0, 0});  // one index (uint8), padded
  const size_t val_at = h.bin.size();
  append<float>(h.bin, {0.5f, 0.25f, 0.125f});
  h.doc["buffers"][0]["byteLength"] = h.bin.size();
  h.doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", idx_at}, {"byteLength", 1}});
  h.doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", val_at}, {"byteLength", 12}});
  h.doc["accessors"][0]["sparse"] = {{"count", 1},
                                     {"indices", {{"bufferView", 2}, {"componentType", 5121}}},
                                     {"values", {{"bufferView", 3}}}};
  h.doc["accessors"][0].erase("min");
  h.doc["accessors"][0].erase("max");
  auto m = h.parse();
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_NEAR(m->positions[0].x(), 10, 1e-4);  // untouched
  EXPECT_NEAR(m->positions[2].x(), 500, 1e-4);
  EXPECT_NEAR(m->positions[2].z(), 125, 1e-4);
}

// Primitives sharing one vertex block must carry the same targets: otherwise the
// welded mesh would have two different deltas for one vertex.
TEST(GltfReader, PrimitivesSharingVerticesWithDifferentTargetsAreRefused) {
  const Mesh m = test::make_parts_mesh();
  io::GltfWriteOptions o;
  o.targets = two_targets();
  auto bytes = io::encode_gltf(m, io::GltfContainer::json, o);
  ASSERT_TRUE(bytes.ok());
  json doc = json::parse(*bytes);
  doc["meshes"][0]["primitives"][1]["targets"].erase(1);
  auto r = io::parse_gltf_with_targets(doc.dump(), "t.gltf", ".");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("t.gltf: meshes[0].primitives[1].targets: mesh 'palpebra', its morph targets differ "
                                   "from those of primitives[0]"),
            std::string::npos)
      << r.error().message;
}

TEST(GltfReader, HandmadeTriangleIsReadInMillimetres) {
  Handmade h;
  auto m = h.parse();
  ASSERT_TRUE(m.ok()) << m.error().message;
  ASSERT_EQ(m->vertex_count(), 3u);
  EXPECT_NEAR(m->positions[1].x(), 40.0f, 1e-4f);
  EXPECT_NEAR(m->positions[2].y(), 50.0f, 1e-4f);
  ASSERT_EQ(m->parts.size(), 1u);
  EXPECT_EQ(m->parts[0].name, "tri");  // no material: the mesh name
  EXPECT_NEAR(m->normals[0].z(), 1.0f, 1e-6f);  // recomputed: no NORMAL in the file
}

TEST(GltfReader, ByteOrderMarkBeforeTheJsonIsTolerated) {
  Handmade h;
  auto m = io::parse_gltf("\xEF\xBB\xBF" + h.text(), "bom.gltf", ".");
  EXPECT_TRUE(m.ok()) << m.error().message;
}

TEST(GltfReader, NodeTransformsApplyThroughTheHierarchy) {
  // Parent: translate x by 1 m and scale 2; child: rotate 90 degrees about +Z.
  Handmade h;
  h.doc["nodes"] = json::parse(R"([
    {"translation": [1, 0, 0], "scale": [2, 2, 2], "children": [1]},
    {"rotation": [0, 0, 0.70710678, 0.70710678], "mesh": 0}])");
  auto m = h.parse();
  ASSERT_TRUE(m.ok()) << m.error().message;
  // Vertex 1 at (0.04, 0.02, 0.03) m -> rotated (-0.02, 0.04, 0.03) -> x2 -> + (1, 0, 0).
  EXPECT_NEAR(m->positions[1].x(), 1000 - 40, 1e-3);
  EXPECT_NEAR(m->positions[1].y(), 80, 1e-3);
  EXPECT_NEAR(m->positions[1].z(), 60, 1e-3);
  // A column-major matrix does the same as TRS.
  Handmade g;
  g.doc["nodes"][0]["matrix"] = json::array({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0.5, 0, 0, 1});
  auto t = g.parse();
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_NEAR(t->positions[0].x(), 510, 1e-3);
}

TEST(GltfReader, PrimitivesWithTheirOwnVerticesAreNotWelded) {
  Handmade h;
  h.doc["meshes"][0]["primitives"].push_back(h.doc["meshes"][0]["primitives"][0]);
  h.doc["meshes"][0]["primitives"][1]["attributes"]["POSITION"] = 2;  // same data, another accessor
  h.doc["accessors"].push_back(h.doc["accessors"][0]);
  auto m = h.parse();
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->vertex_count(), 6u);
  EXPECT_EQ(m->triangles[1], (Triangle{3, 4, 5}));
}

TEST(GltfReader, TwoNodesInstancingOneMeshGetTheirOwnVertices) {
  Handmade h;
  h.doc["nodes"] = json::parse(R"([{"mesh": 0}, {"mesh": 0, "translation": [0, 1, 0]}])");
  h.doc["scenes"][0]["nodes"] = json::array({0, 1});
  auto m = h.parse();
  ASSERT_TRUE(m.ok()) << m.error().message;
  ASSERT_EQ(m->vertex_count(), 6u);
  EXPECT_NEAR(m->positions[3].y() - m->positions[0].y(), 1000.0f, 1e-3f);
}

TEST(GltfReader, NonIndexedPrimitiveWithNormalsAndNormalisedShortUvs) {
  Handmade h;
  // Append NORMAL (3 x VEC3 float) and TEXCOORD_0 (3 x VEC2 normalized uint16).
  const size_t normal_at = h.bin.size();
  append<float>(h.bin, {0, 0, 2, 0, 0, 2, 0, 0, 2});
  const size_t uv_at = h.bin.size();
  append<uint16_t>(h.bin, {0, 0, 65535, 0, 0, 32768});
  h.doc["buffers"][0]["byteLength"] = h.bin.size();
  h.doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", normal_at}, {"byteLength", 36}});
  h.doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", uv_at}, {"byteLength", 12}});
  h.doc["accessors"].push_back({{"bufferView", 2}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}});
  h.doc["accessors"].push_back(
      {{"bufferView", 3}, {"componentType", 5123}, {"normalized", true}, {"count", 3}, {"type", "VEC2"}});
  auto& prim = h.doc["meshes"][0]["primitives"][0];
  prim.erase("indices");
  prim["attributes"]["NORMAL"] = 2;
  prim["attributes"]["TEXCOORD_0"] = 3;
  auto m = h.parse();
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->triangles[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(m->normals[1], Vec3(0, 0, 1));  // normalised
  EXPECT_EQ(m->uvs[1], Vec2(1, 0));
  EXPECT_NEAR(m->uvs[2].y(), 32768.0f / 65535.0f, 1e-7f);
  // A NORMAL accessor whose count differs from POSITION's is refused.
  h.doc["accessors"][2]["count"] = 2;
  auto bad = h.parse();
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("hand.gltf: meshes[0].primitives[0].attributes.NORMAL: accessor 2 has count 2, expected 3"),
            std::string::npos)
      << bad.error().message;
}

TEST(GltfReader, ExternalBufferInTheSameFolderIsRead) {
  TempDir dir("gltf_external");
  Handmade h;
  test::write_text(dir / "tri.bin", h.bin);
  h.doc["buffers"][0]["uri"] = "tri.bin";
  test::write_text(dir / "tri.gltf", h.text());
  auto m = io::load_mesh(dir / "tri.gltf");
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->vertex_count(), 3u);
}

struct BadGltf {
  const char* what;
  std::function<void(Handmade&)> mutate;
  const char* field;   // the JSON path the message must name
  const char* phrase;  // and what it must say
};

class GltfBadInput : public ::testing::TestWithParam<BadGltf> {};

TEST_P(GltfBadInput, ErrorNamesTheFileTheFieldAndWhatWasExpected) {
  const BadGltf& c = GetParam();
  Handmade h;
  c.mutate(h);
  auto m = h.parse();
  ASSERT_FALSE(m.ok()) << c.what << " loaded";
  const std::string& msg = m.error().message;
  EXPECT_EQ(msg.rfind(std::string("hand.gltf: ") + c.field, 0), 0u) << msg;
  EXPECT_NE(msg.find(c.phrase), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected"), std::string::npos) << msg;
}

const std::string kPos = "meshes[0].primitives[0].attributes.POSITION: ";
const std::string kIdx = "meshes[0].primitives[0].indices: ";

INSTANTIATE_TEST_SUITE_P(
    HostileDocuments, GltfBadInput,
    ::testing::Values(
        BadGltf{"count past the view", [](Handmade& h) { h.doc["accessors"][0]["count"] = 4; }, "meshes[0].primitives[0].attributes.POSITION: ",
                "accessor 0 reads 48 bytes"},
        BadGltf{"stride too small", [](Handmade& h) { h.doc["bufferViews"][0]["byteStride"] = 4; },
                "meshes[0].primitives[0].attributes.POSITION: ", "byteStride 4"},
        BadGltf{"offset past the view", [](Handmade& h) { h.doc["accessors"][0]["byteOffset"] = 40; },
                "meshes[0].primitives[0].attributes.POSITION: ", "byteOffset 40"},
        BadGltf{"index out of range", [](Handmade& h) { h.bin[38] = 7; }, "meshes[0].primitives[0].indices: ",
                "accessor 1 element 1 is vertex 7, expected < 3 (the POSITION count)"},
        BadGltf{"NaN position", [](Handmade& h) { set_float(h.bin, 16, std::nanf("")); },
                "meshes[0].primitives[0].attributes.POSITION: ", "accessor 0 element 1 component 1 is NaN"},
        BadGltf{"infinite position", [](Handmade& h) { set_float(h.bin, 0, INFINITY); },
                "meshes[0].primitives[0].attributes.POSITION: ", "accessor 0 element 0 component 0 is infinite"},
        BadGltf{"lines", [](Handmade& h) { h.doc["meshes"][0]["primitives"][0]["mode"] = 1; }, "meshes[0].primitives[0].mode: ",
                "mesh 'tri', mode 1 is not supported, expected 4 (TRIANGLES)"},
        BadGltf{"integer positions", [](Handmade& h) { h.doc["accessors"][0]["componentType"] = 5123; },
                "meshes[0].primitives[0].attributes.POSITION: ", "componentType 5123, expected 5126 (FLOAT)"},
        BadGltf{"VEC2 positions", [](Handmade& h) { h.doc["accessors"][0]["type"] = "VEC2"; },
                "meshes[0].primitives[0].attributes.POSITION: ", "type VEC2, expected VEC3"},
        BadGltf{"missing accessor", [](Handmade& h) { h.doc["meshes"][0]["primitives"][0]["indices"] = 9; },
                "meshes[0].primitives[0].indices: ", "accessor 9 does not exist, expected an index < 2"},
        BadGltf{"missing buffer view", [](Handmade& h) { h.doc["accessors"][0]["bufferView"] = 5; },
                "accessors[0].bufferView: ", "bufferView 5 does not exist"},
        BadGltf{"no POSITION", [](Handmade& h) { h.doc["meshes"][0]["primitives"][0]["attributes"] = json{{"NORMAL", 0}}; },
                "meshes[0].primitives[0].attributes: ", "no POSITION attribute"},
        BadGltf{"index count not a multiple of 3", [](Handmade& h) { h.doc["accessors"][1]["count"] = 2; },
                "meshes[0].primitives[0].indices: ", "2 vertices, expected a multiple of 3"},
        BadGltf{"node cycle", [](Handmade& h) { h.doc["nodes"][0]["children"] = json::array({0}); }, "nodes[0].children: ",
                "cycle"},
        BadGltf{"missing material", [](Handmade& h) { h.doc["meshes"][0]["primitives"][0]["material"] = 3; },
                "meshes[0].primitives[0].material: ", "material 3 does not exist, expected an index < 0"},
        BadGltf{"parent folder uri", [](Handmade& h) { h.doc["buffers"][0]["uri"] = "../secret.bin"; }, "buffers[0].uri: ",
                "goes up with '..', expected a relative path inside the file's folder"},
        BadGltf{"hidden parent folder uri", [](Handmade& h) { h.doc["buffers"][0]["uri"] = "sub/%2E%2E/%2e%2e/x.bin"; },
                "buffers[0].uri: ", "goes up with '..'"},
        BadGltf{"absolute uri", [](Handmade& h) { h.doc["buffers"][0]["uri"] = "/etc/passwd"; }, "buffers[0].uri: ",
                "is an absolute path"},
        BadGltf{"other scheme", [](Handmade& h) { h.doc["buffers"][0]["uri"] = "file:///etc/passwd"; }, "buffers[0].uri: ",
                "names another scheme"},
        BadGltf{"image outside", [](Handmade& h) { h.doc["images"] = json::parse(R"([{"uri": "../../x.png"}])"); },
                "images[0].uri: ", "goes up"}));

TEST(GltfReader, ContainerAndJsonErrorsNameTheFile) {
  const std::string dir = std::string(PALPEBRA_TEST_DATA_DIR) + "/gltf/";
  struct Case {
    const char* file;
    const char* phrase;
  } cases[] = {{"bad_magic.glb", "not a GLB file (bad magic), expected the 4 bytes 'glTF'"},
               {"truncated.glb", "truncated GLB header"},
               {"broken_json.gltf", "not valid JSON"},
               {"missing.gltf", "cannot open: No such file"}};
  for (const Case& c : cases) {
    auto m = io::load_mesh(dir + c.file);
    ASSERT_FALSE(m.ok()) << c.file;
    EXPECT_EQ(m.error().message.rfind(dir + c.file + ": ", 0), 0u) << m.error().message;
    EXPECT_NE(m.error().message.find(c.phrase), std::string::npos) << m.error().message;
  }
  // A GLB whose header promises more bytes than it has.
  auto glb = io::encode_gltf(test::make_parts_mesh(), io::GltfContainer::binary);
  ASSERT_TRUE(glb.ok());
  auto cut = io::parse_gltf(glb->substr(0, glb->size() - 10), "cut.glb", ".");
  ASSERT_FALSE(cut.ok());
  EXPECT_NE(cut.error().message.find("cut.glb: GLB header says"), std::string::npos) << cut.error().message;
  // JSON that is not glTF at all.
  auto not_gltf = io::parse_gltf("[1, 2, 3]", "array.gltf", ".");
  ASSERT_FALSE(not_gltf.ok());
  EXPECT_EQ(not_gltf.error().message.rfind("array.gltf: ", 0), 0u);
}

TEST(GltfReader, NeverCrashesOnRandomByteEditsOfAValidGlb) {
  auto glb = io::encode_gltf(test::make_parts_mesh(), io::GltfContainer::binary);
  ASSERT_TRUE(glb.ok());
  std::mt19937 rng(2024);
  for (int iter = 0; iter < 1500; ++iter) {
    std::string s = *glb;
    const int edits = 1 + static_cast<int>(rng() % 6);
    for (int e = 0; e < edits; ++e) {
      const size_t at = rng() % s.size();
      if (rng() % 5 == 0) s.resize(std::max<size_t>(at, 1));
      else s[at] = static_cast<char>(rng() % 256);
    }
    auto m = io::parse_gltf(s, "fuzz.glb", ".");
    if (m.ok()) EXPECT_EQ(error_message(validate_mesh(*m)), "") << "iteration " << iter;
    else EXPECT_EQ(m.error().message.rfind("fuzz.glb: ", 0), 0u) << m.error().message;
  }
}

TEST(GltfReader, NeverCrashesOnRandomFieldValues) {
  // Structure-aware fuzzing: every number-like field of the hand-made document set
  // to hostile values (negative, zero, huge, wrong type).
  const std::vector<std::vector<std::string>> fields = {
      {"scene"}, {"scenes", "0", "nodes", "0"}, {"nodes", "0", "mesh"}, {"nodes", "0", "children"},
      {"meshes", "0", "primitives", "0", "indices"}, {"meshes", "0", "primitives", "0", "mode"},
      {"meshes", "0", "primitives", "0", "material"}, {"meshes", "0", "primitives", "0", "attributes", "POSITION"},
      {"meshes", "0", "primitives", "0", "attributes", "NORMAL"}, {"meshes", "0", "primitives", "0", "attributes", "TEXCOORD_0"},
      {"accessors", "0", "count"}, {"accessors", "0", "byteOffset"}, {"accessors", "0", "componentType"},
      {"accessors", "0", "bufferView"}, {"accessors", "1", "count"}, {"accessors", "1", "componentType"},
      {"accessors", "1", "byteOffset"}, {"bufferViews", "0", "byteOffset"}, {"bufferViews", "0", "byteLength"},
      {"bufferViews", "0", "byteStride"}, {"bufferViews", "1", "buffer"}, {"bufferViews", "1", "byteLength"},
      {"buffers", "0", "byteLength"}};
  const std::vector<json> values = {-1, 0, 1, 2, 3, 7, 252, 65535, 4294967295.0, 1e19, -1e19, 0.5, "x", nullptr,
                                    json::array(), json::array({0, 0}), json::object()};
  std::mt19937 rng(7);
  for (int iter = 0; iter < 3000; ++iter) {
    Handmade h;
    const int edits = 1 + static_cast<int>(rng() % 3);
    for (int e = 0; e < edits; ++e) {
      json* at = &h.doc;
      for (const std::string& key : fields[rng() % fields.size()]) {
        if (at->is_array()) at = &(*at)[std::stoul(key)];
        else at = &(*at)[key];
      }
      *at = values[rng() % values.size()];
    }
    auto m = h.parse();
    if (m.ok()) EXPECT_EQ(error_message(validate_mesh(*m)), "") << "iteration " << iter << " " << h.doc.dump();
    else EXPECT_EQ(m.error().message.rfind("hand.gltf: ", 0), 0u) << m.error().message;
  }
}

TEST(GltfReader, ExponentialNodeGraphIsRefused) {
  // Each node lists the next one twice: 2^40 instances of the last node's mesh.
  Handmade h;
  json nodes = json::array();
  for (int i = 0; i < 40; ++i) nodes.push_back(json{{"children", json::array({i + 1, i + 1})}});
  nodes.push_back(json{{"mesh", 0}});
  h.doc["nodes"] = nodes;
  auto m = h.parse();
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("more than 100000 node instances: over the limit gltf_nodes=100000"), std::string::npos)
      << m.error().message;
}

TEST(GltfWriter, FailingWriteLeavesNoFileBehind) {
  TempDir dir("gltf_write_fail");
  for (const char* name : {"out.gltf", "out.glb"}) {
    const auto target = dir / "missing_folder" / name;
    auto r = io::save_mesh(test::make_parts_mesh(), target);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find(target.string()), std::string::npos) << r.error().message;
  }
  // An empty mesh is refused before anything is written.
  auto r = io::save_mesh(Mesh{}, dir / "empty.glb");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("empty.glb: cannot write glTF: the mesh has no triangles"), std::string::npos)
      << r.error().message;
  EXPECT_TRUE(dir.files().empty());
}

// The Khronos validator must report 0 errors and 0 warnings for our output.
TEST(GltfWriter, OutputPassesTheKhronosValidator) {
  const std::filesystem::path src = PALPEBRA_SOURCE_DIR;
  // PALPEBRA_REQUIRE_GLTF_VALIDATOR=1 (scripts/test.sh, the CI entry) makes a
  // missing validator a failure instead of a skip.
  const char* required = std::getenv("PALPEBRA_REQUIRE_GLTF_VALIDATOR");
  std::string missing;
  if (!std::filesystem::exists(src / "tools/node_modules/gltf-validator/package.json"))
    missing = "gltf-validator not installed in tools/ (run scripts/install-deps.sh)";
  else if (std::system("node --version > /dev/null 2>&1") != 0)
    missing = "node is not installed";
  if (!missing.empty()) {
    if (required && std::string(required) == "1") FAIL() << missing << " (required: PALPEBRA_REQUIRE_GLTF_VALIDATOR=1)";
    GTEST_SKIP() << missing;
  }
  TempDir dir("gltf_validator");
  Mesh no_uv = test::make_parts_mesh();
  no_uv.uvs.clear();
  ASSERT_TRUE(io::save_mesh(test::make_parts_mesh(), dir / "parts.gltf").ok());
  ASSERT_TRUE(io::save_mesh(test::make_parts_mesh(), dir / "parts.glb").ok());
  ASSERT_TRUE(io::save_mesh(no_uv, dir / "no_uv.glb").ok());
  io::GltfWriteOptions o;
  o.targets = two_targets();
  o.compact_indices = o.millimetre_node = true;
  auto targets = io::encode_gltf(test::make_parts_mesh(), io::GltfContainer::binary, o);
  ASSERT_TRUE(targets.ok()) << targets.error().message;
  std::ofstream(dir / "targets.glb", std::ios::binary) << *targets;
  const std::string report = (dir / "report.json").string();
  const std::string cmd = "node " + (src / "scripts/validate-gltf.mjs").string() + " " + (dir / "parts.gltf").string() +
                          " " + (dir / "parts.glb").string() + " " + (dir / "no_uv.glb").string() + " " +
                          (dir / "targets.glb").string() + " > " + report + " 2>&1";
  const int rc = std::system(cmd.c_str());
  std::ifstream in(report);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_EQ(rc, 0) << text;
  EXPECT_NE(text.find("\"errors\":0,\"warnings\":0"), std::string::npos) << text;
}

}  // namespace
}  // namespace palpebra
