// `palpebra bench --quick --json FILE`: the JSON contract (stable keys), not
// the timings (a benchmark is never a timed unit test).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "cli_support.hpp"

using palpebra::test::cli_scratch;
using palpebra::test::run_cli;
using palpebra::test::slurp;

namespace {

// Contract: cases[].name and cases[].ns_per_frame for every case the issue
// names, on the built-in head (and on ICT when ../shared has it), and
// ratios.{palpebra_vs_memcpy, dense_blendshapes_vs_palpebra, naive_waters_vs_palpebra}.
TEST(BenchCommand, QuickJsonHasTheStableKeysForEveryCase) {
  const auto json_path = cli_scratch("bench_quick.json");
  std::filesystem::remove(json_path);
  const auto r = run_cli("bench --quick --crowd-heads 4 --json '" + json_path.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("ns/frame"), std::string::npos) << "the readable table is on stdout";
  const auto j = nlohmann::json::parse(slurp(json_path));
  ASSERT_TRUE(j.contains("cases") && j["cases"].is_array());
  std::set<std::string> names;
  for (const auto& c : j["cases"]) {
    ASSERT_TRUE(c.contains("name") && c["name"].is_string());
    ASSERT_TRUE(c.contains("ns_per_frame") && c["ns_per_frame"].is_number()) << c["name"];
    EXPECT_GT(c["ns_per_frame"].get<double>(), 0) << c["name"] << ": every case did some work";
    names.insert(c["name"].get<std::string>());
  }
  // The ICT head is the shipped scanned head: every clone has it.
  const std::vector<std::string> heads = {"builtin", "ict"};
  for (const std::string& h : heads)
    for (const char* c : {"waters-linear", "eye-muscle", "palpebra", "dense-blendshapes", "naive-waters", "memcpy-touched"})
      EXPECT_TRUE(names.count(h + "/" + c)) << "missing case " << h << "/" << c;
  EXPECT_TRUE(names.count("builtin/behaviour"));
  ASSERT_TRUE(j.contains("ratios"));
  for (const char* k : {"palpebra_vs_memcpy", "dense_blendshapes_vs_palpebra", "naive_waters_vs_palpebra"}) {
    ASSERT_TRUE(j["ratios"].contains(k)) << k;
    EXPECT_TRUE(j["ratios"][k].is_number()) << k;
  }
  EXPECT_EQ(j["ratios"]["head"], heads.back()) << "the ratios are the ICT head's when it is there";
  EXPECT_TRUE(j["crowd"]["head_frames_per_s"].is_number());
  // The crowd modes are reported apart and labelled: the level of detail
  // names its head, the drive-only mode says it poses no vertex.
  EXPECT_EQ(j["crowd"]["mode"], "pose");
  EXPECT_EQ(j["crowd_lod"]["mode"], "pose");
  EXPECT_EQ(j["crowd_lod"]["head"], "builtin-3mm");
  EXPECT_LT(j["crowd_lod"]["vertices"].get<double>(), j["crowd"]["vertices"].get<double>());
  EXPECT_EQ(j["crowd_drive"]["mode"], "drive");
  EXPECT_TRUE(j["crowd_drive"]["head_frames_per_s"].is_number());
  EXPECT_TRUE(j["behaviour"]["realtime_x"].is_number());
  // `palpebra dataset`'s rate per core, eye crops and faces (issue 22 item 5).
  for (const char* k : {"images_per_s_160x96", "images_per_s_640x480", "hours_for_1m_160x96_one_2_core_machine"}) {
    ASSERT_TRUE(j["dataset"][k].is_number()) << "dataset." << k;
    EXPECT_GT(j["dataset"][k].get<double>(), 0) << "dataset." << k;
  }
  // The soak/jitter case (issue #10: no frame over 10x the median, measured here;
  // the un-prefixed keys are thread CPU time, wall_* wall time).
  for (const char* k : {"frames", "median_ns", "p99_ns", "max_ns", "max_over_median", "wall_max_over_median"})
    EXPECT_TRUE(j["soak_jitter"][k].is_number()) << "soak_jitter." << k;
  EXPECT_TRUE(j["machine"]["cpu"].is_string());
  // Issue #18's render figures: the viewer's per-frame work at fast quality
  // on the scanned head and the demo's frames/s at high with encoding, each
  // with its CPU per frame (steadier than wall time on a shared machine).
  ASSERT_TRUE(j.contains("render"));
  for (const char* k : {"viewer_fps_1280x720", "demo_fps_1920x1080", "viewer_cpu_ms_per_frame", "demo_cpu_ms_per_frame"}) {
    ASSERT_TRUE(j["render"][k].is_number()) << "render." << k;
    EXPECT_GT(j["render"][k].get<double>(), 0) << "render." << k;
  }
  EXPECT_EQ(j["render"]["viewer_head"], "ict");
  // The export of a 5 s clip at 60 fps (frames 0..300): timed, within the
  // morph-basis tolerance (0.05 mm RMS, 0.2 mm max), each frame posed once.
  ASSERT_TRUE(j.contains("export"));
  const auto& e = j["export"];
  EXPECT_EQ(e["frames"], 301);
  EXPECT_GT(e["wall_s"].get<double>(), 0);
  EXPECT_GT(e["cpu_s"].get<double>(), 0);
  EXPECT_LE(e["rms_mm"].get<double>(), 0.05);
  EXPECT_LE(e["max_mm"].get<double>(), 0.2);
  EXPECT_GE(e["targets"].get<int>(), e["named_targets"].get<int>());
  if (e["passes"] == 1) {
    EXPECT_EQ(e["posed_frames"], 301);
  }
  // `palpebra shapes`' 14 eye shapes, timed on every head (built-in and ICT).
  ASSERT_TRUE(j.contains("eye_shapes") && j["eye_shapes"].is_array());
  std::set<std::string> shaped;
  for (const auto& s : j["eye_shapes"]) {
    EXPECT_EQ(s["shapes"], 14);
    EXPECT_GT(s["ms"].get<double>(), 0) << s["head"];
    shaped.insert(s["head"].get<std::string>());
  }
  EXPECT_EQ(shaped, std::set<std::string>(heads.begin(), heads.end()));
  std::filesystem::remove(json_path);
}

// Contract (issue #18): with --no-render both render figures are null, not
// missing and not zero (a script can tell "not measured" from a figure).
TEST(BenchCommand, NoRenderLeavesTheRenderFiguresNull) {
  const auto json_path = cli_scratch("bench_no_render.json");
  std::filesystem::remove(json_path);
  const auto r = run_cli("bench --quick --ict none --no-render --crowd-heads 2 --json '" + json_path.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(json_path));
  ASSERT_TRUE(j.contains("render"));
  EXPECT_TRUE(j["render"].contains("viewer_fps_1280x720") && j["render"]["viewer_fps_1280x720"].is_null());
  EXPECT_TRUE(j["render"].contains("demo_fps_1920x1080") && j["render"]["demo_fps_1920x1080"].is_null());
  std::filesystem::remove(json_path);
}

// Contract: an unwritable --json path is an error naming it; nothing is written.
TEST(BenchCommand, UnwritableJsonPathIsAnErrorNamingIt) {
  const auto dir = cli_scratch("no_such_dir");
  std::filesystem::remove_all(dir);
  const auto r = run_cli("bench --quick --ict none --no-render --crowd-heads 2 --json '" + (dir / "b.json").string() + "'");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("no_such_dir"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "b.json"));
}

// Contract: a missing ICT folder given explicitly is an error naming the file.
TEST(BenchCommand, MissingIctFolderIsAnError) {
  const auto r = run_cli("bench --quick --ict /nonexistent/ict --no-render --crowd-heads 2");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("/nonexistent/ict"), std::string::npos) << r.err;
}

}  // namespace
