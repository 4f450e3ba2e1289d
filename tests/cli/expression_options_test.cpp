// `--au` and `--emotion` on pose, render and animate (docs/expressions.md):
// the JSON output carries the expression, the lids move by it, and bad values
// give a clear error and a non-zero exit without writing output.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"

using palpebra::test::run_cli;

TEST(ExpressionOptions, PoseJsonCarriesTheExpressionAndAu5WidensTheEye) {
  const auto plain = run_cli("pose --json");
  const auto wide = run_cli("pose --au 1:0.5,5:1 --json");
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
  const auto r = run_cli("pose --au 5L:1 --emotion anger:0.5 --json");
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
      {"pose --au 3:0.5 --json", "unknown AU 3; supported AUs: 1, 2, 4, 5, 6, 7, 9, 43, 45, 46"},
      {"pose --au 5:1.5 --json", "--au: action units, item 1 '5:1.5': expected an intensity in [0, 1]"},
      {"pose --au 5 --json", "expected AU:intensity"},
      {"pose --emotion joy --json", "--emotion: emotion 'joy': unknown emotion; supported: surprise"},
      {"pose --emotion fear:nan --json", "expected an intensity in [0, 1]"},
      {"render --au 5:x --out /tmp/palpebra_expr_never.png", "--au: action units, item 1 '5:x': expected a number"},
  };
  for (const Case& c : cases) {
    const auto r = run_cli(c.args);
    EXPECT_NE(r.exit_code, 0) << c.args;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << c.args << "\n" << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists("/tmp/palpebra_expr_never.png"));
}
