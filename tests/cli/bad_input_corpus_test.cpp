// The bad-input corpus (tests/data/bad-inputs/MANIFEST.tsv): every hostile or
// broken file gives a clear error naming the file and the place, a non-zero exit,
// and no output file. In the short form (tests/short_mode.hpp) every third case
// runs, so each kind of loader is still exercised.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_support.hpp"
#include "short_mode.hpp"
#include "palpebra/builtin_head/builtin_head.hpp"
#include "palpebra/io/mesh_file.hpp"
#include "palpebra/io/rig_file.hpp"

namespace fs = std::filesystem;
using palpebra::test::cli_scratch;
using palpebra::test::run_cli;
using palpebra::test::shell_quoted;

namespace {
struct Case {
  std::string command, input, expect;
};

std::vector<Case> manifest() {
  std::vector<Case> cases;
  std::ifstream in(fs::path(PALPEBRA_TEST_DATA_DIR) / "bad-inputs/MANIFEST.tsv");
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::stringstream ss(line);
    Case c;
    std::getline(ss, c.command, '\t');
    std::getline(ss, c.input, '\t');
    std::getline(ss, c.expect, '\t');
    cases.push_back(c);
  }
  return cases;
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t p = 0; (p = s.find(from, p)) != std::string::npos; p += to.size()) s.replace(p, from.size(), to);
  return s;
}
}  // namespace

TEST(BadInputCorpus, EveryCaseGivesItsErrorANonZeroExitAndNoOutput) {
  const auto cases = manifest();
  ASSERT_GE(cases.size(), 20u);
  int n = 0;
  size_t index = 0;
  for (const Case& c : cases) {
    if (palpebra::test::short_mode() && index++ % 3 != 0) continue;
    const fs::path input = fs::path(PALPEBRA_TEST_DATA_DIR) / "bad-inputs" / c.input;
    const fs::path out = cli_scratch("corpus_out_" + std::to_string(n++) + ".out");
    fs::remove(out);
    std::string cmd = replace_all(c.command, "FILE", shell_quoted(input));
    cmd = replace_all(cmd, "OUT", shell_quoted(out));
    const auto r = run_cli(cmd);
    EXPECT_NE(r.exit_code, 0) << cmd;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << cmd << "\nexpected: " << c.expect << "\ngot: " << r.err;
    EXPECT_NE(r.err.find(fs::path(c.input).filename().string()), std::string::npos) << "the error names the file: " << r.err;
    EXPECT_FALSE(fs::exists(out)) << cmd;
    EXPECT_EQ(r.err.find("terminate called"), std::string::npos) << cmd;
  }
}

// The corpus cases that need a whole head: made here from the built-in head.
//  - non-manifold lids: a third triangle on an upper-lid margin edge;
//  - mixed units: the head read as centimetres with a rig made in millimetres.
// Same contract: an error naming the file and the place, non-zero exit, no output.
TEST(BadInputCorpus, NonManifoldLidsAndMixedUnitsOnAWholeHead) {
  const palpebra::Head head = palpebra::make_builtin_head();
  palpebra::Mesh fin = head.mesh;
  const palpebra::EyeRig& e = head.rig.eyes[0];
  const uint32_t a = e.upper_margin[40], b = e.upper_margin[41];
  fin.positions.push_back(fin.positions[a] + palpebra::Vec3(0, 1, 2));
  fin.normals.push_back(palpebra::Vec3::UnitZ());
  if (!fin.uvs.empty()) fin.uvs.push_back(palpebra::Vec2::Zero());
  fin.triangles.push_back({a, b, uint32_t(fin.positions.size() - 1)});
  fin.triangle_part.push_back(fin.triangle_part.front());
  const fs::path fin_path = cli_scratch("non_manifold_lids.glb");
  ASSERT_TRUE(palpebra::io::save_mesh(fin, fin_path).ok());
  const fs::path head_path = cli_scratch("head_mm.obj"), rig_path = cli_scratch("rig_mm.json");
  ASSERT_TRUE(palpebra::io::save_mesh(head.mesh, head_path).ok());
  ASSERT_TRUE(palpebra::io::write_rig_json(rig_path, head.rig, head.mesh).ok());

  struct Generated {
    std::string args, file, expect;
  };
  const Generated cases[] = {
      {"--head '" + fin_path.string() + "'", "non_manifold_lids.glb", "non-manifold lid region around the left eye"},
      {"--head '" + head_path.string() + "' --units cm --rig '" + rig_path.string() + "'", "rig_mm.json",
       "eyes.left.eyeball_vertices: the eyeball vertices lie"},
  };
  int n = 0;
  for (const Generated& c : cases) {
    const fs::path out = cli_scratch("generated_out_" + std::to_string(n++) + ".json");
    fs::remove(out);
    const auto r = run_cli("pose " + c.args + " --out '" + out.string() + "'");
    EXPECT_NE(r.exit_code, 0) << c.args;
    EXPECT_NE(r.err.find(c.file), std::string::npos) << "the error names the file: " << r.err;
    EXPECT_NE(r.err.find(c.expect), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  for (const fs::path& p : {fin_path, head_path, rig_path}) fs::remove(p);
}
