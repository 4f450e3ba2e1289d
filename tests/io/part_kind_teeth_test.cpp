// Issue #7, "which part is what: skin, eyeballs, lashes, teeth, other": teeth
// (and gums, tongue) are a part kind of their own, guessed from names
// ("teeth", "tooth", "gum"), recorded by the OBJ and glTF writers and read
// back, and ICT-FaceKit's M_Teeth and M_GumsTongue come out as teeth.
#include <gtest/gtest.h>

#include <filesystem>

#include "ict_head.hpp"
#include "io_test_support.hpp"
#include "palpebra/io/mesh_file.hpp"

using namespace palpebra;

TEST(PartKindTeeth, GuessedFromTeethToothAndGumNames) {
  EXPECT_EQ(part_kind_from_name("M_Teeth"), PartKind::teeth);
  EXPECT_EQ(part_kind_from_name("upper_tooth_03"), PartKind::teeth);
  EXPECT_EQ(part_kind_from_name("M_GumsTongue"), PartKind::teeth);
  EXPECT_STREQ(part_kind_name(PartKind::teeth), "teeth");
  // Names that say something else keep their kinds.
  EXPECT_EQ(part_kind_from_name("M_Face"), PartKind::skin);
  EXPECT_EQ(part_kind_from_name("M_EyeLashes"), PartKind::lashes);
  // Canthal tissue has a kind of its own (issue #17): canthal_and_lashes_test.cpp.
  EXPECT_EQ(part_kind_from_name("M_EyeOcclusion"), PartKind::canthal);
  EXPECT_EQ(part_kind_from_name("Widget part"), PartKind::other);
}

// A part whose name gives no kind ("Widget part") recorded as teeth by the
// writer is read back as teeth, in OBJ and in glTF.
TEST(PartKindTeeth, RecordedByTheWritersAndReadBack) {
  Mesh m = test::make_parts_mesh();
  const int w = m.find_part("Widget part");
  ASSERT_GE(w, 0);
  m.parts[size_t(w)].kind = PartKind::teeth;
  test::TempDir dir("part_kind_teeth");
  for (const char* file : {"teeth.obj", "teeth.glb", "teeth.gltf"}) {
    ASSERT_TRUE(io::save_mesh(m, dir / file).ok()) << file;
    auto back = io::load_mesh(dir / file);
    ASSERT_TRUE(back.ok()) << file << ": " << back.error().message;
    const int b = back->find_part("Widget part");
    ASSERT_GE(b, 0) << file;
    EXPECT_EQ(back->parts[size_t(b)].kind, PartKind::teeth) << file;
  }
}

TEST(PartKindTeeth, IctTeethAndGumsAreTeeth) {
  if (!std::filesystem::exists(test::kIctHead))
    GTEST_SKIP() << "ICT-FaceKit head not found at " << test::kIctHead << " (the shipped head is missing)";
  auto m = io::load_mesh(test::kIctHead);
  ASSERT_TRUE(m.ok()) << m.error().message;
  for (const char* name : {"M_Teeth", "M_GumsTongue"}) {
    const int p = m->find_part(name);
    ASSERT_GE(p, 0) << name;
    EXPECT_EQ(m->parts[size_t(p)].kind, PartKind::teeth) << name;
  }
  // The kit's README: teeth 17039-21450; none of it is skin.
  const std::vector<uint32_t> teeth = m->vertices_of_kind(PartKind::teeth);
  EXPECT_EQ(teeth.size(), 2977u + 4412u);
  EXPECT_EQ(teeth.front(), 14062u);
  EXPECT_EQ(teeth.back(), 21450u);
}
