// Issue #7, failure case "eyes not separate from the skin": an eyeball joined
// to the face (here by one extra triangle from a scleral vertex to a lid-margin
// edge) is refused with the documented error naming the eye
// (eyeball_detection.hpp), never rigged with a smaller shell taken for the eye.
#include <gtest/gtest.h>

#include <filesystem>

#include "ict_head.hpp"
#include "palpebra/auto_rig/auto_rig.hpp"
#include "palpebra/builtin_head/builtin_head.hpp"

using namespace palpebra;

namespace {

// Joins eye `e`'s globe to the skin: one triangle from its vertex `globe_vertex`
// to the first edge of the upper margin, in the skin's part.
void weld(Mesh& m, const EyeRig& e, uint32_t globe_vertex, uint16_t skin_part) {
  m.triangles.push_back({globe_vertex, e.upper_margin[0], e.upper_margin[1]});
  m.triangle_part.push_back(skin_part);
}

bool has(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

}  // namespace

TEST(AutoRigWelded, BuiltinHeadEyeJoinedToTheSkinIsRefusedNamingTheEye) {
  const Head h = make_builtin_head();
  const uint16_t skin = h.mesh.triangle_part.front();
  {
    Mesh m = h.mesh;
    weld(m, h.rig.eyes[0], h.rig.eyes[0].eyeball.vertices[0], skin);
    auto rig = auto_rig(m);
    ASSERT_FALSE(rig.ok()) << "a welded eye must not be rigged";
    EXPECT_TRUE(has(rig.error().message, "the left eye is not separate from the skin")) << rig.error().message;
    EXPECT_FALSE(has(rig.error().message, "right eye")) << rig.error().message;
  }
  {
    Mesh m = h.mesh;
    for (const EyeRig& e : h.rig.eyes) weld(m, e, e.eyeball.vertices[0], skin);
    auto rig = auto_rig(m);
    ASSERT_FALSE(rig.ok());
    EXPECT_TRUE(has(rig.error().message, "the left eye is not separate from the skin")) << rig.error().message;
    EXPECT_TRUE(has(rig.error().message, "the right eye is not separate from the skin")) << rig.error().message;
    EXPECT_TRUE(has(rig.error().message, "expected each eyeball to be a separate part")) << rig.error().message;
  }
}

// ICT: the sclera shell welded, the iris shell still separate. Before, the rig
// "succeeded" with the iris shell (13.86 mm) taken for the eye.
TEST(AutoRigWelded, IctScleraJoinedToTheFaceIsRefusedNamingTheEye) {
  if (!std::filesystem::exists(test::kIctHead))
    GTEST_SKIP() << "ICT-FaceKit head not found at " << test::kIctHead << " (the shipped head is missing)";
  const Head* ict = test::rigged_ict_head();
  ASSERT_NE(ict, nullptr);
  const int face = ict->mesh.find_part("M_Face");
  ASSERT_GE(face, 0);
  const uint32_t sclera_first[2] = {21451, 23021};  // the kit's README: each sclera's first vertex
  {
    Mesh m = ict->mesh;
    weld(m, ict->rig.eyes[1], sclera_first[1], uint16_t(face));
    auto rig = auto_rig(m);
    ASSERT_FALSE(rig.ok()) << "a welded eye must not be rigged";
    EXPECT_TRUE(has(rig.error().message, "the right eye is not separate from the skin")) << rig.error().message;
    EXPECT_FALSE(has(rig.error().message, "left eye")) << rig.error().message;
  }
  {
    Mesh m = ict->mesh;
    for (int e = 0; e < 2; ++e) weld(m, ict->rig.eyes[e], sclera_first[e], uint16_t(face));
    auto rig = auto_rig(m);
    ASSERT_FALSE(rig.ok()) << "a welded eye must not be rigged";
    EXPECT_TRUE(has(rig.error().message, "the left eye is not separate from the skin")) << rig.error().message;
    EXPECT_TRUE(has(rig.error().message, "the right eye is not separate from the skin")) << rig.error().message;
  }
}
