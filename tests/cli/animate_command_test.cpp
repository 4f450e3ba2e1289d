// `palpebra animate`: the same spec and seed give the same bytes; the .glb passes
// the Khronos validator and reads back with the right frames and eye rotations;
// Live Link Face export then import reproduces the eyes; bad rows name the line.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_support.hpp"
#include "palpebra/io/gltf_animation.hpp"
#include "palpebra/io/livelink_csv.hpp"

using palpebra::test::cli_scratch;
using palpebra::test::run_cli;
using palpebra::test::slurp;
namespace fs = std::filesystem;

namespace {
const std::string kSpec = std::string(PALPEBRA_TEST_DATA_DIR) + "/behaviour/short.toml";

// Animates the short spec once per process (it is shared by several tests).
const fs::path& animated(const std::string& tag) {
  static std::map<std::string, fs::path> done;
  auto it = done.find(tag);
  if (it != done.end()) return it->second;
  const fs::path dir = cli_scratch("animate_" + tag + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto r = run_cli("animate --spec '" + kSpec + "' --out '" + (dir / "a.glb").string() + "' --csv '" +
                         (dir / "a.csv").string() + "' --livelink-out '" + (dir / "a_livelink.csv").string() + "'");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return done[tag] = dir;
}

std::vector<std::vector<std::string>> csv_rows(const fs::path& p) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream ss(slurp(p));
  for (std::string line; std::getline(ss, line);) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}
}  // namespace

TEST(AnimateCommand, SameSpecAndSeedGiveByteIdenticalGlbAndCsv) {
  const fs::path a = animated("first"), b = animated("second");
  EXPECT_EQ(slurp(a / "a.glb"), slurp(b / "a.glb"));
  EXPECT_EQ(slurp(a / "a.csv"), slurp(b / "a.csv"));
  EXPECT_GT(fs::file_size(a / "a.glb"), 10000u);
}

TEST(AnimateCommand, GlbReadsBackWithTheFramesAndEyeRotations) {
  const fs::path dir = animated("first");
  auto anim = palpebra::io::read_animated_gltf(dir / "a.glb");
  ASSERT_TRUE(anim.ok()) << anim.error().message;
  const auto rows = csv_rows(dir / "a.csv");
  ASSERT_EQ(anim->frame_count, rows.size() - 1);  // 2 s at 30 fps: frames 0..60
  EXPECT_EQ(anim->frame_count, 61u);
  // ARKit-style names where they fit.
  EXPECT_NE(std::find(anim->target_names.begin(), anim->target_names.end(), "eyeBlinkLeft"), anim->target_names.end());
  EXPECT_NE(std::find(anim->target_names.begin(), anim->target_names.end(), "eyeLookUpRight"), anim->target_names.end());
  // The left eye's rotation at each frame points its line of sight at the CSV's yaw/pitch.
  for (size_t f = 0; f < anim->frame_count; f += 7) {
    const palpebra::Vec3 g = anim->eye_rotations[0][f] * palpebra::Vec3::UnitZ();
    const double yaw = std::stod(rows[f + 1][1]), pitch = std::stod(rows[f + 1][2]);
    EXPECT_NEAR(palpebra::rad_to_deg(std::asin(g.y())), pitch, 1e-3) << f;
    EXPECT_NEAR(palpebra::rad_to_deg(std::atan2(g.x(), g.z())), yaw, 1e-3) << f;
  }
}

// The Khronos glTF Validator: 0 errors and 0 warnings.
TEST(AnimateCommand, GlbPassesTheKhronosValidator) {
  const auto v = palpebra::test::validate_gltf(animated("first") / "a.glb");
  if (!v.skip.empty()) GTEST_SKIP() << v.skip;
  ASSERT_EQ(v.exit_code, 0) << v.output;
  const auto j = nlohmann::json::parse(v.report);
  EXPECT_EQ(j["errors"], 0) << v.output;
  EXPECT_EQ(j["warnings"], 0) << v.output;
}

