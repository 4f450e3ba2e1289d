// UV seams in OBJ (Mesh::corner_uvs): a vertex that faces give different `vt`s
// keeps its position index (the engine's vertex) and every corner keeps its own
// uv, read and written back.
#include <gtest/gtest.h>

#include <sstream>

#include "palpebra/io/obj.hpp"
#include "palpebra/io/shapes_obj.hpp"

namespace palpebra::io {
namespace {

// Two triangles sharing the edge 2-3; vertex 2 and 3 carry different vt in each
// (a cut in the texture along the shared edge): a seam.
constexpr const char* kSeamObj =
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
    "vt 0 0\nvt 0.5 0\nvt 0.5 1\nvt 0 1\nvt 0.6 1\nvt 1 1\nvt 0.6 0\n"
    "f 1/1 2/2 3/3\nf 1/1 3/5 4/6\n";

// Contract: positions stay the file's `v` lines (4 vertices, welded); the
// corners keep their own vt (vertex 3 is (0.5, 1) in the first triangle and
// (0.6, 1) in the second); Mesh::uvs keeps each vertex's first.
TEST(ObjUvSeam, EveryCornerKeepsItsOwnUv) {
  Result<Mesh> m = parse_obj(kSeamObj, "seam.obj");
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_EQ(m->vertex_count(), 4u);
  ASSERT_EQ(m->corner_uvs.size(), 6u);
  EXPECT_EQ(m->corner_uvs[2], Vec2(0.5f, 1.f));
  EXPECT_EQ(m->corner_uvs[4], Vec2(0.6f, 1.f));
  EXPECT_EQ(m->corner_uvs[5], Vec2(1.f, 1.f));
  EXPECT_EQ(m->uvs[2], Vec2(0.5f, 1.f));
  EXPECT_EQ(corner_uv(*m, 1, 1), Vec2(0.6f, 1.f));
  EXPECT_TRUE(validate_mesh(*m));
}

// Without a seam (each vertex one uv value, even through duplicate vt lines)
// no corner uvs are kept: the mesh is as before.
TEST(ObjUvSeam, NoSeamNoCornerUvs) {
  Result<Mesh> m = parse_obj("v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 1 1\nf 1/1 2/2 3/3\nf 1/1 3/4 2/2\n", "x.obj");
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_TRUE(m->corner_uvs.empty());
}

// Round trip: written back, the seam survives (one vt per distinct corner uv).
TEST(ObjUvSeam, WriteThenReadKeepsTheSeam) {
  Result<Mesh> m = parse_obj(kSeamObj, "seam.obj");
  ASSERT_TRUE(m);
  std::ostringstream s;
  ASSERT_TRUE(write_obj(*m, s));
  Result<Mesh> back = parse_obj(s.str(), "back.obj");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->vertex_count(), 4u);
  EXPECT_EQ(back->corner_uvs, m->corner_uvs);
}

// A corner uv count that is not 3 per triangle is an invalid mesh.
TEST(ObjUvSeam, ValidateChecksTheCornerCount) {
  Result<Mesh> m = parse_obj(kSeamObj, "seam.obj");
  ASSERT_TRUE(m);
  m->corner_uvs.pop_back();
  Result<void> valid = validate_mesh(*m);
  ASSERT_FALSE(valid);
  EXPECT_NE(valid.error().message.find("corner_uvs"), std::string::npos);
}

// replace_obj_positions: only the `v` coordinates change, in the file's units;
// everything else (comments, vt, f, trailing vertex colours) byte for byte.
TEST(ObjUvSeam, ReplacePositionsKeepsEveryOtherLine) {
  const std::string text = "# head\r\nv 1 2 3 0.5 0.5 0.5\r\nvt 0 0\nv  4 5 6\nf 1/1 2/1 1/1\n";
  const std::vector<Vec3> p{Vec3(10, 20, 30), Vec3(40.5f, 50, 60)};
  Result<std::string> out = replace_obj_positions(text, "h.obj", p, Units::cm);
  ASSERT_TRUE(out) << out.error().message;
  EXPECT_EQ(*out, "# head\r\nv 1 2 3 0.5 0.5 0.5\r\nvt 0 0\nv 4.05 5 6\nf 1/1 2/1 1/1\n");
  Result<std::string> bad = replace_obj_positions(text, "h.obj", std::vector<Vec3>{Vec3::Zero()}, Units::mm);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("h.obj"), std::string::npos) << bad.error().message;
}

}  // namespace
}  // namespace palpebra::io
