// Loader limits on the command line (docs/limits.md): `--limit NAME=VALUE` on
// every command and PALPEBRA_LIMITS in the environment; past a limit the error
// names the file, the limit and how to raise it, and the exit is non-zero.
#include <gtest/gtest.h>

#include <filesystem>
#include <cstdlib>
#include <fstream>

#include "cli_support.hpp"

using palpebra::test::cli_scratch;
using palpebra::test::run_cli;
using palpebra::test::shell_quoted;

namespace {
std::string quad_obj() {
  const auto p = cli_scratch("limits_quad.obj");
  std::ofstream(p) << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n";
  return shell_quoted(p);
}
}  // namespace

// Contract: --limit after the subcommand lowers a limit; the error says which and how to raise it.
TEST(LimitsCommand, LimitOptionOnACommandStopsTheLoaderWithTheLimitsName) {
  const auto r = run_cli("info --head " + quad_obj() + " --limit vertices=3");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("limits_quad.obj:4: 4 vertices: over the limit vertices=3 (raise it with --limit vertices=N"),
            std::string::npos)
      << r.err;
  const auto ok = run_cli("info --head " + quad_obj() + " --limit vertices=4 --json");
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_NE(ok.out.find("\"vertices\": 4"), std::string::npos) << ok.out;
}

// Contract: PALPEBRA_LIMITS sets limits for every command; --limit wins over it.
TEST(LimitsCommand, EnvironmentSetsLimitsAndTheOptionOverridesIt) {
  ::setenv("PALPEBRA_LIMITS", "triangles=1", 1);
  const auto r = run_cli("info --head " + quad_obj());
  const auto raised = run_cli("info --head " + quad_obj() + " --limit triangles=2");
  ::unsetenv("PALPEBRA_LIMITS");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("over the limit triangles=1"), std::string::npos) << r.err;
  EXPECT_EQ(raised.exit_code, 0) << raised.err;
}

// Contract: an unknown limit (the error lists the names) or a bad value (it says
// how to write one) is a usage error, exit 2.
TEST(LimitsCommand, BadLimitSettingsAreUsageErrors) {
  const std::pair<const char*, const char*> cases[] = {
      {"--limit verts=3", "unknown limit 'verts', expected one of file_bytes, vertices, triangles, csv_rows, nesting_depth, gltf_nodes"},
      {"--limit vertices=many", "'many' is not a whole number >= 0 (write it as 5000000, 5e6, 5M or 512Mi)"}};
  for (const auto& [bad, expect] : cases) {
    const auto r = run_cli(std::string("info --head builtin ") + bad);
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find("--limit"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(expect), std::string::npos) << r.err;
  }
  ::setenv("PALPEBRA_LIMITS", "vertices=x", 1);
  const auto env = run_cli("info --head builtin");
  ::unsetenv("PALPEBRA_LIMITS");
  EXPECT_EQ(env.exit_code, 2);
  EXPECT_NE(env.err.find("PALPEBRA_LIMITS"), std::string::npos) << env.err;
}