// A clip longer than the morph-basis samples (10 s at 60 fps: 601 frames, 75 of
// them samples, the rest posed in the streaming pass on all cores): the same
// bytes twice, the fit within 0.05 mm RMS and 0.2 mm max, every frame posed once
// when one pass fits.
TEST(AnimateCommand, LongerClipGivesTheSameBytesTwiceAndPosesEachFrameOnce) {
  const fs::path dir = cli_scratch("animate_long_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "long.toml") << "duration_s = 10\nfps = 60\nseed = 3\nmode = \"talking\"\n";
  std::array<std::string, 2> glb, csv, err;
  for (size_t i = 0; i < 2; ++i) {
    const fs::path out = dir / (i == 0 ? "a0" : "a1");
    const auto r = run_cli("animate --spec '" + (dir / "long.toml").string() + "' --out '" + out.string() +
                           ".glb' --csv '" + out.string() + ".csv'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    glb[i] = slurp(out.string() + ".glb");
    csv[i] = slurp(out.string() + ".csv");
    err[i] = r.err;
  }
  EXPECT_EQ(glb[0], glb[1]);
  EXPECT_EQ(csv[0], csv[1]);
  double rms = 1, worst = 1;
  size_t poses = 0, passes = 0;
  const size_t at = err[0].find("fit ");
  ASSERT_NE(at, std::string::npos) << err[0];
  ASSERT_EQ(std::sscanf(err[0].c_str() + at, "fit %lf mm RMS, %lf mm max; %zu poses in %zu pass", &rms, &worst, &poses,
                        &passes), 4)
      << err[0];
  EXPECT_LE(rms, 0.05);
  EXPECT_LE(worst, 0.2);
  EXPECT_GE(poses, 601u);
  if (passes == 1) {
    EXPECT_EQ(poses, 601u);
  }
  auto anim = palpebra::io::read_animated_gltf(dir / "a0.glb");
  ASSERT_TRUE(anim.ok()) << anim.error().message;
  EXPECT_EQ(anim->frame_count, 601u);
  EXPECT_EQ(anim->weights.size(), 601u);
}

// Live Link Face: export, then import through the CLI, reproduces yaw, pitch and blink.
TEST(AnimateCommand, LiveLinkExportThenImportReproducesTheEyes) {
  const fs::path dir = animated("first");
  const fs::path back = cli_scratch("animate_livelink_back_" + std::to_string(::getpid()) + ".csv");
  const auto r = run_cli("animate --livelink '" + (dir / "a_livelink.csv").string() + "' --csv '" + back.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto a = csv_rows(dir / "a.csv"), b = csv_rows(back);
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 1; i < a.size(); ++i)
    for (size_t c : {1u, 2u, 3u, 7u, 8u, 9u})  // yaw, pitch, blink per eye
      EXPECT_NEAR(std::stod(a[i][c]), std::stod(b[i][c]), 1e-4) << "row " << i << " column " << a[0][c];
}

TEST(AnimateCommand, MalformedInputsNameTheLine) {
  const fs::path gaze = cli_scratch("bad_gaze.csv");
  std::ofstream(gaze) << "t_s,yaw_deg,pitch_deg\n0,0,0\n0.1,5\n";
  auto r = run_cli("animate --gaze '" + gaze.string() + "' --csv /tmp/never.csv");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find(gaze.string() + ":3: expected 3 columns"), std::string::npos) << r.err;
  const fs::path spec = cli_scratch("bad_spec.toml");
  std::ofstream(spec) << "duration_s = 2\n[[timeline]]\nt_s = 1\nkind = \"stare\"\n";
  r = run_cli("animate --spec '" + spec.string() + "' --csv /tmp/never.csv");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("timeline[0].kind"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists("/tmp/never.csv"));
  r = run_cli("animate --csv /tmp/never.csv");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("give exactly one of --spec"), std::string::npos);
}
