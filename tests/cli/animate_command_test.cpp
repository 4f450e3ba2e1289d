// `palpebra animate`: the same spec and seed give the same bytes; the .glb passes
// the Khronos validator and reads back with the right frames and eye rotations;
// Live Link Face export then import reproduces the eyes; bad rows name the line.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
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
  const auto r = run_cli("animate --head builtin --spec '" + kSpec + "' --out '" + (dir / "a.glb").string() + "' --csv '" +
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
  PALPEBRA_SKIP_OR_FAIL_WITHOUT_VALIDATOR(v);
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
    const auto r = run_cli("animate --head builtin --spec '" + (dir / "long.toml").string() + "' --out '" + out.string() +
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

// Live Link Face: export, then import through the CLI (default options but
// --livelink-blink-dip keep), reproduces each frame's time, yaw, pitch and
// blink (within 1e-4 s, 1e-4).
void expect_same_times_and_eyes(const fs::path& exported, const fs::path& imported, const std::string& what) {
  const auto a = csv_rows(exported), b = csv_rows(imported);
  ASSERT_EQ(a.size(), b.size()) << what;
  ASSERT_GT(a.size(), 2u) << what;
  ASSERT_EQ(a[0][0], "t_s");
  for (size_t i = 1; i < a.size(); ++i)
    for (size_t c : {0u, 1u, 2u, 3u, 7u, 8u, 9u})  // time; yaw, pitch, blink per eye
      EXPECT_NEAR(std::stod(a[i][c]), std::stod(b[i][c]), 1e-4) << what << " row " << i << " column " << a[0][c];
}

// The capture is our own exporter's output, not a device's: this checks that
// reader and writer agree (animate_livelink_test.cpp checks the device's
// convention). Read with --livelink-blink-dip keep: the default holds the gaze
// through blinks, which changes it there.
TEST(AnimateCommand, LiveLinkExportThenImportReproducesTheEyes) {
  const fs::path dir = animated("first");
  const fs::path back = cli_scratch("animate_livelink_back_" + std::to_string(::getpid()) + ".csv");
  const auto r = run_cli("animate --head builtin --livelink '" + (dir / "a_livelink.csv").string() + "' --livelink-blink-dip keep --csv '" +
                         back.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  expect_same_times_and_eyes(dir / "a.csv", back, "30 fps");
}

// The round trip keeps the timeline at film, NTSC and 60 fps rates too: the
// export writes timecodes on Live Link Face's 60 fps base with sub-frame
// thousandths, which the import reads at its default --livelink-fps 60. (Our
// own exporter's output again, read back with --livelink-blink-dip keep.)
TEST(AnimateCommand, LiveLinkRoundTripKeepsTheTimesAt24And2997And60Fps) {
  for (const char* fps : {"24", "29.97", "60"}) {
    const fs::path dir = cli_scratch(std::string("animate_rates_") + fps + "_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / "s.toml") << "duration_s = 1.5\nfps = " << fps
                                  << "\nseed = 4\nmode = \"talking\"\nblink_times_s = [0.4]\n";
    auto r = run_cli("animate --head builtin --spec '" + (dir / "s.toml").string() + "' --csv '" + (dir / "a.csv").string() +
                     "' --livelink-out '" + (dir / "a_ll.csv").string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(slurp(dir / "a_ll.csv").find(",-0,"), std::string::npos) << "no negative zeros";
    r = run_cli("animate --head builtin --livelink '" + (dir / "a_ll.csv").string() + "' --livelink-blink-dip keep --csv '" +
                (dir / "b.csv").string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    expect_same_times_and_eyes(dir / "a.csv", dir / "b.csv", std::string(fps) + " fps");
  }
}

// A gaze CSV with uneven sample times (20 intervals of 25 ms, then 10 of 50 ms,
// over 0..1 s; median 25 ms) is resampled onto an even 40 fps grid spanning
// the same 0..1 s: the glb's keyframes, the state CSV's times and the eyes all
// follow the input's own timeline (it used to be keyed at n/40 for the 31
// samples: a 0..0.75 s animation).
TEST(AnimateCommand, UnevenGazeCsvKeepsItsTimelineInTheGlbAndStateCsv) {
  const fs::path dir = cli_scratch("animate_uneven_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    std::ofstream g(dir / "g.csv");
    g << "t_s,yaw_deg,pitch_deg,blink\n";
    auto row = [&](double t) { g << t << ',' << 20 * t << ',' << -10 * t << ",0\n"; };
    for (int i = 0; i <= 20; ++i) row(i * 0.025);
    for (int i = 1; i <= 10; ++i) row(0.5 + i * 0.05);
  }
  const auto r = run_cli("animate --head builtin --gaze '" + (dir / "g.csv").string() + "' --out '" + (dir / "g.glb").string() +
                         "' --csv '" + (dir / "g_state.csv").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("resampled onto 41 frames at 40 fps"), std::string::npos) << r.err;
  auto anim = palpebra::io::read_animated_gltf(dir / "g.glb");
  ASSERT_TRUE(anim.ok()) << anim.error().message;
  ASSERT_EQ(anim->frame_count, 41u);
  EXPECT_NEAR(anim->duration_s, 1.0, 1e-6);
  ASSERT_EQ(anim->times_s.size(), 41u);
  for (size_t k = 0; k < 41; ++k) EXPECT_NEAR(anim->times_s[k], double(k) / 40, 1e-6) << k;
  const auto rows = csv_rows(dir / "g_state.csv");
  ASSERT_EQ(rows.size(), 42u);
  for (size_t k = 0; k < 41; k += 5) {
    const double t = double(k) / 40;
    EXPECT_NEAR(std::stod(rows[k + 1][0]), t, 1e-6) << k;
    EXPECT_NEAR(std::stod(rows[k + 1][1]), 20 * t, 1e-4) << k;  // the ramp, interpolated exactly
    // The glb's left eye at keyframe k looks along that yaw.
    const palpebra::Vec3 g = anim->eye_rotations[0][k] * palpebra::Vec3::UnitZ();
    EXPECT_NEAR(palpebra::rad_to_deg(std::atan2(g.x(), g.z())), 20 * t, 1e-3) << k;
  }
}

// The morph-basis fit tolerance is enforced: one no fit can meet (zero error
// for the nonlinear lid deformation) fails the export with both numbers named,
// a non-zero exit and no file.
TEST(AnimateCommand, AFitMissingTheToleranceFailsAndLeavesNoFile) {
  const fs::path out = cli_scratch("animate_tolerance_" + std::to_string(::getpid()) + ".glb");
  fs::remove(out);
  const auto r = run_cli("animate --head builtin --spec '" + kSpec + "' --out '" + out.string() + "' --fit-rms-mm 0 --fit-max-mm 0");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find(out.string() + ": the morph-target basis misses the fit tolerance: "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("required at most 0.0000 mm RMS and 0.0000 mm max"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  for (const auto& e : fs::directory_iterator(out.parent_path()))
    EXPECT_EQ(e.path().filename().string().find("." + out.filename().string() + ".tmp"), std::string::npos) << e.path();
}

TEST(AnimateCommand, MalformedInputsNameTheLine) {
  const fs::path gaze = cli_scratch("bad_gaze.csv");
  std::ofstream(gaze) << "t_s,yaw_deg,pitch_deg\n0,0,0\n0.1,5\n";
  auto r = run_cli("animate --head builtin --gaze '" + gaze.string() + "' --csv /tmp/never.csv");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find(gaze.string() + ":3: expected 3 columns"), std::string::npos) << r.err;
  const fs::path spec = cli_scratch("bad_spec.toml");
  std::ofstream(spec) << "duration_s = 2\n[[timeline]]\nt_s = 1\nkind = \"stare\"\n";
  r = run_cli("animate --head builtin --spec '" + spec.string() + "' --csv /tmp/never.csv");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find(spec.string() + ":4:8: timeline[0].kind"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists("/tmp/never.csv"));
  r = run_cli("animate --head builtin --csv /tmp/never.csv");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("give exactly one of --spec"), std::string::npos);
}
