// `palpebra evaluate`: the report's JSON contract (every section's keys with
// measured values), its files (Markdown, PNG figures from the renderer and
// gnuplot), palpebra's zero penetration, the ICT section always present (the
// shipped scanned head's eye shapes, issue #18), and bad input giving an error
// with no partial output.
#include <gtest/gtest.h>

#include <set>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"

using namespace palpebra::test;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {
bool is_png(const fs::path& p) {
  const std::string s = slurp(p);
  return s.size() > 1000 && s.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
}
}  // namespace

TEST(EvaluateCommand, WritesTheReportWithEveryContractKeyAndMeasuredValues) {
  const fs::path out = fs::path(PALPEBRA_BINARY_DIR) / "evaluation";
  const CliRun r = run_cli("evaluate --out '" + out.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"report.md", "report.json", "accuracy.md"}) EXPECT_TRUE(fs::exists(out / f)) << f;
  for (const char* f : {"figures-4-6-to-4-9.png", "aperture.png", "lid-displacement.png", "blink.png",
                        "main-sequence.png", "penetration-heatmap.png", "expressions.png"})
    EXPECT_TRUE(is_png(out / f)) << f;
  EXPECT_FALSE(fs::exists(out / ".evaluate-partial"));
  const json j = json::parse(slurp(out / "report.json"));
  for (const char* k : {"table_4_2", "figures", "scan", "physiology", "penetration"}) ASSERT_TRUE(j.contains(k)) << k;

  // Table 4.2: 8 rows (upper/lower × ±15°, ±7.5°); calibration points met; eq. 3.10 between.
  const json& rows = j["table_4_2"]["rows"];
  ASSERT_EQ(rows.size(), 8u);
  for (const json& row : rows)
    for (const char* m : {"waters-linear", "eye-muscle", "palpebra"}) {
      const double v = row["methods"][m]["measured_mm"].get<double>();
      EXPECT_TRUE(std::isfinite(v));
      EXPECT_NEAR(v, row["reference_mm"].get<double>(), row["between_calibration_points"].get<bool>() ? 0.15 : 0.05)
          << m << " " << row["lid"] << " " << row["gaze_deg"];
    }
  EXPECT_EQ(j["figures"]["labels"].size(), 16u);

  // Expressions: a picture per emotion, each with its measured signature
  // (docs/expressions.md): brows up for surprise, narrowed lids for anger.
  ASSERT_TRUE(j.contains("expressions"));
  ASSERT_EQ(j["expressions"]["emotions"].size(), 6u);
  for (const json& e : j["expressions"]["emotions"]) {
    EXPECT_GE(e["min_clearance_mm"].get<double>(), 0.0) << e["emotion"];
    if (e["emotion"] == "surprise") {
      EXPECT_GT(e["medial_brow_rise_mm"].get<double>(), 5.0);
    }
    if (e["emotion"] == "anger") {
      EXPECT_LT(e["aperture_change_mm"].get<double>(), -1.0);
    }
  }
  EXPECT_NE(slurp(out / "report.md").find("## 6. Expressions around the eyes"), std::string::npos);

  // Scan: by default the shipped scanned head, its eye shapes from its morph targets.
  const json& scan = j["scan"];
  ASSERT_TRUE(scan["present"].get<bool>());
  EXPECT_NE(scan["path"].get<std::string>().find("ict-facekit.glb"), std::string::npos) << scan["path"];
  {
    // All 14 of the kit's eye shapes (issue #17), each with the per-part error.
    ASSERT_EQ(scan["shapes"].size(), 14u);
    std::set<std::string> names;
    for (const json& sh : scan["shapes"]) names.insert(sh["shape"].get<std::string>());
    for (const char* base : {"eyeBlink", "eyeLookUp", "eyeLookDown", "eyeLookIn", "eyeLookOut", "eyeSquint", "eyeWide"})
      for (const char* side : {"_L", "_R"}) EXPECT_EQ(names.count(std::string(base) + side), 1u) << base << side;
    for (const json& sh : scan["shapes"])
      for (const char* m : {"eyeball-only", "waters-linear", "eye-muscle", "palpebra"})
        for (const char* part : {"face", "eyelashes", "eye_socket_and_tear_meshes"}) {
          EXPECT_TRUE(sh["methods"][m]["by_part"][part]["rms_mm"].is_number()) << sh["shape"] << " " << m << " " << part;
          EXPECT_TRUE(sh["methods"][m]["by_part"][part]["max_mm"].is_number()) << sh["shape"] << " " << m << " " << part;
        }
    for (const json& sh : scan["shapes"]) {
      EXPECT_GT(sh["region_vertices"].get<size_t>(), 100u);
      for (const char* m : {"eyeball-only", "waters-linear", "eye-muscle", "palpebra"}) {
        const json& mj = sh["methods"][m];
        EXPECT_GT(mj["rms_mm"].get<double>(), 0.0) << sh["shape"] << " " << m;
        EXPECT_GE(mj["max_mm"].get<double>(), mj["rms_mm"].get<double>());
        if (std::string(m) != "eyeball-only") {
          EXPECT_TRUE(mj["gaze_deg"].is_number());
          // Every method moves toward the scan: below the do-nothing baseline.
          // (Horizontal gaze: the thesis methods' lids do not follow the yaw,
          // so they may only equal it.)
          if (sh["kind"] == "horizontal_gaze")
            EXPECT_LE(mj["rms_mm"].get<double>(), sh["methods"]["eyeball-only"]["rms_mm"].get<double>() + 1e-9);
          else
            EXPECT_LT(mj["rms_mm"].get<double>(), sh["methods"]["eyeball-only"]["rms_mm"].get<double>());
        }
      }
      // The same comparison at one common gaze (person-scaled): reported, and explained where palpebra is not below.
      if (sh["kind"] == "gaze") {
        EXPECT_TRUE(sh["methods"]["palpebra"]["rms_at_person_scaled_gaze_mm"].is_number());
        if (!sh["palpebra_below_thesis_methods_at_person_scaled_gaze"].get<bool>()) {
          EXPECT_NE(scan["at_person_scaled_gaze_note"].get<std::string>().find(sh["shape"].get<std::string>()),
                    std::string::npos);
        }
      }
      // palpebra below both thesis methods, or the report says where and why.
      if (!sh["palpebra_below_thesis_methods"].get<bool>()) {
        EXPECT_TRUE(scan.contains("not_below_why"));
        EXPECT_NE(scan["not_below_why"].get<std::string>().find(sh["shape"].get<std::string>()), std::string::npos);
      }
    }
  }

  // Closed seam and folds (issue #17's contract): closed_seam.<method> with
  // max_gap_mm, max_overhang_mm, max_standoff_mm; folds.<head>.<method> the
  // flipped-triangle count over the 867-pose grid plus the six emotions.
  for (const char* m : {"eyeball-only", "waters-linear", "eye-muscle", "palpebra"}) {
    for (const char* k : {"max_gap_mm", "max_overhang_mm", "max_standoff_mm"}) {
      ASSERT_TRUE(j["closed_seam"][m][k].is_number()) << m << " " << k;
      EXPECT_GE(j["closed_seam"][m][k].get<double>(), 0.0) << m << " " << k;
    }
    for (const char* head : {"builtin", "ict"}) {
      ASSERT_TRUE(j["folds"][head][m]["flipped_triangles"].is_number_integer()) << head << " " << m;
      const size_t emotions = j["folds"][head][m]["emotions"].get<size_t>();
      EXPECT_EQ(j["folds"][head][m]["poses"].get<size_t>(), 867u + emotions) << head << " " << m;
      if (std::string(head) == "builtin") EXPECT_EQ(emotions, 6u) << m;
    }
  }

  // Physiology.
  const json& ph = j["physiology"];
  EXPECT_GT(ph["main_sequence"]["saccades"].get<size_t>(), 10u);
  EXPECT_NEAR(ph["main_sequence"]["duration_fit"]["slope_ms_per_deg"].get<double>(), 2.2, 0.2);
  EXPECT_GT(ph["blink"]["opening_ms"].get<double>(), ph["blink"]["closing_ms"].get<double>());
  EXPECT_TRUE(ph["aperture"]["methods"]["palpebra"]["primary_within_sd"].get<bool>());

  // Penetration: palpebra 0; the grid is 17 × 17 × 3.
  // 3c (issue #19 item 7): `palpebra shapes`' 14 exported shapes for the kit's
  // neutral head against the kit's own, per part, with the file it wrote. The
  // lift (linear blends kept out of the eye) costs accuracy at weight 1, so the
  // exported mean RMS is not below the engine's exact shapes'.
  const json& ex = j["exported_shapes"];
  ASSERT_EQ(ex["shapes"].size(), 14u);
  EXPECT_TRUE(fs::exists(out / ex["file"].get<std::string>()));
  for (const json& sh : ex["shapes"]) {
    EXPECT_GT(sh["region_vertices"].get<size_t>(), 0u) << sh["shape"];
    EXPECT_GT(sh["exported"]["rms_mm"].get<double>(), 0.0) << sh["shape"];
    EXPECT_TRUE(sh["exported"]["by_part"].contains("face")) << sh["shape"];
  }
  EXPECT_GE(ex["mean_rms_mm"]["exported"].get<double>(), ex["mean_rms_mm"]["exact"].get<double>());
  EXPECT_NE(slurp(out / "report.md").find("## 3c. The exported ARKit shapes"), std::string::npos);

  const json& pen = j["penetration"];
  EXPECT_EQ(pen["grid"]["poses_per_method"].get<size_t>(), 867u);
  EXPECT_EQ(pen["methods"]["palpebra"]["max_depth_mm"].get<double>(), 0.0);
  EXPECT_NE(pen["worst_method"].get<std::string>(), "palpebra");

  // The README section is generated from the same numbers.
  const std::string acc = slurp(out / "accuracy.md");
  EXPECT_NE(acc.find("## Accuracy"), std::string::npos);
  char buf[32];
  std::snprintf(buf, sizeof buf, "palpebra %.3f", pen["methods"]["palpebra"]["max_depth_mm"].get<double>());
  EXPECT_NE(acc.find(buf), std::string::npos) << acc;
}

TEST(EvaluateCommand, MissingIctFolderIsAnErrorNamingItAndWritesNothing) {
  const fs::path out = cli_scratch("evaluate_bad_ict");
  fs::remove_all(out);
  const CliRun r = run_cli("evaluate --out '" + out.string() + "' --ict /nonexistent/ict-facekit");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("/nonexistent/ict-facekit"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "report.json"));
}
