// The rig file (docs/rig-file.md): what `palpebra rig` writes is what every
// command reads back with --rig, so a head posed from its rig file is posed
// exactly as when it is rigged on the fly, the measured globe profile
// included; rig files written before the profile existed still load (the
// globe is then the sclera sphere joined with the cornea); a malformed profile
// is an error naming the field.
//
// Rig JSON (palpebra/io/rig_file.hpp): a written rig reads back the same; a rig
// in other units than its mesh is refused with an error that says so.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "io_test_support.hpp"
#include "palpebra/auto_rig/auto_rig.hpp"
#include "palpebra/builtin_head/builtin_head.hpp"
#include "palpebra/io/rig_file.hpp"
#include "palpebra/lids/eyelid_engine.hpp"

using namespace palpebra;

namespace {
const Head& builtin() {
  static const Head h = make_builtin_head();
  return h;
}
const HeadRig& auto_rigged() {
  static const HeadRig r = [] {
    auto rig = auto_rig(builtin().mesh);
    return rig.ok() ? *rig : HeadRig{};
  }();
  return r;
}
nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}
void write_json(const std::filesystem::path& p, const nlohmann::json& j) { std::ofstream(p) << j.dump(1); }
}  // namespace

TEST(RigFile, RoundTripKeepsTheMeasuredGlobeAndPosesBitForBit) {
  ASSERT_TRUE(auto_rigged().eyes[0].eyeball.profile.has_value());
  test::TempDir dir("rig_file_round_trip");
  const auto path = dir.path / "head.rig.json";
  ASSERT_TRUE(io::write_rig_json(path, auto_rigged(), builtin().mesh).ok());
  auto back = io::read_rig_json(path, builtin().mesh);
  ASSERT_TRUE(back.ok()) << back.error().message;
  for (int e = 0; e < 2; ++e) {
    const Eyeball &a = auto_rigged().eyes[e].eyeball, &b = back->eyes[e].eyeball;
    EXPECT_EQ(a.centre, b.centre);
    EXPECT_EQ(a.radius_mm, b.radius_mm);
    EXPECT_EQ(a.primary_direction, b.primary_direction);
    EXPECT_EQ(a.optical_axis, b.optical_axis);
    ASSERT_TRUE(b.profile.has_value());
    EXPECT_EQ(a.profile->radius_mm, b.profile->radius_mm);
    EXPECT_EQ(a.vertices, b.vertices);
  }
  const Head on_the_fly{builtin().mesh, auto_rigged()}, from_file{builtin().mesh, *back};
  auto e1 = EyelidEngine::create(on_the_fly, LidMethod::palpebra);
  auto e2 = EyelidEngine::create(from_file, LidMethod::palpebra);
  ASSERT_TRUE(e1.ok()) << e1.error().message;
  ASSERT_TRUE(e2.ok()) << e2.error().message;
  Mesh p1 = builtin().mesh, p2 = builtin().mesh;
  for (const auto& [yaw, pitch, blink] : {std::tuple{0.0, 0.0, 0.0}, {35.0, -20.0, 0.0}, {-30.0, 25.0, 0.6}}) {
    LidState s;
    s.gaze = Gaze::both(yaw, pitch);
    s.blink = {blink, blink};
    e1->pose(s, p1);
    e2->pose(s, p2);
    EXPECT_EQ(p1.positions, p2.positions) << "yaw " << yaw << " pitch " << pitch << " blink " << blink;
  }
}

TEST(RigFile, RigWithoutAProfileLoadsAsSphereAndCornea) {
  test::TempDir dir("rig_file_old");
  const auto path = dir.path / "old.rig.json";
  ASSERT_TRUE(io::write_rig_json(path, auto_rigged(), builtin().mesh).ok());
  nlohmann::json j = read_json(path);
  for (const char* side : {"left", "right"}) {
    ASSERT_TRUE(j["eyes"][side].contains("globe_profile_mm"));
    j["eyes"][side].erase("globe_profile_mm");
    j["eyes"][side].erase("optical_axis");  // older still
  }
  write_json(path, j);
  auto back = io::read_rig_json(path, builtin().mesh);
  ASSERT_TRUE(back.ok()) << back.error().message;
  for (const EyeRig& e : back->eyes) {
    EXPECT_FALSE(e.eyeball.profile.has_value());
    EXPECT_EQ(e.eyeball.optical_axis, e.eyeball.primary_direction);
  }
  EXPECT_TRUE(EyelidEngine::create(Head{builtin().mesh, *back}, LidMethod::palpebra).ok());
}

TEST(RigFile, MalformedProfileIsAnErrorNamingTheField) {
  test::TempDir dir("rig_file_bad_profile");
  const auto path = dir.path / "bad.rig.json";
  ASSERT_TRUE(io::write_rig_json(path, auto_rigged(), builtin().mesh).ok());
  const nlohmann::json good = read_json(path);
  auto expect_error = [&](nlohmann::json j, const std::string& want) {
    write_json(path, j);
    auto r = io::read_rig_json(path, builtin().mesh);
    ASSERT_FALSE(r.ok()) << want;
    EXPECT_NE(r.error().message.find(want), std::string::npos) << r.error().message;
  };
  nlohmann::json j = good;
  j["eyes"]["left"]["globe_profile_mm"].erase(0);
  expect_error(j, "eyes.left.globe_profile_mm: expected an array of 65 radii");
  j = good;
  j["eyes"]["right"]["globe_profile_mm"][3] = "wide";
  expect_error(j, "eyes.right.globe_profile_mm[3]: expected a number");
  j = good;
  j["eyes"]["left"]["globe_profile_mm"][64] = -2.0;
  expect_error(j, "eyes.left.globe_profile_mm[64]: expected a number in [1");
}

// Contract (docs/rig-file.md): the optional visible lid edge rows read back
// as written; given, both rows need at least 3 vertices and must share their
// canthi, else the error names the field.
TEST(RigFile, VisibleEdgeRowsRoundTripAndBadRowsNameTheField) {
  test::TempDir dir("rig_file_visible_edge");
  const auto path = dir.path / "vis.rig.json";
  ASSERT_TRUE(io::write_rig_json(path, auto_rigged(), builtin().mesh).ok());
  nlohmann::json good = read_json(path);
  const nlohmann::json up = good["eyes"]["left"]["upper_margin"], lo = good["eyes"]["left"]["lower_margin"];
  good["eyes"]["left"]["visible_upper"] = up;
  good["eyes"]["left"]["visible_lower"] = lo;
  write_json(path, good);
  auto r = io::read_rig_json(path, builtin().mesh);
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(r->eyes[0].has_visible_margin());
  EXPECT_EQ(r->eyes[0].visible_upper, r->eyes[0].upper_margin);
  EXPECT_FALSE(r->eyes[1].has_visible_margin());
  EXPECT_STREQ(r->eyes[1].visible_margin_loop(), "boundary");
  auto expect_error = [&](nlohmann::json j, const std::string& want) {
    write_json(path, j);
    auto bad = io::read_rig_json(path, builtin().mesh);
    ASSERT_FALSE(bad.ok()) << want;
    EXPECT_NE(bad.error().message.find(want), std::string::npos) << bad.error().message;
  };
  nlohmann::json j = good;
  j["eyes"]["left"].erase("visible_lower");
  expect_error(j, "eyes.left.visible_upper: expected at least 3 vertices on each visible edge row");
  j = good;
  j["eyes"]["left"]["visible_lower"].erase(0);
  expect_error(j, "eyes.left.visible_lower: the visible edge rows must start at the same medial canthus");
}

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
