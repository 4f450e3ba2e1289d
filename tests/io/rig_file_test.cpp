// Rig JSON (palpebra/io/rig_file.hpp): a written rig reads back the same; a rig
// in other units than its mesh is refused with an error that says so.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "io_test_support.hpp"
#include "palpebra/head/builtin_head.hpp"
#include "palpebra/io/rig_file.hpp"

using namespace palpebra;

namespace {
const Head& builtin() {
  static const Head h = make_builtin_head();
  return h;
}
}  // namespace

// Contract: write then read gives the same vertex lists and eyeballs.
TEST(RigFile, WrittenRigReadsBackTheSame) {
  test::TempDir dir("rig_file_round_trip");
  ASSERT_TRUE(io::write_rig_json(dir / "rig.json", builtin().rig, builtin().mesh).ok());
  auto r = io::read_rig_json(dir / "rig.json", builtin().mesh);
  ASSERT_TRUE(r.ok()) << r.error().message;
  for (int s = 0; s < 2; ++s) {
    const EyeRig &a = builtin().rig.eyes[size_t(s)], &b = r->eyes[size_t(s)];
    EXPECT_EQ(a.upper_margin, b.upper_margin);
    EXPECT_EQ(a.lower_margin, b.lower_margin);
    EXPECT_EQ(a.eyeball.vertices, b.eyeball.vertices);
    EXPECT_NEAR((a.eyeball.centre - b.eyeball.centre).norm(), 0, 1e-4);
    EXPECT_FLOAT_EQ(a.eyeball.radius_mm, b.eyeball.radius_mm);
  }
}

// Contract: mixed units. A rig whose numbers are metres says so; a mesh scaled
// away from its rig (read as cm) is refused at the eyeball vertices.
TEST(RigFile, RigAndMeshInDifferentUnitsAreRefusedNamingTheField) {
  test::TempDir dir("rig_file_units");
  ASSERT_TRUE(io::write_rig_json(dir / "rig.json", builtin().rig, builtin().mesh).ok());
  std::ifstream in(dir / "rig.json");
  nlohmann::json j = nlohmann::json::parse(in);
  j["eyes"]["left"]["radius_mm"] = j["eyes"]["left"]["radius_mm"].get<double>() / 1000;
  auto metres = io::parse_rig_json(j.dump(), "m.json", builtin().mesh);
  ASSERT_FALSE(metres.ok());
  EXPECT_NE(metres.error().message.find("m.json: eyes.left.radius_mm: expected a number in [1"), std::string::npos)
      << metres.error().message;
  EXPECT_NE(metres.error().message.find("looks like metres"), std::string::npos) << metres.error().message;

  Mesh cm = builtin().mesh;
  for (Vec3& p : cm.positions) p *= 10;
  auto scaled = io::read_rig_json(dir / "rig.json", cm);
  ASSERT_FALSE(scaled.ok());
  EXPECT_NE(scaled.error().message.find("eyes.left.eyeball_vertices: the eyeball vertices lie"), std::string::npos)
      << scaled.error().message;
  EXPECT_NE(scaled.error().message.find("same units"), std::string::npos) << scaled.error().message;
}
