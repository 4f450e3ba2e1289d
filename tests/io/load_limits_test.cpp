// Loader limits (palpebra/io/load_limits.hpp, docs/limits.md): each limit stops
// its loaders with an error that names the file, the place, the limit, and how
// to raise it; raising it lets the same input load; the settings parser.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "io_test_support.hpp"
#include "palpebra/io/behaviour_spec_file.hpp"
#include "palpebra/io/calibration_file.hpp"
#include "palpebra/io/gaze_csv.hpp"
#include "palpebra/io/gltf.hpp"
#include "palpebra/io/livelink_csv.hpp"
#include "palpebra/io/load_limits.hpp"
#include "palpebra/io/obj.hpp"
#include "palpebra/io/rig_file.hpp"

using namespace palpebra;
using namespace palpebra::io;

namespace {

// The error names the limit and every way to raise it.
void expect_limit_error(const Error& e, const std::string& place, const std::string& name, size_t limit) {
  const std::string& m = e.message;
  EXPECT_EQ(m.rfind(place, 0), 0u) << "names the file and place: " << m;
  EXPECT_NE(m.find("over the limit " + name + "=" + std::to_string(limit)), std::string::npos) << m;
  EXPECT_NE(m.find("--limit " + name + "=N"), std::string::npos) << m;
  EXPECT_NE(m.find("PALPEBRA_LIMITS=" + name + "=N"), std::string::npos) << m;
  EXPECT_NE(m.find("LoadLimits::max_"), std::string::npos) << m;
}

LoadLimits with(const std::string& settings) {
  LoadLimits l;
  auto ok = apply_limit_settings(l, settings);
  EXPECT_TRUE(ok.ok()) << ok.error().message;
  return l;
}

MeshLoadOptions mesh_limits(const std::string& settings) {
  MeshLoadOptions o;
  o.limits = with(settings);
  return o;
}

const char* kQuadObj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";

std::string nested_json(int depth) { return std::string(size_t(depth), '[') + std::string(size_t(depth), ']'); }

}  // namespace

// Contract: "name=value,..." with plain, e-notation and k/M/G/Ki/Mi/Gi values.
TEST(LoadLimits, SettingsParseEveryNameAndValueForm) {
  LoadLimits l;
  ASSERT_TRUE(apply_limit_settings(l, "vertices=5e6, triangles=2M,file_bytes=2Gi,csv_rows=1000,nesting_depth=8,gltf_nodes=1Ki"));
  EXPECT_EQ(l.max_vertices, 5'000'000u);
  EXPECT_EQ(l.max_triangles, 2'000'000u);
  EXPECT_EQ(l.max_file_bytes, size_t(2) << 30);
  EXPECT_EQ(l.max_csv_rows, 1000u);
  EXPECT_EQ(l.max_nesting_depth, 8u);
  EXPECT_EQ(l.max_gltf_nodes, 1024u);
  EXPECT_TRUE(apply_limit_settings(l, ""));  // nothing to change
}

