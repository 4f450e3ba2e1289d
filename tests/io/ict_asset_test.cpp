// The shipped scanned head, assets/heads/ict-facekit.glb (issue #18): its numbers
// are the ICT-FaceKit's (every neutral position, every part and triangle, and
// each of the 14 eye shapes' deltas against the kit's own OBJs, within float
// rounding), the kit's vertex order and count (26,719) are kept, the shapes are
// sparse morph targets named as the kit names them, the file is at most 4 MB,
// and remaking it from the kit gives the same bytes (scripts/make-ict-asset.sh).
// The comparisons with the kit's OBJs skip, saying why, when ../shared is absent.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "palpebra/io/gltf.hpp"
#include "palpebra/io/mesh_file.hpp"
#include "palpebra/io/scanned_head.hpp"

using namespace palpebra;
namespace fs = std::filesystem;

namespace {
const fs::path kAsset = fs::path(PALPEBRA_SOURCE_DIR) / "assets/heads/ict-facekit.glb";
const fs::path kKit = fs::path(PALPEBRA_SHARED_DIR) / "assets/ict-facekit";
// Float rounding of millimetre coordinates up to ~200 mm (an ulp is ~1.5e-5 mm).
constexpr float kRoundingMm = 1e-4f;

#define SKIP_WITHOUT_KIT()                                                                                 \
  if (!fs::exists(kKit / "generic_neutral_mesh.obj"))                                                      \
  GTEST_SKIP() << "the ICT-FaceKit OBJs are not at " << kKit << " (../shared absent): nothing to compare with"

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const io::MeshWithTargets& shipped() {
  static const io::MeshWithTargets head = [] {
    auto h = io::load_gltf_with_targets(kAsset);
    EXPECT_TRUE(h.ok()) << h.error().message;
    return h.ok() ? std::move(*h) : io::MeshWithTargets{};
  }();
  return head;
}

float max_distance(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  float d = 0;
  for (size_t i = 0; i < a.size(); ++i) d = std::max(d, (a[i] - b[i]).norm());
  return d;
}
}  // namespace

// Contract: the kit's vertex count and order, 14 eye shapes in the kit's names,
// sparse (each moves a subset of the vertices, never the eyeballs), at most 4 MB.
TEST(IctAsset, HasTheKitsVertexCountAndFourteenNamedSparseShapesInAtMostFourMegabytes) {
  ASSERT_TRUE(fs::exists(kAsset)) << kAsset;
  EXPECT_LE(fs::file_size(kAsset), 4u * 1024 * 1024);
  const io::MeshWithTargets& h = shipped();
  EXPECT_EQ(h.mesh.positions.size(), io::kIctVertexCount);
  ASSERT_EQ(h.targets.size(), io::kIctEyeShapes.size());
  for (size_t k = 0; k < h.targets.size(); ++k) {
    EXPECT_EQ(h.targets[k].name, io::kIctEyeShapes[k]);
    EXPECT_GT(h.targets[k].vertices.size(), 1000u) << h.targets[k].name;
    EXPECT_LT(h.targets[k].vertices.size(), io::kIctVertexCount) << h.targets[k].name;
    // The kit's README: the eyeballs (21451-24590) do not move in any shape.
    for (uint32_t v : h.targets[k].vertices) ASSERT_FALSE(v >= 21451 && v <= 24590) << h.targets[k].name << " moves " << v;
  }
  // The morph targets are sparse accessors in the file itself (no dense arrays).
  const std::string bytes = slurp(kAsset);
  uint32_t json_len;
  std::memcpy(&json_len, bytes.data() + 12, 4);
  const auto doc = nlohmann::json::parse(bytes.substr(20, json_len));
  const auto& prim = doc["meshes"][0]["primitives"][0];
  ASSERT_EQ(prim["targets"].size(), 14u);
  for (const auto& t : prim["targets"]) {
    const auto& a = doc["accessors"][t["POSITION"].get<size_t>()];
    EXPECT_FALSE(a.contains("bufferView"));
    EXPECT_TRUE(a.contains("sparse"));
  }
  EXPECT_EQ(doc["meshes"][0]["extras"]["targetNames"][0], "eyeBlink_L");
}

