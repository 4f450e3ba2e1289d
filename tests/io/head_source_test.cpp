// io::load_head, the one place the commands and the viewer get their head
// from: the scanned head ("default") and the built-in head ("builtin") by name, a file with --units, rigged from --rig or on
// the fly, and the errors that name what is wrong (issue #7: "every command
// takes --rig FILE with --head FILE; without --rig, the head is rigged on the fly").
#include <gtest/gtest.h>

#include <filesystem>

#include "io_test_support.hpp"
#include "palpebra/builtin_head/builtin_head.hpp"
#include "palpebra/io/head_source.hpp"
#include "palpebra/io/mesh_file.hpp"
#include "palpebra/io/rig_file.hpp"
#include "palpebra/io/scanned_head.hpp"

using namespace palpebra;
namespace fs = std::filesystem;

namespace {
const Head& builtin() {
  static const Head h = make_builtin_head();
  return h;
}
fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("palpebra_head_source_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d / name;
}
}  // namespace

TEST(HeadSource, BuiltinIsTheGeneratedHeadAndRig) {
  EXPECT_TRUE(io::is_builtin_head("builtin"));
  EXPECT_FALSE(io::is_builtin_head("default"));
  EXPECT_FALSE(io::is_builtin_head("head.obj"));
  auto h = io::load_head({"builtin", "", ""});
  ASSERT_TRUE(h.ok()) << h.error().message;
  EXPECT_EQ(h->mesh.positions.size(), builtin().mesh.positions.size());
  EXPECT_EQ(h->rig.eyes[0].upper_margin, builtin().rig.eyes[0].upper_margin);
}

// Issue #18: "default" names the shipped scanned head (the ICT-FaceKit's 26,719
// vertices), auto-rigged like any file: two eyes with both lid margins.
TEST(HeadSource, DefaultIsTheShippedScannedHeadRiggedOnTheFly) {
  EXPECT_TRUE(io::is_default_head("default"));
  EXPECT_FALSE(io::is_default_head("builtin"));
  EXPECT_EQ(io::HeadSource{}.head, "default");
  auto mesh = io::load_head_mesh({"default", "", ""});
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  EXPECT_EQ(mesh->positions.size(), io::kIctVertexCount);
  auto h = io::load_head({"default", "", ""});
  ASSERT_TRUE(h.ok()) << h.error().message;
  EXPECT_EQ(h->mesh.positions.size(), io::kIctVertexCount);
  for (const EyeRig& e : h->rig.eyes) {
    EXPECT_FALSE(e.upper_margin.empty());
    EXPECT_FALSE(e.lower_margin.empty());
  }
  EXPECT_EQ(h->mesh.normals.size(), h->mesh.positions.size());
}

TEST(HeadSource, FileWithASavedRigOrRiggedOnTheFly) {
  const fs::path obj = scratch("head.obj"), rig = scratch("head.rig.json");
  ASSERT_TRUE(io::save_mesh(builtin().mesh, obj).ok());
  ASSERT_TRUE(io::write_rig_json(rig, builtin().rig, builtin().mesh).ok());
  auto saved = io::load_head({obj.string(), "mm", rig.string()});
  ASSERT_TRUE(saved.ok()) << saved.error().message;
  EXPECT_EQ(saved->rig.eyes[1].lower_margin, builtin().rig.eyes[1].lower_margin);  // the file's rig, as written
  EXPECT_EQ(saved->mesh.normals.size(), saved->mesh.positions.size());
  auto fly = io::load_head({obj.string(), "", ""});
  ASSERT_TRUE(fly.ok()) << fly.error().message;
  EXPECT_LT((fly->rig.eyes[0].eyeball.centre - builtin().rig.eyes[0].eyeball.centre).norm(), 0.1f);

  // The same rig on the head read as centimetres: the reader names the units.
  auto cm = io::load_head({obj.string(), "cm", rig.string()});
  ASSERT_FALSE(cm.ok());
  EXPECT_NE(cm.error().message.find("head.rig.json: eyes.left"), std::string::npos) << cm.error().message;
  EXPECT_NE(cm.error().message.find("same units"), std::string::npos) << cm.error().message;
}

TEST(HeadSource, ErrorsNameTheOptionOrTheFileAndWhatIsMissing) {
  auto units = io::load_head({"head.obj", "inch", ""});
  ASSERT_FALSE(units.ok());
  EXPECT_EQ(units.error().message, "--units 'inch': expected mm, cm or m");

  const Mesh& m = builtin().mesh;
  const Mesh skin = test::keep_triangles(m, [&](size_t f) { return m.parts[m.part_of(f)].kind == PartKind::skin; });
  const fs::path obj = scratch("skin_only.obj");
  ASSERT_TRUE(io::save_mesh(skin, obj).ok());
  auto none = io::load_head({obj.string(), "", ""});
  ASSERT_FALSE(none.ok());
  EXPECT_EQ(none.error().message.rfind(obj.string() + ": cannot rig this head: no eyeball found", 0), 0u)
      << none.error().message;

  auto missing = io::load_head({"/nonexistent/head.obj", "", ""});
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("/nonexistent/head.obj"), std::string::npos);
  auto no_rig = io::load_head({"builtin", "", "/nonexistent/head.rig.json"});
  ASSERT_FALSE(no_rig.ok());
  EXPECT_NE(no_rig.error().message.find("/nonexistent/head.rig.json"), std::string::npos);
}