// Contract: unknown names and bad values are errors listing the names; nothing changes.
TEST(LoadLimits, BadSettingsAreErrorsAndChangeNothing) {
  LoadLimits l;
  for (const char* bad : {"vertex=5", "vertices", "vertices=-1", "vertices=1.5", "vertices=lots", "vertices=1e300",
                          "triangles=1,bogus=2"}) {
    auto r = apply_limit_settings(l, bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_NE(r.error().message.find("vertices"), std::string::npos) << r.error().message;
  }
  EXPECT_EQ(l.max_vertices, LoadLimits{}.max_vertices);
  EXPECT_EQ(l.max_triangles, LoadLimits{}.max_triangles);
}

// Contract: set_default_load_limits changes what loaders use when not told otherwise.
TEST(LoadLimits, ProcessDefaultsReachEveryLoaderOptionStruct) {
  const LoadLimits saved = default_load_limits();
  set_default_load_limits(with("vertices=3,csv_rows=1"));
  EXPECT_EQ(MeshLoadOptions{}.limits.max_vertices, 3u);
  EXPECT_EQ(CsvLimits{}.max_rows, 1u);
  auto r = parse_obj(kQuadObj, "quad.obj");
  set_default_load_limits(saved);
  ASSERT_FALSE(r.ok());
  expect_limit_error(r.error(), "quad.obj:4: ", "vertices", 3);
  EXPECT_TRUE(parse_obj(kQuadObj, "quad.obj").ok()) << "defaults restored";
}

// Contract: file_bytes stops OBJ text, files on disk, CSV and JSON before parsing.
TEST(LoadLimits, FileBytesLimitStopsEveryReader) {
  expect_limit_error(parse_obj(kQuadObj, "quad.obj", mesh_limits("file_bytes=10")).error(), "quad.obj: ", "file_bytes", 10);
  test::TempDir dir("load_limits_bytes");
  test::write_text(dir / "quad.obj", kQuadObj);
  auto f = load_obj(dir / "quad.obj", mesh_limits("file_bytes=10"));
  ASSERT_FALSE(f.ok());
  expect_limit_error(f.error(), (dir / "quad.obj").string() + ": ", "file_bytes", 10);
  EXPECT_TRUE(load_obj(dir / "quad.obj", mesh_limits("file_bytes=1k")).ok()) << "raising it lets the file load";
  auto g = parse_gaze_csv("g.csv", "t_s,yaw_deg,pitch_deg\n0,0,0\n", CsvLimits{10, 100});
  ASSERT_FALSE(g.ok());
  expect_limit_error(g.error(), "g.csv: ", "file_bytes", 10);
  auto c = parse_calibration_json(std::string(100, ' '), "c.json", with("file_bytes=50"));
  ASSERT_FALSE(c.ok());
  expect_limit_error(c.error(), "c.json: ", "file_bytes", 50);
}

// Contract: an external glTF buffer counts as a file for file_bytes.
TEST(LoadLimits, FileBytesLimitCoversExternalGltfBuffers) {
  test::TempDir dir("load_limits_gltf_buffer");
  const std::string bin(2048, '\0');
  test::write_text(dir / "big.bin", bin);
  const std::string doc = R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":2048,"uri":"big.bin"}]})";
  auto r = parse_gltf(doc, "ext.gltf", dir.path, mesh_limits("file_bytes=1Ki"));
  ASSERT_FALSE(r.ok());
  expect_limit_error(r.error(), "ext.gltf: buffers[0].uri: ", "file_bytes", 1024);
}

// Contract: vertices and triangles stop OBJ (at the line) and glTF (at the accessor).
TEST(LoadLimits, VertexAndTriangleLimitsStopObjAndGltf) {
  auto v = parse_obj(kQuadObj, "quad.obj", mesh_limits("vertices=3"));
  ASSERT_FALSE(v.ok());
  expect_limit_error(v.error(), "quad.obj:4: ", "vertices", 3);
  auto t = parse_obj(kQuadObj, "quad.obj", mesh_limits("triangles=1"));
  ASSERT_FALSE(t.ok());
  expect_limit_error(t.error(), "quad.obj:5: ", "triangles", 1);
  EXPECT_TRUE(parse_obj(kQuadObj, "quad.obj", mesh_limits("vertices=4,triangles=2")).ok());

  auto glb = encode_gltf(test::make_parts_mesh(), GltfContainer::binary);
  ASSERT_TRUE(glb.ok()) << glb.error().message;
  auto gv = parse_gltf(*glb, "parts.glb", ".", mesh_limits("vertices=5"));
  ASSERT_FALSE(gv.ok());
  expect_limit_error(gv.error(), "parts.glb: meshes[0].primitives[0].attributes.POSITION: ", "vertices", 5);
  auto gt = parse_gltf(*glb, "parts.glb", ".", mesh_limits("triangles=3"));
  ASSERT_FALSE(gt.ok());
  EXPECT_NE(gt.error().message.find("over the limit triangles=3"), std::string::npos) << gt.error().message;
  EXPECT_TRUE(parse_gltf(*glb, "parts.glb", ".").ok());
}

// Contract: gltf_nodes stops a scene graph that instances nodes without end.
TEST(LoadLimits, GltfNodeLimitStopsAnExplodingSceneGraph) {
  // 20 levels, each node listing the next one twice: 2^20 instances.
  nlohmann::json doc = {{"asset", {{"version", "2.0"}}}, {"scenes", {{{"nodes", {0}}}}}, {"nodes", nlohmann::json::array()}};
  for (int i = 0; i < 20; ++i) doc["nodes"].push_back({{"children", {i + 1, i + 1}}});
  doc["nodes"].push_back(nlohmann::json::object());
  auto r = parse_gltf(doc.dump(), "dag.gltf", ".", mesh_limits("gltf_nodes=1000"));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("dag.gltf: nodes["), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("over the limit gltf_nodes=1000 (raise it with --limit gltf_nodes=N"),
            std::string::npos)
      << r.error().message;
}

