// `--au` and `--emotion` on pose, render and animate (docs/expressions.md):
// the JSON output carries the expression, the lids move by it, and bad values
// give a clear error and a non-zero exit without writing output.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sys/wait.h>
#include <filesystem>
#include <unistd.h>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "palpebra/io/gltf_animation.hpp"

using palpebra::test::run_cli;
namespace fs = std::filesystem;

TEST(ExpressionOptions, PoseJsonCarriesTheExpressionAndAu5WidensTheEye) {
  const auto plain = run_cli("pose --head builtin --json");
  const auto wide = run_cli("pose --head builtin --au 1:0.5,5:1 --json");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  ASSERT_EQ(wide.exit_code, 0) << wide.err;
  const auto p = nlohmann::json::parse(plain.out), w = nlohmann::json::parse(wide.out);
  EXPECT_EQ(w["expression"]["text"], "1:0.5,5:1");
  EXPECT_DOUBLE_EQ(w["expression"]["action_units"]["AU5"]["left"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(w["expression"]["action_units"]["AU1"]["right"].get<double>(), 0.5);
  EXPECT_EQ(p["expression"]["text"], "");
  const double rise = w["eyes"]["left"]["upper_lid_mm"].get<double>() - p["eyes"]["left"]["upper_lid_mm"].get<double>();
  EXPECT_GT(rise, 2.0);
  EXPECT_LT(rise, 4.0);
}

TEST(ExpressionOptions, PerSideAndEmotion) {
  const auto r = run_cli("pose --head builtin --au 5L:1 --emotion anger:0.5 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_DOUBLE_EQ(j["expression"]["action_units"]["AU4"]["left"].get<double>(), 0.5);
  EXPECT_GT(j["expression"]["action_units"]["AU5"]["left"].get<double>(),
            j["expression"]["action_units"]["AU5"]["right"].get<double>());
}

TEST(ExpressionOptions, BadValuesAreClearErrors) {
  struct Case {
    std::string args, expect;
  } cases[] = {
      {"pose --head builtin --au 3:0.5 --json", "unknown AU 3; supported AUs: 1, 2, 4, 5, 6, 7, 9, 43, 45, 46"},
      {"pose --head builtin --au 5:1.5 --json", "--au: action units, item 1 '5:1.5': expected an intensity in [0, 1]"},
      {"pose --head builtin --au 5 --json", "expected AU:intensity"},
      {"pose --head builtin --emotion joy --json", "--emotion: emotion 'joy': unknown emotion; supported: surprise"},
      {"pose --head builtin --emotion fear:nan --json", "expected an intensity in [0, 1]"},
      {"render --head builtin --au 5:x --out /tmp/palpebra_expr_never.png", "--au: action units, item 1 '5:x': expected a number"},
  };
  for (const Case& c : cases) {
    const auto r = run_cli(c.args);
    EXPECT_NE(r.exit_code, 0) << c.args;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\n" << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists("/tmp/palpebra_expr_never.png"));
}

// The glTF export carries the expression targets with ARKit-style names, and
// their weights follow the schedule: browInnerUp (AU1) high during the
// surprise and back to ~0 after; eyeSquintRight (AU7R) rises with the squint.
TEST(ExpressionOptions, AnimatedGlbHasNamedExpressionTargetsWithAnimatedWeights) {
  const std::string spec = std::string(PALPEBRA_TEST_DATA_DIR) + "/behaviour/expressions.toml";
  const fs::path glb = palpebra::test::cli_scratch("expr_" + std::to_string(::getpid()) + ".glb");
  const auto r = run_cli("animate --head builtin --spec '" + spec + "' --out '" + glb.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto anim = palpebra::io::read_animated_gltf(glb);
  ASSERT_TRUE(anim.ok()) << anim.error().message;
  auto index = [&](const std::string& n) {
    auto it = std::find(anim->target_names.begin(), anim->target_names.end(), n);
    EXPECT_NE(it, anim->target_names.end()) << n;
    return size_t(it - anim->target_names.begin());
  };
  for (const char* n : {"browInnerUp", "browDownLeft", "browDownRight", "browOuterUpLeft", "browOuterUpRight",
                        "eyeWideLeft", "eyeWideRight", "eyeSquintLeft", "eyeSquintRight", "cheekSquintLeft",
                        "cheekSquintRight", "noseSneerLeft", "noseSneerRight", "eyeBlinkLeft"})
    index(n);
  ASSERT_EQ(anim->frame_count, 31u);
  const size_t inner = index("browInnerUp"), wide = index("eyeWideLeft"), squint = index("eyeSquintRight");
  EXPECT_NEAR(anim->weights[0][inner], 0.0, 0.05);
  EXPECT_NEAR(anim->weights[10][inner], 0.9, 0.1);  // t = 0.5 s: surprise at its apex
  EXPECT_NEAR(anim->weights[10][wide], 0.9, 0.1);
  EXPECT_NEAR(anim->weights[30][squint], 0.8, 0.1);  // t = 1.5 s: the squint held
  EXPECT_NEAR(anim->weights[30][inner], 0.0, 0.1);

  // The Khronos glTF Validator: 0 errors and 0 warnings.
  const auto v = palpebra::test::validate_gltf(glb);
  PALPEBRA_SKIP_OR_FAIL_WITHOUT_VALIDATOR(v);
  ASSERT_EQ(v.exit_code, 0) << v.output;
  const auto j = nlohmann::json::parse(v.report);
  EXPECT_EQ(j["errors"], 0) << v.output;
  EXPECT_EQ(j["warnings"], 0) << v.output;
}

// `animate --au` holds the expression over the whole clip: every frame's upper
// lid sits 2-4 mm above the same frame without it (AU5 shifts the gaze-driven
// lid), the state CSV's AU columns say so, and a bad --emotion writes nothing.
TEST(ExpressionOptions, AnimateHoldsTheExpressionOverTheClip) {
  const std::string spec = std::string(PALPEBRA_TEST_DATA_DIR) + "/behaviour/short.toml";
  const fs::path a = palpebra::test::cli_scratch("expr_plain_" + std::to_string(::getpid()) + ".csv");
  const fs::path b = palpebra::test::cli_scratch("expr_wide_" + std::to_string(::getpid()) + ".csv");
  ASSERT_EQ(run_cli("animate --head builtin --spec '" + spec + "' --csv '" + a.string() + "'").exit_code, 0);
  ASSERT_EQ(run_cli("animate --head builtin --spec '" + spec + "' --au 5:1 --csv '" + b.string() + "'").exit_code, 0);
  auto rows = [](const fs::path& p) {
    std::vector<std::vector<std::string>> out;
    std::stringstream ss(palpebra::test::slurp(p));
    for (std::string line; std::getline(ss, line);) {
      std::vector<std::string> cells;
      std::stringstream ls(line);
      for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
      out.push_back(cells);
    }
    return out;
  };
  const auto ra = rows(a), rb = rows(b);
  ASSERT_EQ(ra.size(), rb.size());
  ASSERT_GT(ra.size(), 10u);
  ASSERT_EQ(ra[0][4], "left_upper_lid_mm");
  for (size_t i = 1; i < ra.size(); ++i) {
    if (std::stod(ra[i][3]) > 0) continue;  // blinking frames close from wherever the lid is
    const double rise = std::stod(rb[i][4]) - std::stod(ra[i][4]);
    EXPECT_GT(rise, 2.0) << "row " << i;
    EXPECT_LT(rise, 4.0) << "row " << i;
  }
  // The state CSV carries the frame's action units per side (state_csv.hpp):
  // AU5 at 1 on both sides with --au 5:1, every AU at 0 without it.
  const auto col = [&](const std::string& name) {
    const auto it = std::find(ra[0].begin(), ra[0].end(), name);
    return it == ra[0].end() ? size_t(0) : size_t(it - ra[0].begin());
  };
  ASSERT_EQ(rb[0], ra[0]);
  ASSERT_NE(col("left_au5"), 0u);
  ASSERT_NE(col("right_au46"), 0u);
  EXPECT_EQ(ra[0].back(), "events");
  EXPECT_EQ(col("right_au1"), col("left_au1") + 10);  // ten AUs per side
  for (size_t i = 1; i < ra.size(); ++i) {
    EXPECT_DOUBLE_EQ(std::stod(rb[i][col("left_au5")]), 1.0) << "row " << i;
    EXPECT_DOUBLE_EQ(std::stod(rb[i][col("right_au5")]), 1.0) << "row " << i;
    EXPECT_DOUBLE_EQ(std::stod(rb[i][col("left_au7")]), 0.0) << "row " << i;
    EXPECT_DOUBLE_EQ(std::stod(ra[i][col("left_au5")]), 0.0) << "row " << i;
  }
  const fs::path c = palpebra::test::cli_scratch("expr_bad_" + std::to_string(::getpid()) + ".csv");
  const auto bad = run_cli("animate --head builtin --spec '" + spec + "' --emotion joy --csv '" + c.string() + "'");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_NE(bad.err.find("--emotion: emotion 'joy': unknown emotion"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(c));
}

// `animate --emotion` (valid): the state CSV carries the emotion's action units
// in every frame (anger = AU4 1, AU5 0.4, AU7 1; docs/expressions.md), and the
// glb carries the expression targets with weights that hold the emotion
// (browDown near 1, eyeSquint about 1, browInnerUp and noseSneer near 0) and passes
// the Khronos glTF Validator.
TEST(ExpressionOptions, AnimateEmotionWritesItsActionUnitsAndExpressionTargets) {
  const std::string spec = std::string(PALPEBRA_TEST_DATA_DIR) + "/behaviour/short.toml";
  const fs::path csv = palpebra::test::cli_scratch("expr_anger_" + std::to_string(::getpid()) + ".csv");
  const fs::path glb = palpebra::test::cli_scratch("expr_anger_" + std::to_string(::getpid()) + ".glb");
  const auto r = run_cli("animate --head builtin --spec '" + spec + "' --emotion anger --csv '" + csv.string() + "' --out '" +
                         glb.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::vector<std::vector<std::string>> rows;
  {
    std::stringstream ss(palpebra::test::slurp(csv));
    for (std::string line; std::getline(ss, line);) {
      std::vector<std::string> cells;
      std::stringstream ls(line);
      for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
      rows.push_back(cells);
    }
  }
  ASSERT_GT(rows.size(), 10u);
  const auto col = [&](const std::string& name) {
    const auto it = std::find(rows[0].begin(), rows[0].end(), name);
    EXPECT_NE(it, rows[0].end()) << name;
    return size_t(it - rows[0].begin());
  };
  for (size_t i = 1; i < rows.size(); ++i)
    for (const char* side : {"left", "right"}) {
      const std::string s = side;
      EXPECT_DOUBLE_EQ(std::stod(rows[i][col(s + "_au4")]), 1.0) << "row " << i;
      EXPECT_DOUBLE_EQ(std::stod(rows[i][col(s + "_au5")]), 0.4) << "row " << i;
      EXPECT_DOUBLE_EQ(std::stod(rows[i][col(s + "_au7")]), 1.0) << "row " << i;
      EXPECT_DOUBLE_EQ(std::stod(rows[i][col(s + "_au1")]), 0.0) << "row " << i;
    }

  auto anim = palpebra::io::read_animated_gltf(glb);
  ASSERT_TRUE(anim.ok()) << anim.error().message;
  auto index = [&](const std::string& n) {
    auto it = std::find(anim->target_names.begin(), anim->target_names.end(), n);
    EXPECT_NE(it, anim->target_names.end()) << n;
    return size_t(it - anim->target_names.begin());
  };
  ASSERT_EQ(anim->frame_count, rows.size() - 1);
  for (size_t f : {size_t(0), size_t(15), anim->frame_count - 1}) {
    // The skin targets add linearly: browDown is held at 1. The lid targets
    // share the lid with the gaze targets, so the fit trades between them
    // where the gaze looks away (up to 1.2 at the clip's end, looking down):
    // eyeSquint stays clearly on.
    for (const char* n : {"browDownLeft", "browDownRight"})
      EXPECT_NEAR(anim->weights[f][index(n)], 1.0, 0.15) << n << " frame " << f;
    for (const char* n : {"eyeSquintLeft", "eyeSquintRight"})
      EXPECT_NEAR(anim->weights[f][index(n)], 1.0, 0.35) << n << " frame " << f;
    for (const char* n : {"browInnerUp", "noseSneerLeft", "cheekSquintRight"})
      EXPECT_NEAR(anim->weights[f][index(n)], 0.0, 0.15) << n << " frame " << f;
  }

  const auto v = palpebra::test::validate_gltf(glb);
  if (!v.skip.empty()) GTEST_SKIP() << v.skip;
  ASSERT_EQ(v.exit_code, 0) << v.output;
  const auto j = nlohmann::json::parse(v.report);
  EXPECT_EQ(j["errors"], 0) << v.output;
  EXPECT_EQ(j["warnings"], 0) << v.output;
}
