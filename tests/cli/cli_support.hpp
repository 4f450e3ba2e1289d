// Runs the palpebra executable and captures its exit code, stdout and stderr.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace palpebra::test {

struct CliRun {
  int exit_code = -1;
  std::string out, err;
};

inline std::filesystem::path cli_scratch(const std::string& name) {
  const std::filesystem::path d =
      std::filesystem::temp_directory_path() / ("palpebra_cli_tests_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d / name;
}

// The shipped scanned head (ICT-FaceKit, assets/heads/ict-facekit.glb, metres:
// no --units), the head `--head default` loads, named by its file.
inline const std::filesystem::path kIctHeadFile = std::filesystem::path(PALPEBRA_SOURCE_DIR) / "assets/heads/ict-facekit.glb";

// A path quoted for the shell command line run_cli builds.
// (Appended piecewise: GCC 12 warns a false -Wrestrict on "'" + s + "'", its PR 105651.)
inline std::string shell_quoted(const std::filesystem::path& p) {
  std::string quoted = "'";
  quoted += p.string();
  quoted += '\'';
  return quoted;
}

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `args` is appended to the executable's path as a shell command line.
inline CliRun run_cli(const std::string& args) {
  static int counter = 0;
  const std::filesystem::path err = cli_scratch("stderr_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  const std::string cmd = std::string("'") + PALPEBRA_CLI + "' " + args + " 2>'" + err.string() + "'";
  CliRun r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = slurp(err);
  std::filesystem::remove(err);
  return r;
}

// The Khronos glTF Validator (scripts/validate-gltf.mjs, npm gltf-validator in
// tools/) on one file. `skip` says why it cannot run (empty when it ran);
// `report` is its first output line, a JSON object with "errors" and
// "warnings"; `output` all it printed.
struct GltfValidation {
  std::string skip;
  int exit_code = -1;
  std::string report, output;
};

// PALPEBRA_REQUIRE_GLTF_VALIDATOR=1 (scripts/test.sh, the CI entry, sets it)
// makes a missing validator a test failure instead of a skip.
inline bool gltf_validator_required() {
  const char* e = std::getenv("PALPEBRA_REQUIRE_GLTF_VALIDATOR");
  return e != nullptr && std::string(e) == "1";
}

inline GltfValidation validate_gltf(const std::filesystem::path& file) {
  GltfValidation v;
  const std::filesystem::path src = PALPEBRA_SOURCE_DIR;
  if (!std::filesystem::exists(src / "tools/node_modules/gltf-validator") ||
      std::system("node --version >/dev/null 2>&1") != 0) {
    v.skip = "gltf-validator not installed (scripts/install-deps.sh installs it into tools/)";
    return v;
  }
  const std::string cmd = "node '" + (src / "scripts/validate-gltf.mjs").string() + "' '" + file.string() + "'";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return v;
  std::array<char, 4096> buf;
  for (size_t n; (n = std::fread(buf.data(), 1, buf.size(), p)) > 0;) v.output.append(buf.data(), n);
  const int status = ::pclose(p);
  v.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  v.report = v.output.substr(0, v.output.find('\n'));
  return v;
}

}  // namespace palpebra::test

// In a test: when the validator could not run, fail if it is required
// (PALPEBRA_REQUIRE_GLTF_VALIDATOR=1), else skip, saying why.
#define PALPEBRA_SKIP_OR_FAIL_WITHOUT_VALIDATOR(validation)                                              \
  do {                                                                                                   \
    if (!(validation).skip.empty()) {                                                                    \
      if (::palpebra::test::gltf_validator_required())                                                   \
        FAIL() << (validation).skip << " (required: PALPEBRA_REQUIRE_GLTF_VALIDATOR=1)";                 \
      GTEST_SKIP() << (validation).skip;                                                                 \
    }                                                                                                    \
  } while (0)