// The kit's README: eyeballs 21451-23020 (left) and 23021-24590 (right), lashes
// 25351-26718: the vertex order is the kit's, so its part ranges still hold.
TEST(IctAsset, KeepsTheKitsPartIndexRanges) {
  const Mesh& m = shipped().mesh;
  ASSERT_EQ(m.positions.size(), io::kIctVertexCount);
  const auto part_of_vertex = [&](uint32_t v) -> std::string {
    for (size_t f = 0; f < m.triangles.size(); ++f)
      for (uint32_t c : m.triangles[f])
        if (c == v) return m.parts[m.part_of(f)].name;
    return "";
  };
  EXPECT_EQ(part_of_vertex(21451), "M_ScleraLeft");
  EXPECT_EQ(part_of_vertex(23021), "M_ScleraRight");
  EXPECT_EQ(part_of_vertex(25351), "M_EyeLashes");
  EXPECT_EQ(part_of_vertex(0), "M_Face");
}

// Every neutral position, triangle and part equals what the OBJ reader makes of
// the kit's neutral mesh (cm); the part kinds, which drive the auto-rig's name
// classification, are the same.
TEST(IctAsset, NeutralMeshIsTheKitsObjWithinFloatRounding) {
  SKIP_WITHOUT_KIT();
  auto obj = io::load_mesh(kKit / "generic_neutral_mesh.obj", {io::Units::cm});
  ASSERT_TRUE(obj.ok()) << obj.error().message;
  const Mesh& m = shipped().mesh;
  ASSERT_EQ(m.positions.size(), obj->positions.size());
  EXPECT_LE(max_distance(m.positions, obj->positions), kRoundingMm);
  EXPECT_EQ(m.triangles, obj->triangles);
  EXPECT_EQ(m.triangle_part, obj->triangle_part);
  ASSERT_EQ(m.parts.size(), obj->parts.size());
  for (size_t p = 0; p < m.parts.size(); ++p) {
    EXPECT_EQ(m.parts[p].name, obj->parts[p].name);
    EXPECT_EQ(m.parts[p].kind, obj->parts[p].kind) << m.parts[p].name;
  }
  ASSERT_EQ(m.uvs.size(), obj->uvs.size());
  for (size_t v = 0; v < m.uvs.size(); ++v) ASSERT_EQ(m.uvs[v], obj->uvs[v]) << v;
  // The normals are palpebra's vertex normals of the same geometry.
  ASSERT_EQ(m.normals.size(), obj->normals.size());
  for (size_t v = 0; v < m.normals.size(); ++v) ASSERT_NEAR((m.normals[v] - obj->normals[v]).norm(), 0.0f, 1e-5f) << v;
}

// Each shape: neutral + the file's deltas is the kit's shape OBJ, every vertex,
// within float rounding (so no moving vertex was dropped from the sparse target).
TEST(IctAsset, EveryShapesDeltasReproduceTheKitsShapeObj) {
  SKIP_WITHOUT_KIT();
  const io::MeshWithTargets& h = shipped();
  ASSERT_EQ(h.targets.size(), io::kIctEyeShapes.size());
  for (std::string_view name : io::kIctEyeShapes) {
    auto obj = io::load_mesh(kKit / (std::string(name) + ".obj"), {io::Units::cm});
    ASSERT_TRUE(obj.ok()) << obj.error().message;
    auto shape = io::target_mesh(h, name);
    ASSERT_TRUE(shape.ok()) << shape.error().message;
    ASSERT_EQ(shape->positions.size(), obj->positions.size()) << name;
    EXPECT_LE(max_distance(shape->positions, obj->positions), kRoundingMm) << name;
  }
}

// Deterministic bytes: remaking the file from the kit gives the committed file.
TEST(IctAsset, RemakingFromTheKitGivesTheCommittedBytes) {
  SKIP_WITHOUT_KIT();
  auto kit = io::load_ict_kit(kKit);
  ASSERT_TRUE(kit.ok()) << kit.error().message;
  auto bytes = io::encode_ict_asset(*kit);
  ASSERT_TRUE(bytes.ok()) << bytes.error().message;
  EXPECT_TRUE(*bytes == slurp(kAsset)) << "assets/heads/ict-facekit.glb differs from the kit's conversion: run scripts/make-ict-asset.sh";
}
