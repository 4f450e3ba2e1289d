// `palpebra demo` (issue #5's main job), without the video: demo.glb is 10 s of
// the default head (the shipped scanned head, issue #18) at the demo's 30 fps, passes the Khronos validator with 0
// errors and 0 warnings, animates both eye nodes; demo.csv has one row per
// frame; a second run gives the same bytes (deterministic for the fixed seed).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_support.hpp"
#include "short_mode.hpp"
#include "palpebra/io/gltf_animation.hpp"

using palpebra::test::cli_scratch;
using palpebra::test::run_cli;
using palpebra::test::slurp;
namespace fs = std::filesystem;

namespace {
size_t line_count(const std::string& text) {
  size_t n = 0;
  for (char c : text) n += c == '\n';
  return n;
}
}  // namespace

TEST(DemoCommand, TenSecondsOfTheScannedHeadTwiceTheSameAndValid) {
  // 30 fps; 10 fps in the short form (tests/short_mode.hpp): the same ten seconds.
  const size_t fps = palpebra::test::short_mode() ? 10 : 30, frames = 10 * fps + 1;
  const fs::path a = cli_scratch("demo_a"), b = cli_scratch("demo_b");
  fs::remove_all(a);
  fs::remove_all(b);
  for (const fs::path& dir : {a, b}) {
    // --duration 10: the first ten seconds of the 20 s script (issue #18), as this test always took.
    const auto r = run_cli("demo --out '" + dir.string() + "' --no-video --duration 10 --fps " + std::to_string(fps));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("wrote " + (dir / "demo.glb").string()), std::string::npos) << r.out;
    EXPECT_FALSE(fs::exists(dir / "demo.mp4")) << "--no-video";
  }
  // The same bytes twice.
  const std::string glb = slurp(a / "demo.glb"), csv = slurp(a / "demo.csv");
  EXPECT_EQ(glb, slurp(b / "demo.glb"));
  EXPECT_EQ(csv, slurp(b / "demo.csv"));
  // 10 s at fps: frames 0..10 fps, keyed at n/fps.
  auto anim = palpebra::io::read_animated_gltf(a / "demo.glb");
  ASSERT_TRUE(anim.ok()) << anim.error().message;
  EXPECT_EQ(anim->frame_count, frames);
  EXPECT_NEAR(anim->duration_s, 10.0, 1e-5);
  ASSERT_EQ(anim->times_s.size(), frames);
  EXPECT_NEAR(anim->times_s[5 * fps], 5.0, 1e-5);
  EXPECT_EQ(line_count(csv), frames + 1);  // header + one row per frame
  EXPECT_EQ(csv.rfind("t_s,left_yaw_deg,", 0), 0u);
  EXPECT_NE(csv.find("\n10.000000,"), std::string::npos) << "the last row is at 10 s";
  // Both eye nodes are animated: the scripted look around turns each eye by
  // tens of degrees (its line of sight spans > 20 degrees of yaw).
  for (size_t e = 0; e < 2; ++e) {
    ASSERT_EQ(anim->eye_rotations[e].size(), frames) << e;
    double lo = 1e9, hi = -1e9;
    for (const auto& q : anim->eye_rotations[e]) {
      const palpebra::Vec3 g = q * palpebra::Vec3::UnitZ();
      const double yaw = palpebra::rad_to_deg(std::atan2(g.x(), g.z()));
      lo = std::min(lo, yaw);
      hi = std::max(hi, yaw);
    }
    EXPECT_GT(hi - lo, 20.0) << "eye " << e;
  }
  EXPECT_NE(std::find(anim->target_names.begin(), anim->target_names.end(), "eyeBlinkLeft"), anim->target_names.end());
  // Issue #18: the pupil diameter rides in the glTF as the pupil nodes'
  // animated scale (diameter / 4 mm), every frame, equal to demo.csv's
  // left_pupil_mm / right_pupil_mm (to the CSV's printed precision).
  std::istringstream rows(csv);
  std::string header, first;
  std::getline(rows, header);
  std::getline(rows, first);
  auto column = [&](const std::string& name) {
    size_t col = 0, pos = 0;
    for (size_t at = header.find(name); pos < at; ++pos) col += header[pos] == ',';
    std::stringstream cells(first);
    std::string cell;
    for (size_t i = 0; i <= col; ++i) std::getline(cells, cell, ',');
    return std::stod(cell);
  };
  ASSERT_NE(header.find("left_pupil_mm"), std::string::npos);
  for (size_t e = 0; e < 2; ++e) {
    ASSERT_EQ(anim->pupil_mm[e].size(), frames) << "pupil channel of eye " << e;
    for (float d : anim->pupil_mm[e]) {
      EXPECT_GE(d, 2.0f);
      EXPECT_LE(d, 8.0f);
    }
    EXPECT_NEAR(anim->pupil_mm[e][0], column(e == 0 ? "left_pupil_mm" : "right_pupil_mm"), 1e-3) << e;
  }
  // The Khronos glTF Validator: 0 errors and 0 warnings.
  const auto v = palpebra::test::validate_gltf(a / "demo.glb");
  PALPEBRA_SKIP_OR_FAIL_WITHOUT_VALIDATOR(v);
  ASSERT_EQ(v.exit_code, 0) << v.output;
  const auto j = nlohmann::json::parse(v.report);
  EXPECT_EQ(j["errors"], 0) << v.output;
  EXPECT_EQ(j["warnings"], 0) << v.output;
}
