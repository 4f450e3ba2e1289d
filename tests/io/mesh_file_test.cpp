// load_mesh / save_mesh: dispatch by extension (case-insensitive), content
// sniffing, and units (palpebra/io/mesh_file.hpp).
#include <gtest/gtest.h>

#include "io_test_support.hpp"
#include "palpebra/io/mesh_file.hpp"

namespace palpebra {
namespace {

using test::TempDir;

TEST(Units, ParseAndMillimetresPerUnit) {
  EXPECT_EQ(io::units_from_name("mm"), io::Units::mm);
  EXPECT_EQ(io::units_from_name("cm"), io::Units::cm);
  EXPECT_EQ(io::units_from_name("m"), io::Units::m);
  EXPECT_FALSE(io::units_from_name("inch").has_value());
  EXPECT_FALSE(io::units_from_name("MM").has_value());
  EXPECT_FALSE(io::units_from_name("").has_value());
  EXPECT_EQ(io::millimetres_per(io::Units::mm), 1.0);
  EXPECT_EQ(io::millimetres_per(io::Units::cm), 10.0);
  EXPECT_EQ(io::millimetres_per(io::Units::m), 1000.0);
}

TEST(Units, DefaultsAreMillimetresForObjAndTheFilesMetresForGltf) {
  // The same mesh saved as OBJ (mm) and glTF (m) loads to the same millimetres;
  // with an explicit unit each file's numbers are taken in that unit.
  const Mesh m = test::make_parts_mesh();
  TempDir dir("units_defaults");
  ASSERT_TRUE(io::save_mesh(m, dir / "a.obj").ok());
  ASSERT_TRUE(io::save_mesh(m, dir / "a.glb").ok());
  auto obj = io::load_mesh(dir / "a.obj");
  auto glb = io::load_mesh(dir / "a.glb");
  auto obj_cm = io::load_mesh(dir / "a.obj", {io::Units::cm});
  auto glb_mm = io::load_mesh(dir / "a.glb", {io::Units::mm});
  ASSERT_TRUE(obj.ok() && glb.ok() && obj_cm.ok() && glb_mm.ok());
  for (size_t v = 0; v < m.vertex_count(); ++v) {
    EXPECT_LE((obj->positions[v] - glb->positions[v]).norm(), 1e-5f);
    EXPECT_LE((obj_cm->positions[v] - 10.0f * m.positions[v]).norm(), 1e-4f);
    EXPECT_LE((glb_mm->positions[v] - 0.001f * m.positions[v]).norm(), 1e-7f);
  }
}

TEST(MeshFile, UnknownExtensionListsTheSupportedOnes) {
  TempDir dir("unknown_ext");
  auto l = io::load_mesh(dir / "head.stl");
  ASSERT_FALSE(l.ok());
  EXPECT_EQ(l.error().message, (dir / "head.stl").string() + ": unknown mesh file extension '.stl', expected one of .obj, .gltf, .glb");
  auto s = io::save_mesh(test::make_parts_mesh(), dir / "head");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("expected one of .obj, .gltf, .glb"), std::string::npos);
  EXPECT_TRUE(dir.files().empty());
}

TEST(MeshFile, ExtensionsAreCaseInsensitive) {
  TempDir dir("ext_case");
  for (const char* name : {"a.OBJ", "b.Gltf", "c.GLB"}) {
    ASSERT_TRUE(io::save_mesh(test::make_parts_mesh(), dir / name).ok()) << name;
    auto m = io::load_mesh(dir / name);
    ASSERT_TRUE(m.ok()) << m.error().message;
    EXPECT_EQ(m->parts.size(), 4u);
  }
}

TEST(MeshFile, ContentIsSniffedNotTrustedFromTheName) {
  TempDir dir("sniff");
  auto glb = io::save_mesh(test::make_parts_mesh(), dir / "real.glb");
  ASSERT_TRUE(glb.ok());
  std::filesystem::copy_file(dir / "real.glb", dir / "renamed.obj");
  std::filesystem::copy_file(dir / "real.glb", dir / "renamed.gltf");
  ASSERT_TRUE(io::save_mesh(test::make_parts_mesh(), dir / "real.obj").ok());
  std::filesystem::copy_file(dir / "real.obj", dir / "renamed.glb");
  auto a = io::load_mesh(dir / "renamed.obj");
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().message.find("renamed.obj: does not look like an OBJ file"), std::string::npos) << a.error().message;
  auto b = io::load_mesh(dir / "renamed.glb");
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.error().message.find("renamed.glb: not a GLB file (bad magic)"), std::string::npos) << b.error().message;
  // A binary glTF named .gltf is still glTF: it is read by its magic.
  auto c = io::load_mesh(dir / "renamed.gltf");
  EXPECT_TRUE(c.ok()) << c.error().message;
  // An OBJ named .gltf is not JSON.
  std::filesystem::copy_file(dir / "real.obj", dir / "text.gltf");
  auto d = io::load_mesh(dir / "text.gltf");
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().message.find("text.gltf: does not look like glTF"), std::string::npos) << d.error().message;
}

TEST(MeshFile, AFolderIsNotAMeshFile) {
  TempDir dir("folder.obj");
  auto m = io::load_mesh(dir.path);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("cannot open: it is a folder"), std::string::npos) << m.error().message;
}

}  // namespace
}  // namespace palpebra
