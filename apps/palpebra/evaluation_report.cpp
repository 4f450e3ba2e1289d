// The Markdown report and the README's Accuracy section, generated from the
// report's JSON (so the numbers in prose are the measured ones).
#include "evaluation_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "evaluation_expressions.hpp"
#include "palpebra/lids/lid_method_traits.hpp"

namespace palpebra::cli {

using nlohmann::json;

namespace {
std::string num(const json& v, int decimals = 2, bool sign = false) {
  if (v.is_null()) return "—";
  char buf[64];
  double x = v.get<double>();
  if (std::abs(x) < 0.5 * std::pow(10.0, -decimals)) x = 0.0;  // no "-0.00"
  std::snprintf(buf, sizeof buf, sign ? "%+.*f" : "%.*f", decimals, x);
  return buf;
}

// The methods' names (lid_method_traits.hpp): all, and those whose lids move.
std::vector<const char*> method_names(bool moving_only) {
  std::vector<const char*> names;
  for (const LidMethodTraits& t : kLidMethodTraits)
    if (!moving_only || t.moves_lids()) names.push_back(t.name);
  return names;
}
const std::vector<const char*> kMethods = method_names(false);
const std::vector<const char*> kLidMethods = method_names(true);

void table_4_2_md(std::ostringstream& s, const json& t) {
  s << "## 1. Table 4.2, reproduced\n\n"
    << "Built-in head, calibrated with the `" << t["targets"].get<std::string>()
    << "` targets (Table 4.2's person column); lid margin midpoint displacement (mm, + up) of the "
    << t["eye"].get<std::string>() << " eye.\n\n"
    << "**Comparison used.** " << t["comparison"].get<std::string>() << "\n\n"
    << "| lid | gaze | reference | waters-linear (thesis) | eye-muscle (thesis) | palpebra |\n"
    << "|---|---|---|---|---|---|\n";
  for (const json& r : t["rows"]) {
    s << "| " << r["lid"].get<std::string>() << " | " << num(r["gaze_deg"], 1, true) << "° | "
      << num(r["reference_mm"], 2, true) << (r["between_calibration_points"].get<bool>() ? " (person ×0.5)" : " (person)")
      << " |";
    for (const char* m : kLidMethods) {
      const json& j = r["methods"][m];
      s << " " << num(j["measured_mm"], 2, true);
      if (!j["thesis_mm"].is_null()) s << " (" << num(j["thesis_mm"], 2, true) << (j["thesis_scaled"].get<bool>() ? "*" : "") << ")";
      s << " |";
    }
    s << "\n";
  }
  s << "\n(*) the thesis's ±15° number ×0.5. The ±15° rows are calibration points, so every method meets them "
       "(±0.05 mm); the ±7.5° rows test the interpolation (thesis eq. 3.10).\n\n";
}

void scan_md(std::ostringstream& s, const json& sc) {
  s << "## 3. Against a scanned head (ICT-FaceKit)\n\n";
  if (!sc["present"].get<bool>()) {
    s << "**Skipped:** " << sc["skipped_because"].get<std::string>() << ".\n\n";
    return;
  }
  s << "Head: `" << sc["path"].get<std::string>() << "`, rigged with " << sc["rig"].get<std::string>() << ".\n\n"
    << "**Lid region:** " << sc["lid_region"]["definition"].get<std::string>() << ".\n\n"
    << "**Method:** " << sc["method"].get<std::string>() << "\n\n"
    << "Per-vertex error over the lid region, RMS / max (mm); θ is the gaze found, w the closure found.\n\n"
    << "| shape | region | scan upper / lower (mm) | eyeball-only | waters-linear | eye-muscle | palpebra |\n"
    << "|---|---|---|---|---|---|---|\n";
  for (const json& sh : sc["shapes"]) {
    s << "| " << sh["shape"].get<std::string>() << " | " << sh["region_vertices"].get<size_t>() << " | "
      << num(sh["scan_upper_mm"], 2, true) << " / " << num(sh["scan_lower_mm"], 2, true) << " |";
    for (const char* m : kMethods) {
      const json& j = sh["methods"][m];
      s << " " << num(j["rms_mm"], 3) << " / " << num(j["max_mm"], 2);
      if (std::string(m) != "eyeball-only") {
        if (sh["kind"] == "blink") s << " (w " << num(j["blink"], 2) << ")";
        else if (sh["kind"] == "action_unit") s << " (" << j["action_unit"].get<std::string>() << " " << num(j["intensity"], 2) << ")";
        else if (sh["kind"] == "horizontal_gaze") s << " (yaw " << num(j["yaw_deg"], 1, true) << "°" << (j["gaze_from"].get<std::string>().rfind("none", 0) == 0 ? "‡" : "") << ")";
        else s << " (θ " << num(j["gaze_deg"], 1, true) << "°" << (j["gaze_from"].get<std::string>().rfind("person", 0) == 0 ? "†" : "") << ")";
      }
      s << " |";
    }
    s << "\n";
  }
  s << "\n(†) the error of this method does not depend on θ (its lids move by k·field whatever the eye's rotation), so "
       "θ is the person-scaled angle. (‡) the error of this method does not depend on the yaw (its lids do not follow "
       "horizontal gaze). AU7 / AU5: the intensity of least error for eyeSquint / eyeWide.\n\n";
  const json& nb = sc["palpebra_not_below_thesis_methods"];
  if (nb.empty()) {
    s << "**palpebra's RMS error is below both thesis methods' on every scanned shape.**\n\n";
  } else {
    s << "**palpebra's RMS error is not below both thesis methods' on:";
    for (const json& n : nb) s << " " << n.get<std::string>();
    s << ".**";
    if (sc.contains("not_below_why")) s << " " << sc["not_below_why"].get<std::string>();
    s << "\n\n";
  }
  s << "At one common gaze for every method (the person-scaled angle), RMS (mm):\n\n"
    << "| shape | θ | waters-linear | eye-muscle | palpebra |\n|---|---|---|---|---|\n";
  for (const json& sh : sc["shapes"]) {
    if (sh["kind"] != "gaze") continue;
    const json& m = sh["methods"];
    s << "| " << sh["shape"].get<std::string>() << " | " << num(m["palpebra"]["person_scaled_gaze_deg"], 1, true) << "° | "
      << num(m["waters-linear"]["rms_at_person_scaled_gaze_mm"], 3) << " | " << num(m["eye-muscle"]["rms_at_person_scaled_gaze_mm"], 3)
      << " | " << num(m["palpebra"]["rms_at_person_scaled_gaze_mm"], 3) << " |\n";
  }
  s << "\n";
  if (sc.contains("at_person_scaled_gaze_note")) s << "**" << sc["at_person_scaled_gaze_note"].get<std::string>() << "**\n\n";
}

void physiology_md(std::ostringstream& s, const json& p) {
  s << "## 4. Physiology\n\n![aperture](aperture.png)\n\n"
    << "Aperture at primary gaze and at 40° down (mm) against " << p["aperture"]["reference"]["source"].get<std::string>()
    << ": 9.7 ± 1.2 → 6.4 ± 1.1 mm.\n\n| method | 0° | 40° down | within the SD at both |\n|---|---|---|---|\n";
  for (const json& label : p["sweep_order"]) {
    const json& j = p["aperture"]["methods"][label.get<std::string>()];
    s << "| " << label.get<std::string>() << " | " << num(j["primary_mm"]) << " | " << num(j["down40_mm"]) << " | "
      << ((j["primary_within_sd"].get<bool>() && j["down40_within_sd"].get<bool>()) ? "yes" : "no") << " |\n";
  }
  s << "\n![lid displacement](lid-displacement.png)\n\n";
  const json& b = p["blink"];
  s << "![blink](blink.png)\n\nOne nominal blink at primary gaze (" << b["method"].get<std::string>() << "): closing "
    << num(b["closing_ms"], 1) << " ms, opening " << num(b["opening_ms"], 1) << " ms (ratio "
    << num(b["opening_to_closing_ratio"], 2) << "; " << b["phase_definition"].get<std::string>()
    << "), smallest aperture " << num(b["min_aperture_mm"], 2) << " mm. Reference: " << b["reference"].get<std::string>()
    << ".\n\n";
  const json& m = p["main_sequence"];
  s << "![main sequence](main-sequence.png)\n\n";
  if (m.contains("error")) {
    s << "Main sequence: the simulation failed: " << m["error"].get<std::string>() << "\n\n";
    return;
  }
  s << "Main sequence from " << m["simulated_s"].get<int>() << " s of idle gaze (" << m["mode"].get<std::string>()
    << ", seed " << m["seed"].get<int>() << ", " << m["sample_rate_hz"].get<int>() << " Hz, micro-movements and blinks off): "
    << m["saccades"].get<size_t>() << " saccades; fitted duration D = " << num(m["duration_fit"]["slope_ms_per_deg"], 2)
    << "·A + " << num(m["duration_fit"]["intercept_ms"], 1) << " ms (r² " << num(m["duration_fit"]["r2"], 3)
    << ") against the published 2.2·A + 21 ms; peak velocity within " << num(json(100.0 * m["peak_velocity_rms_relative_error"].get<double>()), 1)
    << " % (RMS) of 473·(1 − e^(−A/7.8)) °/s. Detector: " << m["detector"].get<std::string>() << ".\n\n";
}

void penetration_md(std::ostringstream& s, const json& p) {
  s << "## 5. Penetration\n\n" << "Grid: yaw and pitch −40°…+40° in 5° steps, blink 0, 0.5, 1 ("
    << p["grid"]["poses_per_method"].get<size_t>() << " poses per method), " << p["head"].get<std::string>()
    << " head. " << p["definition"].get<std::string>() << ".\n\n| method | deepest (mm) | poses inside | worst pose (yaw, pitch, blink) |\n|---|---|---|---|\n";
  for (const char* m : kMethods) {
    const json& j = p["methods"][m];
    s << "| " << m << " | " << num(j["max_depth_mm"], 3) << " | " << j["poses_inside"].get<size_t>() << " | ";
    if (j["max_depth_mm"].get<double>() > 0)
      s << num(j["worst"]["yaw_deg"], 0) << "°, " << num(j["worst"]["pitch_deg"], 0) << "°, " << num(j["worst"]["blink"], 1);
    else
      s << "—";
    s << " |\n";
  }
  s << "\n![penetration heat map](penetration-heatmap.png)\n\nHeat map: " << p["worst_method"].get<std::string>()
    << ", the method with the deepest penetration.\n\n";
}
void exported_shapes_md(std::ostringstream& s, const json& r) {
  if (!r.contains("exported_shapes")) return;
  const json& e = r["exported_shapes"];
  s << "## 3c. The exported ARKit shapes (`palpebra shapes`) against the scan\n\n" << e["definition"].get<std::string>()
    << " File: `" << e["file"].get<std::string>() << "`.\n\n"
    << "| shape | kit shape | region | exported RMS / max (mm) | exact RMS / max (mm) | exported by part: face / lashes / socket+tear RMS (mm) |\n"
    << "|---|---|---|---|---|---|\n";
  for (const json& j : e["shapes"]) {
    const json& p = j["exported"]["by_part"];
    s << "| " << j["shape"].get<std::string>() << " | " << j["kit_shape"].get<std::string>() << " | "
      << j["region_vertices"].get<size_t>() << " | " << num(j["exported"]["rms_mm"], 3) << " / "
      << num(j["exported"]["max_mm"], 3) << " | " << num(j["exact"]["rms_mm"], 3) << " / " << num(j["exact"]["max_mm"], 3)
      << " | " << num(p["face"]["rms_mm"], 3) << " / " << num(p["eyelashes"]["rms_mm"], 3) << " / "
      << num(p["eye_socket_and_tear_meshes"]["rms_mm"], 3) << " |\n";
  }
  s << "\nMean RMS over the 14: exported " << num(e["mean_rms_mm"]["exported"], 3) << " mm, exact "
    << num(e["mean_rms_mm"]["exact"], 3) << " mm.\n\n";
}
void seam_md(std::ostringstream& s, const json& r) {
  if (!r.contains("closed_seam")) return;
  s << "## 5b. Closed seam and folds\n\n**Closed seam:** " << r["closed_seam_definition"].get<std::string>()
    << ". Targets: gap ≤ 0.3 mm, overhang ≤ 0.5 mm, standoff ≤ 1.0 mm.\n\n"
    << "| method | head | max gap (mm) | max overhang (mm) | max standoff (mm) |\n|---|---|---|---|---|\n";
  for (const char* m : kMethods) {
    if (!r["closed_seam"].contains(m)) continue;
    for (const auto& [head, v] : r["closed_seam"][m]["by_head"].items())
      s << "| " << m << " | " << head << " | " << num(v["max_gap_mm"], 3) << " | " << num(v["max_overhang_mm"], 3) << " | "
        << num(v["max_standoff_mm"], 3) << " |\n";
  }
  s << "\n**Folds:** " << r["folds_definition"].get<std::string>() << ". Target: 0.\n\n"
    << "| method | head | flipped triangles | poses | worst pose |\n|---|---|---|---|---|\n";
  for (const auto& [head, methods] : r["folds"].items())
    for (const char* m : kMethods) {
      if (!methods.contains(m)) continue;
      const json& v = methods[m];
      s << "| " << m << " | " << head << " | " << v["flipped_triangles"].get<size_t>() << " | " << v["poses"].get<size_t>()
        << " | " << v["worst_pose"].get<std::string>() << " (" << v["worst_pose_flipped"].get<size_t>() << ") |\n";
    }
  s << "\n";
}
}  // namespace

std::string report_markdown(const json& r) {
  std::ostringstream s;
  s << "# palpebra evaluation report\n\nGenerated by `palpebra evaluate` (palpebra " << r["palpebra_version"].get<std::string>()
    << "). Every number below is measured by that run; report.json holds the same values. Method notes: "
       "docs/evaluation.md.\n\n";
  table_4_2_md(s, r["table_4_2"]);
  const json& f = r["figures"];
  s << "## 2. Figs. 4.6–4.9, redone\n\n![figures](" << f["file"].get<std::string>() << ")\n\nRows: gaze "
    << "up 15°, down 15°, up 7.5°, down 7.5° (thesis Figs. 4.6–4.9); columns: the methods; camera `"
    << f["camera"].get<std::string>() << "`, built-in head, thesis targets.\n\n";
  scan_md(s, r["scan"]);
  exported_shapes_md(s, r);
  physiology_md(s, r["physiology"]);
  penetration_md(s, r["penetration"]);
  seam_md(s, r);
  if (r.contains("expressions")) expressions_md(s, r["expressions"]);
  return s.str();
}

std::string accuracy_markdown(const json& r, const std::string& figure) {
  std::ostringstream s;
  s << "## Accuracy\n\nMeasured by `palpebra evaluate --out DIR`, which CI runs with the tests; it writes the full "
       "report (DIR/report.md, DIR/report.json, figures). Method and choices: [docs/evaluation.md](docs/evaluation.md). "
       "This section is generated from that report by `scripts/update-readme-accuracy.sh`.\n\n";
  const json& sc = r["scan"];
  if (sc["present"].get<bool>()) {
    s << "**Against a scanned head** (ICT-FaceKit's " << sc["shapes"].size()
      << " eye shapes, auto-rigged; RMS per-vertex error over the lid region, mm, mean over the shapes):\n\n"
         "| eyeball-only | waters-linear | eye-muscle | palpebra |\n|---|---|---|---|\n|";
    for (const char* m : kMethods) {
      double sum = 0;
      for (const json& sh : sc["shapes"]) sum += sh["methods"][m]["rms_mm"].get<double>();
      s << " " << num(json(sum / double(sc["shapes"].size())), 3) << " |";
    }
    s << "\n\n";
    const json& nb = sc["palpebra_not_below_thesis_methods"];
    if (nb.empty()) s << "palpebra is below both thesis methods on every shape.\n\n";
    else {
      s << "palpebra is not below both thesis methods on:";
      for (const json& sh : sc["shapes"]) {
        if (sh["palpebra_below_thesis_methods"].get<bool>()) continue;
        const json& m = sh["methods"];
        const bool w = m["waters-linear"]["rms_mm"].get<double>() <= m["eye-muscle"]["rms_mm"].get<double>();
        const char* best = w ? "waters-linear" : "eye-muscle";
        s << " " << sh["shape"].get<std::string>() << " (palpebra " << num(m["palpebra"]["rms_mm"], 3) << " vs " << best
          << " " << num(m[best]["rms_mm"], 3) << " mm)";
      }
      s << "; the report says why.\n\n";
    }
    std::string common;
    for (const json& sh : sc["shapes"])
      if (sh.contains("palpebra_below_thesis_methods_at_person_scaled_gaze") &&
          !sh["palpebra_below_thesis_methods_at_person_scaled_gaze"].get<bool>()) {
        const json& m = sh["methods"];
        // Appended piecewise: GCC 12 warns a false -Wrestrict on " " + std::string&& (its PR 105651).
        common += ' ';
        common += sh["shape"].get<std::string>();
        common += " (palpebra ";
        common += num(m["palpebra"]["rms_at_person_scaled_gaze_mm"], 3);
        common += " vs eye-muscle ";
        common += num(m["eye-muscle"]["rms_at_person_scaled_gaze_mm"], 3);
        common += ", waters-linear ";
        common += num(m["waters-linear"]["rms_at_person_scaled_gaze_mm"], 3);
        common += " mm)";
      }
    s << "Each method is fitted at its own best gaze; at one common gaze (the person-scaled angle) palpebra is "
      << (common.empty() ? std::string("also below both on every gaze shape.") : "not below both on:" + common + ".")
      << "\n\n";
  } else {
    s << "The scanned-head comparison was skipped (ICT-FaceKit absent).\n\n";
  }
  s << "**Lid skin inside the eye** (deepest, mm, yaw × pitch ±40°, blink 0/0.5/1):";
  for (const char* m : kMethods) s << " " << m << " " << num(r["penetration"]["methods"][m]["max_depth_mm"], 3) << ";";
  s.seekp(-1, std::ios_base::end);
  s << ".\n\n";
  for (const json& row : r["table_4_2"]["rows"])
    if (row["between_calibration_points"].get<bool>() && row["lid"] == "upper") {
      s << "**Table 4.2 at " << num(row["gaze_deg"], 1, true) << "°** (between calibration points), upper lid: person ×0.5 "
        << num(row["reference_mm"], 2, true) << " mm; waters-linear " << num(row["methods"]["waters-linear"]["measured_mm"], 2, true)
        << ", eye-muscle " << num(row["methods"]["eye-muscle"]["measured_mm"], 2, true) << ", palpebra "
        << num(row["methods"]["palpebra"]["measured_mm"], 2, true) << " mm.\n\n";
    }
  s << "![aperture against gaze](" << figure << ")\n\nPlots: " << r["plotter"].get<std::string>()
    << ", driven as a separate process.\n";
  return s.str();
}

}  // namespace palpebra::cli
