// Living pupils through the CLI (issue #18 item 5): the state CSV of `animate`
// and `demo` has left_pupil_mm and right_pupil_mm (contract: demo.csv has
// both), in the 2 - 8 mm range (Watson & Yellott 2012); `--light CD_M2` sets the
// light level (a brighter light gives smaller pupils: Moon & Spencer 1944);
// a bad --light is refused naming the option, with no output file.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"

using palpebra::test::cli_scratch;
using palpebra::test::run_cli;
using palpebra::test::slurp;
namespace fs = std::filesystem;

namespace {
const std::string kSpec = std::string(PALPEBRA_TEST_DATA_DIR) + "/behaviour/short.toml";

std::vector<std::vector<std::string>> rows_of(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string c;
    while (std::getline(ls, c, ',')) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

size_t column(const std::vector<std::string>& header, const std::string& name) {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  return header.size();
}

// Mean pupil diameter over the CSV's rows; checks the range on the way.
double mean_pupil(const fs::path& csv) {
  const auto rows = rows_of(slurp(csv));
  EXPECT_GT(rows.size(), 2u);
  if (rows.size() < 2) return 0;
  const size_t l = column(rows[0], "left_pupil_mm"), r = column(rows[0], "right_pupil_mm");
  EXPECT_LT(l, rows[0].size()) << "left_pupil_mm column";
  EXPECT_LT(r, rows[0].size()) << "right_pupil_mm column";
  if (l >= rows[0].size() || r >= rows[0].size()) return 0;
  double sum = 0;
  for (size_t i = 1; i < rows.size(); ++i) {
    const double a = std::stod(rows[i][l]), b = std::stod(rows[i][r]);
    EXPECT_GE(a, 2.0) << i;
    EXPECT_LE(a, 8.0) << i;
    EXPECT_GE(b, 2.0) << i;
    EXPECT_LE(b, 8.0) << i;
    sum += a;
  }
  return sum / double(rows.size() - 1);
}
}  // namespace

// animate --csv: the pupil columns, in range; --light 1000 gives smaller pupils
// than --light 1 (steady 2.4 vs 5.2 mm by the unified formula).
TEST(PupilOptions, AnimateCsvHasPupilsThatFollowLight) {
  const fs::path dir = cli_scratch("pupil_animate_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const char* light : {"1", "1000"}) {
    const auto r = run_cli("animate --head builtin --spec '" + kSpec + "' --light " + light + " --csv '" +
                           (dir / (std::string(light) + ".csv")).string() + "'");
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const double dim = mean_pupil(dir / "1.csv"), bright = mean_pupil(dir / "1000.csv");
  EXPECT_GT(dim, bright + 1.5) << dim << " vs " << bright;
}

// Bad --light values: a clear error naming the option, non-zero exit, no file.
TEST(PupilOptions, BadLightIsRefusedWithNoOutput) {
  const fs::path dir = cli_scratch("pupil_bad_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const char* light : {"-3", "0", "bright", "1e9", "nan"}) {
    const fs::path csv = dir / "x.csv";
    auto r = run_cli("animate --head builtin --spec '" + kSpec + "' --light '" + light + "' --csv '" + csv.string() + "'");
    EXPECT_NE(r.exit_code, 0) << light;
    EXPECT_NE(r.err.find("--light '" + std::string(light) + "': expected a luminance in [1e-06, 1e+06] cd/m^2"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(fs::exists(csv)) << light;
    const fs::path out = dir / ("demo_" + std::string(light));
    r = run_cli("demo --head builtin --no-video --light '" + std::string(light) + "' --out '" + out.string() + "'");
    EXPECT_NE(r.exit_code, 0) << light;
    EXPECT_NE(r.err.find("--light '" + std::string(light) + "'"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out / "demo.csv")) << light;
  }
}

// Contract: demo.csv has a left_pupil_mm and a right_pupil_mm column (values in
// range); --light sets the level there too.
TEST(PupilOptions, DemoCsvHasThePupilColumns) {
  const fs::path dir = cli_scratch("pupil_demo_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const auto r = run_cli("demo --head builtin --no-video --duration 10 --fps 10 --light 20 --out '" + dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double d = mean_pupil(dir / "demo.csv");
  EXPECT_GT(d, 2.0);
  EXPECT_LT(d, 5.0);
}
