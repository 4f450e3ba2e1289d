// `palpebra pose --json`: the output contract, and bad input that must give a
// clear error and a non-zero exit.
#include <gtest/gtest.h>

#include <cmath>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"

using palpebra::test::run_cli;

// Contract: {"method": ..., "eyes": {"left": {...}, "right": {...}}} with the
// documented per-eye fields.
TEST(PoseCommand, JsonHasTheDocumentedShapeForEveryMethod) {
  for (const char* method : {"eyeball-only", "waters-linear", "eye-muscle", "palpebra"}) {
    const auto r = run_cli(std::string("pose --head builtin --method ") + method + " --pitch 15 --yaw -10 --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["method"], method);
    for (const char* eye : {"left", "right"})
      for (const char* f : {"yaw_deg", "pitch_deg", "upper_lid_mm", "lower_lid_mm", "aperture_mm", "fissure_width_mm",
                            "min_clearance_mm"})
        EXPECT_TRUE(j["eyes"][eye][f].is_number()) << method << " " << eye << "." << f;
    EXPECT_DOUBLE_EQ(j["eyes"]["left"]["pitch_deg"].get<double>(), 15.0);
  }
}

// Contract (issue #17): per eye margin_gap_mm {"min", "max"}, overhang_mm,
// standoff_mm and margin_loop ("visible" or "boundary"); at top level
// flipped_triangles. Open at rest: the gap is the open fissure, nothing hangs
// below the seam or stands off, nothing is flipped; closed, the gap is near 0.
TEST(PoseCommand, JsonHasTheSeamAndFoldFields) {
  const auto open = run_cli("pose --json");
  ASSERT_EQ(open.exit_code, 0) << open.err;
  const auto o = nlohmann::json::parse(open.out);
  ASSERT_TRUE(o["flipped_triangles"].is_number_integer());
  EXPECT_EQ(o["flipped_triangles"].get<int>(), 0);
  for (const char* eye : {"left", "right"}) {
    const auto& e = o["eyes"][eye];
    ASSERT_TRUE(e["margin_gap_mm"]["min"].is_number()) << eye;
    ASSERT_TRUE(e["margin_gap_mm"]["max"].is_number()) << eye;
    EXPECT_GT(e["margin_gap_mm"]["min"].get<double>(), 0.0) << eye;
    EXPECT_EQ(e["overhang_mm"].get<double>(), 0.0) << eye;
    EXPECT_NEAR(e["standoff_mm"].get<double>(), 0.0, 1e-4) << eye;  // rest within 1e-4 mm (issue #17)
    const std::string loop = e["margin_loop"].get<std::string>();
    EXPECT_TRUE(loop == "visible" || loop == "boundary") << loop;
  }
  // Closed: the seam target (gap within 0.3 mm) holds on the built-in head;
  // the scanned head's closed gap (0.5-0.7 mm) is measured by evaluate's
  // closed_seam and is not met yet (issue #17).
  const auto closed = run_cli("pose --head builtin --blink 1 --json");
  ASSERT_EQ(closed.exit_code, 0) << closed.err;
  const auto c = nlohmann::json::parse(closed.out);
  EXPECT_LE(c["eyes"]["left"]["margin_gap_mm"]["max"].get<double>(), 0.3);
  EXPECT_GE(c["eyes"]["left"]["margin_gap_mm"]["min"].get<double>(), -0.3);
}

// pose --json says where the brow muscles were placed (brow_line.hpp): on the
// built-in head every landmark is found on the skin (not the formula), from the
// canthi, mirrored left/right, the medial head nearer the midline than the
// tail, and all of them above the eye centres.
TEST(PoseCommand, JsonReportsTheBrowLandmarksAndHowTheyWereFound) {
  const auto r = run_cli("pose --head builtin --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto& b = j["expression"]["brow_landmarks"];
  for (const char* side : {"left", "right"}) {
    ASSERT_TRUE(b[side].is_object()) << side;
    EXPECT_TRUE(b[side]["from_canthi"].get<bool>()) << side;
    for (const char* p : {"medial", "middle", "tail"}) {
      EXPECT_EQ(b[side][p]["source"], "detected") << side << " " << p;
      EXPECT_GT(b[side][p]["face_frame_mm"][1].get<double>(), 5.0) << side << " " << p << " lies above the eye";
    }
    EXPECT_LT(std::abs(b[side]["medial"]["face_frame_mm"][0].get<double>()),
              std::abs(b[side]["tail"]["face_frame_mm"][0].get<double>()));
  }
  EXPECT_NEAR(b["left"]["middle"]["face_frame_mm"][0].get<double>(), -b["right"]["middle"]["face_frame_mm"][0].get<double>(), 0.5);
}

// The thesis calibration through the CLI: the upper lid rises 1.8 mm at 15° up.
TEST(PoseCommand, ThesisCalibrationReproducesTable42ThroughTheCli) {
  const auto r = run_cli("pose --head builtin --method eye-muscle --pitch 15 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["eyes"]["left"]["upper_lid_mm"].get<double>(), 1.8, 0.05);
  EXPECT_NEAR(j["eyes"]["right"]["lower_lid_mm"].get<double>(), 1.2, 0.05);
}

// Gaze beyond the eye's range is clamped, with a warning that says so.
TEST(PoseCommand, GazeBeyondRangeIsClampedWithAWarning) {
  const auto r = run_cli("pose --head builtin --method eyeball-only --pitch 80 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("clamped"), std::string::npos);
  EXPECT_DOUBLE_EQ(nlohmann::json::parse(r.out)["eyes"]["left"]["pitch_deg"].get<double>(), 35.0);
}

TEST(PoseCommand, BadInputGivesAClearErrorAndNonZeroExit) {
  struct Case {
    std::string args, expect;
  } cases[] = {
      {"pose --head builtin --pitch nan --json", "--pitch: expected a finite angle"},
      {"pose --head builtin --yaw inf --json", "--yaw: expected a finite angle"},
      {"pose --head builtin --blink 1.5 --json", "--blink: expected a closure in [0, 1]"},
      {"pose --head builtin --blink -0.1 --json", "--blink: expected a closure in [0, 1]"},
      {"pose --head builtin --method blinky --json", "--method 'blinky': unknown method"},
      {"pose --head builtin --look-at 1,2 --json", "--look-at '1,2': expected three comma-separated numbers"},
      {"pose --head builtin --calibration /nonexistent/c.json --method eye-muscle --json", "/nonexistent/c.json: cannot open"},
      {"pose --head /nonexistent/head.obj --json", "/nonexistent/head.obj"},
  };
  for (const Case& c : cases) {
    const auto r = run_cli(c.args);
    EXPECT_NE(r.exit_code, 0) << c.args;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\n" << r.err;
  }
}

TEST(PoseCommand, MalformedCalibrationFileNamesTheField) {
  const auto path = palpebra::test::cli_scratch("bad_calibration.json");
  std::ofstream(path) << R"({"format":"palpebra-calibration","version":1,"methods":[{"method":"eye-muscle"}]})";
  const auto r = run_cli("pose --head builtin --method eye-muscle --calibration '" + path.string() + "' --json");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("methods[0].left: missing"), std::string::npos) << r.err;
}

// calibrate --out then pose --calibration gives the same lids as on the fly.
TEST(PoseCommand, SavedCalibrationGivesTheSameLidsAsOnTheFly) {
  const auto path = palpebra::test::cli_scratch("thesis_calibration.json");
  const auto c = run_cli("calibrate --head builtin --method eye-muscle --targets thesis --out '" + path.string() + "'");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  const auto a = run_cli("pose --head builtin --method eye-muscle --pitch -7.5 --json");
  const auto b = run_cli("pose --head builtin --method eye-muscle --pitch -7.5 --calibration '" + path.string() + "' --json");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_EQ(nlohmann::json::parse(a.out)["eyes"], nlohmann::json::parse(b.out)["eyes"]);
}

// Writing the posed head: OBJ, and nothing left behind when the folder is missing.
TEST(PoseCommand, WritesThePosedHeadAndNoPartialFileOnFailure) {
  const auto out = palpebra::test::cli_scratch("posed.obj");
  std::filesystem::remove(out);
  const auto r = run_cli("pose --head builtin --pitch -20 --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(std::filesystem::file_size(out), 1000000u);
  const auto bad = run_cli("pose --head builtin --pitch -20 --out /nonexistent-dir/posed.obj");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_FALSE(std::filesystem::exists("/nonexistent-dir/posed.obj"));
}
