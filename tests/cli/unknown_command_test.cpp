// Contract (issue #16): a word that is not a palpebra command is named in the
// error, with the list of the commands, and the exit is non-zero; no command
// at all still asks for one.
#include <gtest/gtest.h>

#include "cli_support.hpp"

namespace palpebra::test {
namespace {

TEST(UnknownCommand, IsNamedWithTheListOfCommands) {
  const CliRun r = run_cli("frobnicate --json");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("unknown command 'frobnicate'"), std::string::npos) << r.err;
  for (const char* command :
       {"info", "pose", "rig", "calibrate", "render", "animate", "demo", "evaluate", "bench", "dataset", "shapes"})
    EXPECT_NE(r.err.find(command), std::string::npos) << command << " is not listed in: " << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(UnknownCommand, LimitValueBeforeTheCommandIsNotTakenForACommand) {
  // `--limit NAME=VALUE` may come before the subcommand; its value is not a command.
  const CliRun r = run_cli("--limit vertices=5e6 info --head builtin --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"vertices\""), std::string::npos) << r.out;
}

TEST(UnknownCommand, NoCommandStillAsksForOne) {
  const CliRun r = run_cli("");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("subcommand is required"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace palpebra::test