// Contract: csv_rows stops gaze, Live Link Face and calibration CSV at the first row past it.
TEST(LoadLimits, CsvRowLimitStopsEveryCsvReader) {
  auto g = parse_gaze_csv("g.csv", "t_s,yaw_deg,pitch_deg\n0,0,0\n1,0,0\n2,0,0\n", CsvLimits{1 << 20, 2});
  ASSERT_FALSE(g.ok());
  expect_limit_error(g.error(), "g.csv:4: ", "csv_rows", 2);
  std::string ll = "Timecode,BlendShapeCount";
  for (const char* c : kLiveLinkColumns) ll += std::string(",") + c;
  ll += "\n";
  for (int f = 0; f < 3; ++f) {
    ll += "00:00:00:0" + std::to_string(f) + ",61";
    for (size_t i = 0; i < kLiveLinkColumns.size(); ++i) ll += ",0";
    ll += "\n";
  }
  auto l = parse_livelink_csv("ll.csv", ll, 60, CsvLimits{1 << 20, 2});
  ASSERT_FALSE(l.ok());
  expect_limit_error(l.error(), "ll.csv:4: ", "csv_rows", 2);
  EXPECT_TRUE(parse_livelink_csv("ll.csv", ll, 60, CsvLimits{1 << 20, 3}).ok());
  auto t = parse_calibration_targets_csv("t.csv", "pitch_deg,upper_mm,lower_mm\n-15,-2,-1\n0,0,0\n15,2,1\n",
                                         with("csv_rows=2"));
  ASSERT_FALSE(t.ok());
  expect_limit_error(t.error(), "t.csv:4: ", "csv_rows", 2);
}

// Contract: nesting_depth stops deep JSON (every JSON reader) and TOML before any
// recursive walk, naming the line.
TEST(LoadLimits, NestingDepthLimitStopsDeepJsonAndToml) {
  const LoadLimits l = with("nesting_depth=16");
  const std::string deep = "{\"a\":\n" + nested_json(40) + "}";
  auto spec = parse_behaviour_spec_json(deep, "spec.json", l);
  ASSERT_FALSE(spec.ok());
  expect_limit_error(spec.error(), "spec.json:2: ", "nesting_depth", 16);
  auto cal = parse_calibration_json(deep, "cal.json", l);
  ASSERT_FALSE(cal.ok());
  expect_limit_error(cal.error(), "cal.json:2: ", "nesting_depth", 16);
  Mesh mesh;
  mesh.positions.resize(8, Vec3::Zero());
  auto rig = parse_rig_json(deep, "rig.json", mesh, l);
  ASSERT_FALSE(rig.ok());
  expect_limit_error(rig.error(), "rig.json:2: ", "nesting_depth", 16);
  auto gltf = parse_gltf("{\"asset\":{\"version\":\"2.0\"},\"extras\":\n" + nested_json(40) + "}", "deep.gltf", ".",
                         mesh_limits("nesting_depth=16"));
  ASSERT_FALSE(gltf.ok());
  expect_limit_error(gltf.error(), "deep.gltf:2: ", "nesting_depth", 16);
  // Brackets inside strings do not count.
  auto ok = parse_behaviour_spec_json(R"({"duration_s": 1, "mode": "talking", "x[[[[[[[[[[[[[[[[[[[[": 1})", "s.json", l);
  ASSERT_FALSE(ok.ok());
  EXPECT_NE(ok.error().message.find("unknown field"), std::string::npos) << ok.error().message;
  // TOML: dotted table headers nest without brackets.
  std::string toml = "duration_s = 1\n[a";
  for (int i = 0; i < 40; ++i) toml += ".b";
  toml += "]\nx = 1\n";
  auto t = parse_behaviour_spec_toml(toml, "deep.toml", l);
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error().message.find("deep.toml:"), std::string::npos) << t.error().message;
  EXPECT_NE(t.error().message.find("over the limit nesting_depth=16"), std::string::npos) << t.error().message;
}
