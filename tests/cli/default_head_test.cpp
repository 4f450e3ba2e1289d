// Issue #18's contract: the default head is the scanned head. `palpebra info
// --json` with no --head describes the shipped ICT-FaceKit head (the kit's 26,719
// vertices, its eyes found), `--head builtin` the procedural one; the help texts
// say which is which; PALPEBRA_DATA_DIR overrides where the head is found, and a
// folder without it is an error naming the file and the variable.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"

using palpebra::test::cli_scratch;
using palpebra::test::run_cli;
namespace fs = std::filesystem;

TEST(DefaultHead, InfoWithoutHeadDescribesTheScannedHead) {
  const auto r = run_cli("info --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["head"], "default");
  EXPECT_EQ(j["vertices"], 26719);
  EXPECT_TRUE(j.contains("eyes")) << r.out;
  const auto b = run_cli("info --head builtin --json");
  ASSERT_EQ(b.exit_code, 0) << b.err;
  EXPECT_NE(nlohmann::json::parse(b.out)["vertices"], 26719);
}

TEST(DefaultHead, HelpSaysDefaultIsTheScannedHeadAndBuiltinTheProceduralOne) {
  for (const char* cmd : {"pose", "render", "animate", "demo", "calibrate", "info"}) {
    const auto r = run_cli(std::string(cmd) + " --help");
    EXPECT_NE(r.out.find("'default' (the scanned ICT-FaceKit head), 'builtin' (the procedural head)"), std::string::npos)
        << cmd << "\n" << r.out;
  }
}

TEST(DefaultHead, DataDirWithoutTheHeadIsAnErrorNamingTheVariable) {
  const fs::path dir = cli_scratch("empty_data_dir");
  fs::create_directories(dir);
  const fs::path out = cli_scratch("never_posed.obj");
  fs::remove(out);
  ::setenv("PALPEBRA_DATA_DIR", dir.c_str(), 1);
  const auto r = run_cli("pose --out '" + out.string() + "'");
  const auto builtin = run_cli("info --head builtin --json");
  ::unsetenv("PALPEBRA_DATA_DIR");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("ict-facekit.glb was not found in " + (dir / "heads").string()), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("PALPEBRA_DATA_DIR"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
  EXPECT_EQ(builtin.exit_code, 0) << "the built-in head needs no data folder: " << builtin.err;
}
