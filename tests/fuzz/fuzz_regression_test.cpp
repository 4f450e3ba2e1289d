// Replays the fuzz targets' inputs through the same code (fuzz/<format>.cpp,
// compiled with PALPEBRA_FUZZ_NO_MAIN) in the normal test suites:
//  - every crash the fuzzers found, kept in tests/data/fuzz-regressions/<format>/,
//    now gives an error or a valid result and meets the target's contracts
//    (errors start with the file's name; meshes valid and finite; ...);
//  - every seed in fuzz/corpus/<format>/ is a valid file and loads, so the
//    fuzzers start from inputs that reach past the first check.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fuzz_support.hpp"

namespace fs = std::filesystem;

namespace {

struct Target {
  const char* format;
  bool (*load)(const uint8_t*, size_t);
};
const Target kTargets[] = {
    {"obj", palpebra::fuzz::load_obj},
    {"gltf", palpebra::fuzz::load_gltf},
    {"rig_json", palpebra::fuzz::load_rig_json},
    {"calibration_json", palpebra::fuzz::load_calibration_json},
    {"calibration_csv", palpebra::fuzz::load_calibration_csv},
    {"behaviour_toml", palpebra::fuzz::load_behaviour_toml},
    {"behaviour_json", palpebra::fuzz::load_behaviour_json},
    {"gaze_csv", palpebra::fuzz::load_gaze_csv},
    {"livelink_csv", palpebra::fuzz::load_livelink_csv},
};

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> out;
  if (fs::is_directory(dir))
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file() && e.path().filename().string()[0] != '.') out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

bool replay(const Target& t, const fs::path& p, std::string& why) {
  const std::string b = bytes_of(p);
  try {
    return t.load(reinterpret_cast<const uint8_t*>(b.data()), b.size());
  } catch (const std::exception& e) {
    why = e.what();
    throw;
  }
}

}  // namespace

// Contract: no input a fuzzer once crashed on breaks a loader's contract again.
TEST(FuzzRegressions, EveryFoundCrashNowLoadsOrGivesANamedError) {
  size_t n = 0;
  for (const Target& t : kTargets)
    for (const fs::path& p : files_in(fs::path(PALPEBRA_TEST_DATA_DIR) / "fuzz-regressions" / t.format)) {
      std::string why;
      EXPECT_NO_THROW(replay(t, p, why)) << t.format << ": " << p << ": " << why;
      ++n;
    }
  RecordProperty("regressions", std::to_string(n));
}

// Contract: each target's seeds are valid inputs of its format and load.
TEST(FuzzRegressions, EverySeedOfEveryTargetLoads) {
  for (const Target& t : kTargets) {
    const auto seeds = files_in(fs::path(PALPEBRA_SOURCE_DIR) / "fuzz/corpus" / t.format);
    EXPECT_FALSE(seeds.empty()) << "no seeds for " << t.format;
    for (const fs::path& p : seeds) {
      std::string why;
      bool loaded = false;
      EXPECT_NO_THROW(loaded = replay(t, p, why)) << p << ": " << why;
      EXPECT_TRUE(loaded) << p << " should load";
    }
  }
}

// Contract: the bad-input corpus files of each format are refused (not loaded)
// by the fuzz targets' loaders too, with errors naming the input.
TEST(FuzzRegressions, BadInputFilesAreRefusedByTheirFormatsLoader) {
  const fs::path data(PALPEBRA_TEST_DATA_DIR);
  const std::vector<std::pair<const char*, std::vector<fs::path>>> cases = {
      {"obj", files_in(data / "obj")},
      {"gltf", files_in(data / "gltf")},
  };
  for (const auto& [format, files] : cases)
    for (const Target& t : kTargets)
      if (std::string(t.format) == format)
        for (const fs::path& p : files) {
          std::string why;
          bool loaded = true;
          EXPECT_NO_THROW(loaded = replay(t, p, why)) << p << ": " << why;
          EXPECT_FALSE(loaded) << p << " is a bad input and should be refused";
        }
}
