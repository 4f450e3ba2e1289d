// Where the shipped heads are found (palpebra/io/data_dir.hpp, issue #18):
// PALPEBRA_DATA_DIR overrides (its heads/ folder only, and a missing file there
// is an error naming the variable); without it, beside the executable in
// ../share/palpebra/heads (the build tree has the copy the build makes there,
// as the installed tree has its own), then the source tree's assets/heads.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "io_test_support.hpp"
#include "palpebra/io/data_dir.hpp"
#include "palpebra/io/scanned_head.hpp"

using namespace palpebra;
namespace fs = std::filesystem;

namespace {
// Sets PALPEBRA_DATA_DIR for one scope and restores it after.
struct DataDirEnv {
  std::string old;
  bool had = false;
  explicit DataDirEnv(const std::string& value) {
    if (const char* e = std::getenv("PALPEBRA_DATA_DIR")) old = e, had = true;
    ::setenv("PALPEBRA_DATA_DIR", value.c_str(), 1);
  }
  ~DataDirEnv() {
    if (had) ::setenv("PALPEBRA_DATA_DIR", old.c_str(), 1);
    else ::unsetenv("PALPEBRA_DATA_DIR");
  }
};
}  // namespace

TEST(DataDir, BuildTreeFindsTheHeadBesideItsExecutablesThenTheSourceTree) {
  DataDirEnv env("");  // empty: as if unset
  const std::vector<fs::path> dirs = io::heads_dir_candidates();
  ASSERT_EQ(dirs.size(), 2u);
  // test_io lives in build/<preset>/tests: ../share/palpebra/heads is build/<preset>/share/palpebra/heads.
  EXPECT_EQ(fs::weakly_canonical(dirs[0]), fs::weakly_canonical(fs::path(PALPEBRA_BINARY_DIR) / "share/palpebra/heads"));
  EXPECT_EQ(fs::weakly_canonical(dirs[1]), fs::weakly_canonical(fs::path(PALPEBRA_SOURCE_DIR) / "assets/heads"));
  auto found = io::find_shipped_head(std::string(io::kScannedHeadFile));
  ASSERT_TRUE(found.ok()) << found.error().message;
  EXPECT_EQ(fs::weakly_canonical(*found), fs::weakly_canonical(dirs[0] / io::kScannedHeadFile))
      << "the build copies assets/heads beside its executables";
}

TEST(DataDir, EnvironmentVariableOverridesAndAMissingFileThereNamesIt) {
  test::TempDir dir("data_dir_env");
  {
    DataDirEnv env(dir.path.string());
    ASSERT_EQ(io::heads_dir_candidates(), std::vector<fs::path>{dir.path / "heads"});
    auto missing = io::find_shipped_head(std::string(io::kScannedHeadFile));
    ASSERT_FALSE(missing.ok());
    EXPECT_NE(missing.error().message.find("ict-facekit.glb was not found in " + (dir.path / "heads").string()),
              std::string::npos)
        << missing.error().message;
    EXPECT_NE(missing.error().message.find("PALPEBRA_DATA_DIR is set"), std::string::npos) << missing.error().message;
    auto head = io::load_scanned_head();
    ASSERT_FALSE(head.ok());

    fs::create_directories(dir.path / "heads");
    fs::copy_file(fs::path(PALPEBRA_SOURCE_DIR) / "assets/heads/ict-facekit.glb", dir.path / "heads/ict-facekit.glb");
    auto found = io::find_shipped_head(std::string(io::kScannedHeadFile));
    ASSERT_TRUE(found.ok()) << found.error().message;
    EXPECT_EQ(*found, dir.path / "heads/ict-facekit.glb");
    auto loaded = io::load_scanned_head();
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    EXPECT_EQ(loaded->mesh.positions.size(), io::kIctVertexCount);
  }
}
