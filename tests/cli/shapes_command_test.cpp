// `palpebra shapes` (issue #19): the ARKit eye shapes for a head, as a .glb
// the Khronos validator passes and as a folder of OBJs, with its report; the
// errors leave no file. Built-in head but for one scanned-head run.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "cli_support.hpp"
#include "palpebra/io/gltf.hpp"
#include "palpebra/io/obj.hpp"
#include <tiny_gltf.h>

namespace palpebra {
namespace {

namespace fs = std::filesystem;
using test::cli_scratch;
using test::run_cli;
using test::shell_quoted;

const std::set<std::string> kEyeShapes = {
    "eyeBlinkLeft",    "eyeBlinkRight",    "eyeLookUpLeft",  "eyeLookUpRight", "eyeLookDownLeft",
    "eyeLookDownRight", "eyeLookInLeft",   "eyeLookInRight", "eyeLookOutLeft", "eyeLookOutRight",
    "eyeSquintLeft",   "eyeSquintRight",   "eyeWideLeft",    "eyeWideRight"};

void expect_valid_gltf(const fs::path& file) {
  const auto v = test::validate_gltf(file);
  PALPEBRA_SKIP_OR_FAIL_WITHOUT_VALIDATOR(v);
  ASSERT_EQ(v.exit_code, 0) << v.output;
  const auto j = nlohmann::json::parse(v.report);
  EXPECT_EQ(j["errors"], 0) << v.output;
  EXPECT_EQ(j["warnings"], 0) << v.output;
}

// The .glb: the 14 ARKit targets and the correctives the report names, read
// back by name; the report says how far the linear blend is from the engine
// (finite, >= 0; the correctives lower the combinations' max) and that blink x
// look-down blended from the base shapes stays out of the eye (issue #19
// item 5); the Khronos validator reports 0 errors and 0 warnings.
TEST(ShapesCommand, BuiltinGlbIsValidWithArkitTargetsAndTheReport) {
  const fs::path out = cli_scratch("shapes_builtin.glb");
  const auto r = run_cli("shapes builtin --out " + shell_quoted(out) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const size_t correctives = j["correctives"].size();
  EXPECT_GT(correctives, 0u);
  ASSERT_EQ(j["shapes"].size(), 14u + correctives);
  EXPECT_LT(j["linear_blend"]["combinations"]["max_mm"].get<double>(),
            j["linear_blend_base_only"]["combinations"]["max_mm"].get<double>());
  EXPECT_GE(j["linear_blend"]["in_between"]["max_mm"].get<double>(), 0.0);
  EXPECT_GE(j["linear_blend"]["combinations"]["rms_mm"].get<double>(), 0.0);
  EXPECT_TRUE(j["blink_look_down_clearance"]["ok"].get<bool>()) << j["blink_look_down_clearance"].dump();
  EXPECT_EQ(j["blink_look_down_clearance"]["blends"], 121);
  Result<io::MeshWithTargets> back = io::load_gltf_with_targets(out);
  ASSERT_TRUE(back) << back.error().message;
  std::set<std::string> names;
  for (const auto& t : back->targets) names.insert(t.name);
  std::set<std::string> expected = kEyeShapes;
  for (const auto& c : j["correctives"]) expected.insert(c.get<std::string>());
  EXPECT_EQ(names, expected);
  expect_valid_gltf(out);
}

// The OBJ folder from an OBJ head (base shapes only, --no-correctives): neutral.obj is the input byte for byte (the
// rest positions rewritten in their shortest exact form, as the input already
// was), and each shape's file differs from the input only on `v` lines, with
// the same count of them (Blender's and Maya's shape import go by vertex order).
TEST(ShapesCommand, ObjFolderKeepsTheInputsLines) {
  const fs::path head = cli_scratch("shapes_head.obj"), folder = cli_scratch("shapes_objs");
  fs::remove_all(folder);
  ASSERT_EQ(run_cli("pose --head builtin --out " + shell_quoted(head)).exit_code, 0);
  const auto r = run_cli("shapes " + shell_quoted(head) + " --no-correctives --out " + shell_quoted(folder));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string input = test::slurp(head);
  EXPECT_EQ(test::slurp(folder / "neutral.obj"), input);
  const auto lines = [](const std::string& text) {
    std::vector<std::string> out;
    std::istringstream s(text);
    for (std::string l; std::getline(s, l);) out.push_back(l);
    return out;
  };
  const std::vector<std::string> in = lines(input);
  size_t files = 0;
  for (const std::string& name : kEyeShapes) {
    const std::vector<std::string> shape = lines(test::slurp(folder / (name + ".obj")));
    ASSERT_EQ(shape.size(), in.size()) << name;
    size_t changed = 0;
    for (size_t i = 0; i < in.size(); ++i)
      if (shape[i] != in[i]) {
        ++changed;
        EXPECT_EQ(shape[i].rfind("v ", 0), 0u) << name << " line " << i + 1 << " changed: " << shape[i];
      }
    EXPECT_GT(changed, 10u) << name;
    ++files;
  }
  EXPECT_EQ(files, 14u);
  size_t in_folder = 0;
  for (const auto& e : fs::directory_iterator(folder)) in_folder += e.path().extension() == ".obj";
  EXPECT_EQ(in_folder, 15u);
}

// The head as loaded (issue #19 item 2): an OBJ head's mtllib material keeps
// its name, its colour and its texture (embedded as the same PNG bytes) in the
// .glb, which still validates; a texture that is not there is an error naming
// it, and no file is written.
TEST(ShapesCommand, ObjMaterialsAndTexturesAreKept) {
  const fs::path dir = cli_scratch("shapes_textured");
  fs::remove_all(dir);
  fs::create_directories(dir / "tex");
  const fs::path head = dir / "head.obj", out = dir / "shapes.glb";
  ASSERT_EQ(run_cli("pose --head builtin --out " + shell_quoted(head)).exit_code, 0);
  const std::string obj = test::slurp(head);
  { std::ofstream(head, std::ios::binary) << "mtllib head.mtl\n" << obj; }
  { std::ofstream(dir / "head.mtl") << "newmtl skin\nKd 0.9 0.7 0.6\nmap_Kd tex/skin.png\n"; }
  const std::string png(
      "\x89\x50\x4e\x47\x0d\x0a\x1a\x0a\x00\x00\x00\x0d\x49\x48\x44\x52\x00\x00\x00\x01\x00\x00\x00\x01\x08\x02\x00\x00"
      "\x00\x90\x77\x53\xde\x00\x00\x00\x0c\x49\x44\x41\x54\x78\x9c\x63\x38\x31\xad\x02\x00\x04\x00\x01\xd7\xb8\xd3\x0e"
      "\x08\x00\x00\x00\x00\x49\x45\x4e\x44\xae\x42\x60\x82",
      69);
  { std::ofstream(dir / "tex/skin.png", std::ios::binary) << png; }
  auto r = run_cli("shapes " + shell_quoted(head) + " --out " + shell_quoted(out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  tinygltf::TinyGLTF loader;
  tinygltf::Model m;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&m, &err, &warn, out.string())) << err;
  const tinygltf::Material* skin = nullptr;
  for (const auto& mat : m.materials)
    if (mat.name == "skin") skin = &mat;
  ASSERT_NE(skin, nullptr);
  EXPECT_NEAR(skin->pbrMetallicRoughness.baseColorFactor[0], 0.9, 1e-9);
  EXPECT_NEAR(skin->pbrMetallicRoughness.baseColorFactor[2], 0.6, 1e-9);
  ASSERT_GE(skin->pbrMetallicRoughness.baseColorTexture.index, 0);
  ASSERT_EQ(m.images.size(), 1u);
  EXPECT_EQ(m.images[0].mimeType, "image/png");
  const auto& view = m.bufferViews[size_t(m.images[0].bufferView)];
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(m.buffers[0].data.data() + view.byteOffset), view.byteLength), png);
  expect_valid_gltf(out);
  // A missing texture: the error names it; no file.
  fs::remove(out);
  fs::remove(dir / "tex/skin.png");
  r = run_cli("shapes " + shell_quoted(head) + " --out " + shell_quoted(out));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("skin.png"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

// Errors (issue #19 item 8): an unknown --set names it and the choices; a head
// that cannot be rigged gets the rig's error; an angle beyond the eye's range is
// clamped with a warning. No output file on an error.
TEST(ShapesCommand, ErrorsAndClampingLeaveNoPartialFile) {
  const fs::path out = cli_scratch("shapes_error.glb");
  fs::remove(out);
  auto r = run_cli("shapes builtin --set mouth --out " + shell_quoted(out));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--set 'mouth'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("eyes or eyes+brows"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  const fs::path flat = cli_scratch("shapes_flat.obj");
  { std::ofstream(flat) << "v 0 0 0\nv 10 0 0\nv 0 10 0\nv 10 10 0\nf 1 2 3\nf 2 4 3\n"; }
  r = run_cli("shapes " + shell_quoted(flat) + " --out " + shell_quoted(out));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("cannot rig this head"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  r = run_cli("shapes builtin --look-up-deg -3 --out " + shell_quoted(out));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("--look-up-deg"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  r = run_cli("shapes builtin --look-up-deg 50 --out " + shell_quoted(out) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("--look-up-deg 50 deg is beyond the eye's range; clamped to 35"), std::string::npos) << r.err;
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(r.out)["look_angles_deg"]["up"].get<double>(), 35.0);
}

// The scanned head (ICT-FaceKit, the default head) with the brow and cheek
// set and no correctives: exactly 21 ARKit targets, valid glTF, the scan's 12 parts kept as materials.
TEST(ShapesCommand, ScannedHeadEyesAndBrows) {
  const fs::path out = cli_scratch("shapes_ict.glb");
  const auto r = run_cli("shapes default --set eyes+brows --no-correctives --out " + shell_quoted(out) + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["shapes"].size(), 21u);
  EXPECT_TRUE(j["blink_look_down_clearance"]["ok"].get<bool>()) << j["blink_look_down_clearance"].dump();
  Result<io::MeshWithTargets> back = io::load_gltf_with_targets(out);
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->targets.size(), 21u);
  EXPECT_EQ(back->mesh.parts.size(), 12u);
  expect_valid_gltf(out);
}

}  // namespace
}  // namespace palpebra
