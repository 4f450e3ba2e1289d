// OBJ reader and writer: the contract of palpebra/io/obj.hpp (welding that keeps
// the file's vertex numbering, parts from usemtl/g, exact float round trip, and
// errors that name the file and line).
#include <gtest/gtest.h>

#include <random>
#include <sstream>

#include "io_test_support.hpp"
#include "palpebra/io/mesh_file.hpp"
#include "palpebra/io/obj.hpp"

namespace palpebra {
namespace {

using test::TempDir;

const std::string kData = std::string(PALPEBRA_TEST_DATA_DIR) + "/obj/";

Result<Mesh> parse(const std::string& text, const io::MeshLoadOptions& o = {}) { return io::parse_obj(text, "t.obj", o); }

TEST(ObjRoundTrip, WriteThenReadKeepsEveryFloatBitForBitAndThePartsWithKinds) {
  const Mesh m = test::make_parts_mesh();
  TempDir dir("obj_round_trip");
  ASSERT_TRUE(io::save_mesh(m, dir / "parts.obj").ok());
  auto back = io::load_mesh(dir / "parts.obj");
  ASSERT_TRUE(back.ok()) << back.error().message;
  // Welded and numbered as written: vertex i is vertex i, triangles identical.
  ASSERT_EQ(back->vertex_count(), m.vertex_count());
  for (size_t v = 0; v < m.vertex_count(); ++v) {
    EXPECT_EQ(back->positions[v], m.positions[v]) << "vertex " << v;
    EXPECT_EQ(back->uvs[v], m.uvs[v]) << "uv " << v;
    EXPECT_LE((back->normals[v] - m.normals[v]).norm(), 1e-6f) << "normal " << v;
  }
  EXPECT_EQ(back->triangles, m.triangles);
  test::expect_same_geometry_per_part(m, *back, 1e-5f);
  // "Widget part" is kind lashes only because the writer recorded it.
  const int w = back->find_part("Widget part");
  ASSERT_GE(w, 0);
  EXPECT_EQ(back->parts[w].kind, PartKind::lashes);
  EXPECT_EQ(dir.files(), std::set<std::string>{"parts.obj"});  // no temporary left behind
}

TEST(ObjReader, QuadsAndNgonsAreFanTriangulatedWithAllCornerForms) {
  auto m = parse(
      "# a quad, a pentagon, mixed corner forms\r\n"
      "mtllib none.mtl\r\n"
      "v 0 0 0\r\nv 1 0 0\r\nv 1 1 0\r\nv 0 1 0\r\nv 0.5 2 0\r\n"
      "vt 0 0\r\nvt 1 0\r\nvt 1 1\r\n"
      "vn 0 0 2\r\n"
      "s 1\r\n"
      "\r\n"
      "f 1/1/1 2/2/1 3/3/1 4//1\r\n"
      "f 4 3 5\r\n"
      "f -5 -4 -3 -2 -1\r\n");
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_EQ(m->vertex_count(), 5u);
  ASSERT_EQ(m->triangle_count(), 2u + 1u + 3u);
  EXPECT_EQ(m->triangles[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(m->triangles[1], (Triangle{0, 2, 3}));
  EXPECT_EQ(m->triangles[3], (Triangle{0, 1, 2}));  // negative indices count back from the last v
  EXPECT_EQ(m->triangles[5], (Triangle{0, 3, 4}));
  // First vt used with a vertex wins; vertex 5 never had one.
  EXPECT_EQ(m->uvs[2], Vec2(1, 1));
  EXPECT_EQ(m->uvs[4], Vec2(0, 0));
  // Vertex 5 has no vn, so normals are recomputed for all: unit +Z for this planar mesh.
  for (const Vec3& n : m->normals) EXPECT_NEAR(n.z(), 1.0f, 1e-6f);
}

TEST(ObjReader, FileNormalsAreKeptAndNormalisedWhenEveryUsedVertexHasOne) {
  auto m = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 3 4\nf 1//1 2//1 3//1\n");
  ASSERT_TRUE(m.ok()) << m.error().message;
  EXPECT_NEAR(m->normals[1].y(), 0.6f, 1e-6f);
  EXPECT_NEAR(m->normals[1].z(), 0.8f, 1e-6f);
}

TEST(ObjReader, UsemtlNamesThePartElseTheGroupAndKindsAreGuessedFromNames) {
  auto m = parse(
      "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
      "f 1 2 3\n"                // no name yet: "default"
      "g EyeLashes_L\nf 1 2 3\n" // group name
      "usemtl M_ScleraLeft\ng other_group\nf 1 2 3\n"  // material wins over group
      "usemtl M_Face\nf 1 2 3\nusemtl M_ScleraLeft\nf 3 2 1\n");  // back to an earlier part
  ASSERT_TRUE(m.ok()) << m.error().message;
  ASSERT_EQ(m->parts.size(), 4u);
  EXPECT_EQ(m->parts[0].name, "default");
  EXPECT_EQ(m->parts[1].name, "EyeLashes_L");
  EXPECT_EQ(m->parts[1].kind, PartKind::lashes);
  EXPECT_EQ(m->parts[2].name, "M_ScleraLeft");
  EXPECT_EQ(m->parts[2].kind, PartKind::sclera);
  EXPECT_EQ(m->parts[3].kind, PartKind::skin);
  EXPECT_EQ(m->triangle_part, (std::vector<uint16_t>{0, 1, 2, 3, 2}));
}

TEST(ObjReader, UnitsOptionConvertsCentimetresAndMetresToMillimetres) {
  const std::string text = "v 1.5 -2 0.25\nv 0 0 0\nv 0 1 0\nf 1 2 3\n";
  auto mm = parse(text);
  auto cm = parse(text, {io::Units::cm});
  auto m = parse(text, {io::Units::m});
  ASSERT_TRUE(mm.ok() && cm.ok() && m.ok());
  EXPECT_EQ(mm->positions[0], Vec3(1.5f, -2, 0.25f));
  EXPECT_EQ(cm->positions[0], Vec3(15, -20, 2.5f));
  EXPECT_EQ(m->positions[0], Vec3(1500, -2000, 250));
}

TEST(ObjWriter, WritesInTheRequestedUnits) {
  Mesh m = test::make_parts_mesh();
  std::ostringstream out;
  ASSERT_TRUE(io::write_obj(m, out, io::Units::cm).ok());
  auto back = parse(out.str(), {io::Units::cm});
  ASSERT_TRUE(back.ok()) << back.error().message;
  for (size_t v = 0; v < m.vertex_count(); ++v) EXPECT_LE((back->positions[v] - m.positions[v]).norm(), 1e-4f);
}

struct BadObj {
  const char* file;
  const char* line;    // ":<line>:" expected in the message, or "" when the error is file-wide
  const char* phrase;  // what the message must say
};

class ObjBadInput : public ::testing::TestWithParam<BadObj> {};

TEST_P(ObjBadInput, ErrorNamesTheFileTheLineAndWhatWasExpected) {
  const BadObj& c = GetParam();
  const std::string path = kData + c.file;
  auto m = io::load_mesh(path);
  ASSERT_FALSE(m.ok()) << c.file << " loaded";
  const std::string& msg = m.error().message;
  EXPECT_EQ(msg.rfind(path + c.line, 0), 0u) << msg;
  EXPECT_NE(msg.find(c.phrase), std::string::npos) << msg;
  EXPECT_NE(msg.find("expected"), std::string::npos) << msg;
}

INSTANTIATE_TEST_SUITE_P(
    HostileFiles, ObjBadInput,
    ::testing::Values(BadObj{"index_zero.obj", ":4:", "index 0"},
                      BadObj{"index_out_of_range.obj", ":5:", "index 30 is out of range: the file has 3 'v' lines"},
                      BadObj{"negative_out_of_range.obj", ":4:", "index -4 is out of range"},
                      BadObj{"too_few_coordinates.obj", ":2:", "too few numbers after 'v': got 2, expected 3"},
                      BadObj{"malformed_number.obj", ":2:", "'0x5' is not a number"},
                      BadObj{"nan_coordinate.obj", ":2:", "'nan' is not finite"},
                      BadObj{"inf_coordinate.obj", ":2:", "'inf' is not finite"},
                      BadObj{"overflow_coordinate.obj", ":2:", "'1e999' is out of range"},
                      BadObj{"two_vertex_face.obj", ":4:", "face with 2 vertices, expected at least 3"},
                      BadObj{"truncated_face.obj", ":4:", "'3/' ends after '/'"},
                      BadObj{"huge_index.obj", ":4:", "is out of range"},
                      BadObj{"vt_out_of_range.obj", ":5:", "vt index 2 is out of range"},
                      BadObj{"no_faces.obj", ": ", "no faces"},
                      BadObj{"embedded_nul.obj", ": ", "does not look like an OBJ file: it contains NUL bytes"},
                      BadObj{"renamed_glb.obj", ": ", "does not look like an OBJ file: it starts with the GLB magic"}));

TEST(ObjReader, MissingFileSaysCannotOpen) {
  auto m = io::load_mesh(kData + "no_such_file.obj");
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().message, kData + "no_such_file.obj: cannot open: No such file");
}

TEST(ObjReader, NulBytesAfterTheFirstBlockAreReportedWithTheirLine) {
  std::string text = std::string(4999, '#') + "\nv 0 0 0\nv 1 0 0\nv 0 1 ";
  text += '\0';
  text += " 0\nf 1 2 3\n";
  auto m = parse(text);
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("t.obj:4:"), std::string::npos) << m.error().message;
  EXPECT_NE(m.error().message.find("\\x00"), std::string::npos) << m.error().message;
}

TEST(ObjReader, NeverCrashesOnRandomMutationsOfAValidFile) {
  // Fuzz-style: random byte edits, truncations and very long lines must give a
  // mesh or an error, never a crash or an exception.
  std::ostringstream valid;
  ASSERT_TRUE(io::write_obj(test::make_parts_mesh(), valid).ok());
  const std::string base = valid.str();
  std::mt19937 rng(12345);
  const char alphabet[] = "0123456789/-+. \n\tvfeE#gusnai\r\0x";
  for (int iter = 0; iter < 2000; ++iter) {
    std::string s = base;
    const int edits = 1 + static_cast<int>(rng() % 8);
    for (int e = 0; e < edits; ++e) {
      const size_t at = rng() % s.size();
      switch (rng() % 4) {
        case 0: s[at] = alphabet[rng() % (sizeof alphabet - 1)]; break;
        case 1: s.erase(at, rng() % 20); break;
        case 2: s.insert(at, std::string(rng() % 3 == 0 ? 100000 : 5, alphabet[rng() % (sizeof alphabet - 1)])); break;
        case 3: s.resize(at); break;
      }
      if (s.empty()) s.push_back('f');
    }
    auto m = parse(s);
    if (m.ok()) EXPECT_EQ(error_message(validate_mesh(*m)), "") << "iteration " << iter;
    else EXPECT_EQ(m.error().message.rfind("t.obj:", 0), 0u) << m.error().message;
  }
}

TEST(ObjWriter, FailingWriteLeavesNoFileBehind) {
  TempDir dir("obj_write_fail");
  const auto target = dir / "missing_folder" / "out.obj";
  auto r = io::save_mesh(test::make_parts_mesh(), target);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find(target.string()), std::string::npos) << r.error().message;
  EXPECT_FALSE(std::filesystem::exists(target));
  EXPECT_TRUE(dir.files().empty());
}

TEST(ObjWriter, InvalidMeshIsRefusedAndTheOldFileStaysUntouched) {
  TempDir dir("obj_write_invalid");
  const auto target = dir / "keep.obj";
  test::write_text(target, "old contents\n");
  Mesh bad = test::make_parts_mesh();
  bad.triangles.push_back({0, 1, 999});
  bad.triangle_part.push_back(0);
  auto r = io::save_mesh(bad, target);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("keep.obj: cannot write OBJ: invalid mesh: triangle 19 refers to vertex 999"),
            std::string::npos)
      << r.error().message;
  std::ifstream in(target);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "old contents");
  EXPECT_EQ(dir.files(), std::set<std::string>{"keep.obj"});
}

}  // namespace
}  // namespace palpebra
