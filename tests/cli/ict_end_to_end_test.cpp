// Issue #7, "proof on a real head": the ICT-FaceKit scan (the shipped .glb) works end
// to end from the command line with no hand edits: `pose` with each of the four
// lid methods, `render`, `animate` and `demo --head`, each exit 0 with sane
// output. The head is rigged once (`palpebra rig --out`) and passed with --rig,
// which keeps the whole test short (rigging on the fly is checked against the
// saved rig in rig_command_test.cpp). Skips only when the shipped file is missing.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_support.hpp"
#include "palpebra/render/image.hpp"

using palpebra::test::cli_scratch;
using palpebra::test::run_cli;
using palpebra::test::shell_quoted;
using palpebra::test::slurp;
namespace fs = std::filesystem;

namespace {
const fs::path& kIct = palpebra::test::kIctHeadFile;
const std::string kSpec = std::string(PALPEBRA_TEST_DATA_DIR) + "/behaviour/short.toml";  // 2 s at 30 fps


// "--head ICT --rig R", the rig written once per process.
const std::string& ict_args() {
  static const std::string args = [] {
    const fs::path rig = cli_scratch("ict_e2e.rig.json");
    const auto r = run_cli("rig " + shell_quoted(kIct) + " --out " + shell_quoted(rig));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.exit_code == 0 ? "--head " + shell_quoted(kIct) + " --rig " + shell_quoted(rig) : std::string();
  }();
  return args;
}

size_t lines_of(const fs::path& p) {
  std::stringstream s(slurp(p));
  size_t n = 0;
  for (std::string line; std::getline(s, line);) n += !line.empty();
  return n;
}
}  // namespace

#define SKIP_WITHOUT_ICT()                                                                                          \
  if (!fs::exists(kIct)) GTEST_SKIP() << "ICT-FaceKit head not found at " << kIct << " (the shipped head is missing)"; \
  ASSERT_FALSE(ict_args().empty()) << "palpebra rig failed on ICT"

// Each method poses the scan: the lids open at rest-like gaze, close at a full
// blink, the calibrated methods reproduce the thesis's 1.8 mm upper-lid rise at
// 15° up (Table 4.2), and the palpebra method keeps the lids out of the globe.
TEST(IctEndToEnd, PoseWithEachMethod) {
  SKIP_WITHOUT_ICT();
  for (const char* method : {"eyeball-only", "waters-linear", "eye-muscle", "palpebra"}) {
    const auto open = run_cli(std::string("pose --method ") + method + " --pitch 15 --json " + ict_args());
    ASSERT_EQ(open.exit_code, 0) << method << "\n" << open.err;
    const auto j = nlohmann::json::parse(open.out);
    EXPECT_EQ(j["method"], method);
    for (const char* eye : {"left", "right"}) {
      const auto& e = j["eyes"][eye];
      for (const char* f : {"upper_lid_mm", "lower_lid_mm", "aperture_mm", "fissure_width_mm", "min_clearance_mm"})
        EXPECT_TRUE(e[f].is_number() && std::isfinite(e[f].get<double>())) << method << " " << eye << "." << f;
      EXPECT_GT(e["aperture_mm"].get<double>(), 5.0) << method << " " << eye;       // an open eye
      EXPECT_GT(e["fissure_width_mm"].get<double>(), 20.0) << method << " " << eye;  // an adult's ~28 mm
      if (std::string(method) != "eyeball-only") {
        EXPECT_NEAR(e["upper_lid_mm"].get<double>(), 1.8, 0.1) << method << " " << eye;
      }
      if (std::string(method) == "palpebra") {
        EXPECT_GE(e["min_clearance_mm"].get<double>(), 0.0) << eye;
      }
    }
    if (std::string(method) == "eyeball-only") continue;  // its lids do not blink
    const auto shut = run_cli(std::string("pose --method ") + method + " --blink 1 --json " + ict_args());
    ASSERT_EQ(shut.exit_code, 0) << method << "\n" << shut.err;
    for (const char* eye : {"left", "right"})
      EXPECT_LT(nlohmann::json::parse(shut.out)["eyes"][eye]["aperture_mm"].get<double>(), 0.5) << method << " " << eye;
  }
}

// A small render: a PNG of the asked size that is not one flat colour.
TEST(IctEndToEnd, RenderSmall) {
  SKIP_WITHOUT_ICT();
  const fs::path png = cli_scratch("ict_e2e.png");
  fs::remove(png);
  const auto r = run_cli("render --method palpebra --pitch -10 --size 320x180 --camera eyes --out " + shell_quoted(png) + " " +
                         ict_args());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto img = palpebra::render::read_png(png);
  ASSERT_TRUE(img.ok()) << img.error().message;
  EXPECT_EQ(img->width, 320);
  EXPECT_EQ(img->height, 180);
  int lo = 255, hi = 0;
  for (uint8_t v : img->pixels) lo = std::min<int>(lo, v), hi = std::max<int>(hi, v);
  EXPECT_GT(hi - lo, 60) << "a flat picture";
}

// A short animation (2 s at 30 fps): a .glb and one state-CSV row per frame.
TEST(IctEndToEnd, AnimateShortSpec) {
  SKIP_WITHOUT_ICT();
  const fs::path glb = cli_scratch("ict_e2e.glb"), csv = cli_scratch("ict_e2e.csv");
  fs::remove(glb), fs::remove(csv);
  const auto r = run_cli("animate --spec '" + kSpec + "' --method eye-muscle --out " + shell_quoted(glb) + " --csv " + shell_quoted(csv) + " " +
                         ict_args());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(glb).substr(0, 4), "glTF");
  EXPECT_GT(fs::file_size(glb), 100000u);
  EXPECT_EQ(lines_of(csv), 61u + 1u) << "header + 61 frames (0 to 2 s at 30 fps)";
}

// `demo --head` on the scan, without the video, at 5 fps (the same 10 s script).
TEST(IctEndToEnd, DemoWithoutVideo) {
  SKIP_WITHOUT_ICT();
  const fs::path dir = cli_scratch("ict_e2e_demo");
  fs::remove_all(dir);
  const auto r = run_cli("demo --no-video --duration 10 --fps 5 --out " + shell_quoted(dir) + " " + ict_args());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(slurp(dir / "demo.glb").substr(0, 4), "glTF");
  EXPECT_EQ(lines_of(dir / "demo.csv"), 51u + 1u) << "header + 51 frames (0 to 10 s at 5 fps)";
  EXPECT_FALSE(fs::exists(dir / "demo.mp4"));
}
