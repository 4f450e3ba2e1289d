#include "evaluation_sections.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "palpebra/behaviour/behaviour_engine.hpp"
#include "palpebra/evaluation/scan_fit.hpp"
#include "evaluation_seam.hpp"
#include "palpebra/evaluation/vertex_error.hpp"
#include "palpebra/auto_rig/auto_rig.hpp"
#include "palpebra/builtin_head/builtin_head.hpp"
#include "palpebra/io/mesh_file.hpp"
#include "palpebra/io/scanned_head.hpp"
#include "palpebra/lids/lid_method_traits.hpp"

namespace palpebra::cli {

using nlohmann::json;

namespace {
// Rounded for the report: 0.001 mm is far below any difference discussed.
double r3(double v) { return std::round(v * 1000.0) / 1000.0; }
double r2(double v) { return std::round(v * 100.0) / 100.0; }
}  // namespace

const std::vector<LidMethod>& evaluated_methods() {
  static const std::vector<LidMethod> m{LidMethod::eyeball_only, LidMethod::waters_linear, LidMethod::eye_muscle,
                                        LidMethod::palpebra};
  return m;
}

const EyelidEngine& BuiltinSetup::engine(LidMethod m) const {
  for (const EyelidEngine& e : engines)
    if (e.method() == m) return e;
  return engines.front();
}

Result<BuiltinSetup> make_builtin_setup() {
  BuiltinSetup s;
  s.head = std::make_unique<Head>(make_builtin_head());
  for (LidMethod m : evaluated_methods()) {
    Calibration cal;
    if (m != LidMethod::eyeball_only) {
      Result<Calibration> c = calibrate(*s.head, m, thesis_targets());
      if (!c) return Error{"built-in head: " + c.error().message};
      cal = std::move(*c);
    }
    Result<EyelidEngine> e = EyelidEngine::create(*s.head, m, cal);
    if (!e) return Error{"built-in head: " + e.error().message};
    s.engines.push_back(std::move(*e));
  }
  return s;
}

// ---------------------------------------------------------------- Table 4.2

namespace {
struct ThesisRow {
  const char* lid;
  double gaze;
  double person, waters, eye_muscle;  // Table 4.2's columns (mm)
};
// thesis-model.md, Table 4.2 (person | Waters linear | eye muscle model).
constexpr ThesisRow kTable42[] = {
    {"upper", 15, 1.8, 2.1, 1.9},
    {"upper", -15, -2.9, -3.0, -3.0},
    {"lower", 15, 1.2, 0.8, 1.0},
    {"lower", -15, -1.5, -1.4, -1.4},
};
}  // namespace

json table_4_2_section(const BuiltinSetup& s) {
  json sec;
  sec["head"] = "built-in";
  sec["targets"] = "thesis";
  sec["eye"] = "left";
  sec["comparison"] =
      "At +-15 deg each method is compared with the person's measured value (Table 4.2, column 1; the calibration "
      "targets) and with the thesis's own result for that method (columns 2 and 3). At +-7.5 deg, between calibration "
      "points (thesis eq. 3.10), the thesis gives no number: the reference is the person's +-15 deg value linearly "
      "scaled (x0.5), and the thesis's own +-15 deg numbers scaled the same way are listed beside it. error_mm is "
      "measured minus that person-based reference.";
  const std::vector<double> gazes{15, -15, 7.5, -7.5};
  std::map<LidMethod, std::vector<EyeMeasurement>> m;
  for (LidMethod method : {LidMethod::waters_linear, LidMethod::eye_muscle, LidMethod::palpebra})
    m[method] = vertical_gaze_sweep(s.engine(method), Side::left, gazes);
  json rows = json::array();
  for (size_t g = 0; g < gazes.size(); ++g)
    for (const char* lid : {"upper", "lower"}) {
      const double at15 = gazes[g] > 0 ? 15 : -15;
      const ThesisRow* tr = nullptr;
      for (const ThesisRow& r : kTable42)
        if (std::string(r.lid) == lid && r.gaze == at15) tr = &r;
      const double scale = gazes[g] / at15;
      json row;
      row["lid"] = lid;
      row["gaze_deg"] = gazes[g];
      row["between_calibration_points"] = scale != 1.0;
      row["person_mm"] = scale == 1.0 ? json(tr->person) : json(nullptr);
      row["reference"] = scale == 1.0 ? "person (Table 4.2)" : "person, linearly scaled from +-15 deg";
      row["reference_mm"] = r3(tr->person * scale);
      json methods;
      for (LidMethod method : {LidMethod::waters_linear, LidMethod::eye_muscle, LidMethod::palpebra}) {
        const EyeMeasurement& me = m[method][g];
        const double v = std::string(lid) == "upper" ? me.upper_lid_mm : me.lower_lid_mm;
        json j;
        j["measured_mm"] = r3(v);
        j["error_mm"] = r3(v - tr->person * scale);
        if (method == LidMethod::waters_linear) j["thesis_mm"] = r3(tr->waters * scale);
        else if (method == LidMethod::eye_muscle) j["thesis_mm"] = r3(tr->eye_muscle * scale);
        else j["thesis_mm"] = nullptr;
        j["thesis_scaled"] = scale != 1.0;
        methods[lid_method_name(method)] = j;
      }
      row["methods"] = methods;
      rows.push_back(row);
    }
  sec["rows"] = rows;
  return sec;
}

// ---------------------------------------------------------------- scan

namespace {
struct ScanShape {
  const char* name;
  Side eye;
  enum Kind { up, down, in, out, squint, wide, blink } kind;
};
// ICT-FaceKit's 14 eye shapes.
constexpr ScanShape kShapes[] = {
    {"eyeLookUp_L", Side::left, ScanShape::up},       {"eyeLookUp_R", Side::right, ScanShape::up},
    {"eyeLookDown_L", Side::left, ScanShape::down},   {"eyeLookDown_R", Side::right, ScanShape::down},
    {"eyeLookIn_L", Side::left, ScanShape::in},       {"eyeLookIn_R", Side::right, ScanShape::in},
    {"eyeLookOut_L", Side::left, ScanShape::out},     {"eyeLookOut_R", Side::right, ScanShape::out},
    {"eyeSquint_L", Side::left, ScanShape::squint},   {"eyeSquint_R", Side::right, ScanShape::squint},
    {"eyeWide_L", Side::left, ScanShape::wide},       {"eyeWide_R", Side::right, ScanShape::wide},
    {"eyeBlink_L", Side::left, ScanShape::blink},     {"eyeBlink_R", Side::right, ScanShape::blink},
};
const char* kind_name(ScanShape::Kind k) {
  switch (k) {
    case ScanShape::up:
    case ScanShape::down: return "gaze";
    case ScanShape::in:
    case ScanShape::out: return "horizontal_gaze";
    case ScanShape::squint:
    case ScanShape::wide: return "action_unit";
    case ScanShape::blink: return "blink";
  }
  return "gaze";
}
constexpr double kRegionThresholdMm = 0.1;

// The kit's geometry pieces (vertex index ranges from its README), for the
// per-part breakdown of the error.
struct IctPart {
  const char* name;
  std::vector<std::array<uint32_t, 2>> ranges;
};
const std::vector<IctPart>& ict_parts() {
  static const std::vector<IctPart> parts{
      {"face", {{0, 9408}}},
      {"eyelashes", {{25351, 26718}}},
      {"eye_socket_and_tear_meshes", {{13294, 14061}, {24591, 25350}}},
  };
  return parts;
}

json parts_json(const ScanFit& f, const std::vector<uint32_t>& region) { return ict_parts_error(region, f.distances_mm); }
}  // namespace

json ict_parts_error(const std::vector<uint32_t>& region, const std::vector<double>& distances_mm) {
  json j;
  for (const IctPart& p : ict_parts()) {
    double sum = 0, mx = 0;
    size_t n = 0;
    for (const auto& r : p.ranges) {
      const VertexError e = error_in_range(region, distances_mm, r[0], r[1]);
      sum += e.rms_mm * e.rms_mm * double(e.count);
      mx = std::max(mx, e.max_mm);
      n += e.count;
    }
    j[p.name] = {{"vertices", n}, {"rms_mm", r3(n ? std::sqrt(sum / double(n)) : 0.0)}, {"max_mm", r3(mx)}};
  }
  return j;
}

namespace {

json fit_json(const ScanFit& f, ScanShape::Kind kind, const std::vector<uint32_t>& region) {
  json j;
  j["rms_mm"] = r3(f.error.rms_mm);
  j["max_mm"] = r3(f.error.max_mm);
  j["by_part"] = parts_json(f, region);
  if (f.method == LidMethod::eyeball_only) {
    j["gaze_deg"] = nullptr;
    j["note"] = "lids at rest: the error is the shape itself";
    return j;
  }
  j["upper_mm"] = r3(f.method_lids.upper_mm);
  j["lower_mm"] = r3(f.method_lids.lower_mm);
  if (kind == ScanShape::blink) {
    j["gaze_deg"] = 0.0;
    j["blink"] = r3(f.blink);
    j["blink_of_least_rms"] = r3(f.blink_min_rms);
    j["rms_at_blink_of_least_rms_mm"] = r3(f.rms_at_blink_min_rms_mm);
  } else if (kind == ScanShape::squint || kind == ScanShape::wide) {
    j["gaze_deg"] = 0.0;
    j["action_unit"] = kind == ScanShape::squint ? "AU7" : "AU5";
    j["intensity"] = r3(f.intensity);
  } else if (kind == ScanShape::in || kind == ScanShape::out) {
    j["gaze_deg"] = 0.0;  // vertical
    j["yaw_deg"] = r2(f.gaze_deg);
    j["gaze_from"] = f.gaze_from_error ? "minimum RMS error" : "none (error does not depend on yaw)";
    j["rms_spread_over_gaze_mm"] = r3(f.rms_spread_mm);
  } else {
    j["gaze_deg"] = r2(f.gaze_deg);
    j["gaze_from"] = f.gaze_from_error ? "minimum RMS error" : "person-scaled (error does not depend on gaze)";
    j["rms_spread_over_gaze_mm"] = r3(f.rms_spread_mm);
    j["person_scaled_gaze_deg"] = r2(f.person_scaled_gaze_deg);
    j["rms_at_person_scaled_gaze_mm"] = r3(f.rms_at_person_scaled_gaze_mm);
    json curve = json::array();
    for (const auto& c : f.rms_curve) curve.push_back({r2(c[0]), r3(c[1])});
    j["rms_curve"] = curve;
  }
  return j;
}
}  // namespace

size_t scan_section_steps() { return 2 + std::size(kShapes) * 3; }

namespace {

// The kit's neutral head, auto-rigged, with normals.
Result<Head> rig_scanned_head(const io::MeshWithTargets& kit, const std::string& source) {
  Head head;
  head.mesh = kit.mesh;
  RigReport report;
  Result<HeadRig> rig = auto_rig(head.mesh, &report);
  if (!rig) return Error{source + ": cannot rig this head: " + rig.error().message};
  head.rig = std::move(*rig);
  if (head.mesh.normals.size() != head.mesh.positions.size()) compute_normals(head.mesh);
  return head;
}

// What the section measures, and how (sec's rig, lid_region and method).
void describe_scan_method(json& sec) {
  sec["rig"] = "palpebra::auto_rig";
  sec["lid_region"] = {
      {"threshold_mm", kRegionThresholdMm},
      {"definition", "the vertices the scanned shape moves by more than 0.1 mm from the neutral mesh (eyeball "
                     "vertices excluded; they never move in the kit's shapes); fixed per shape, the same for every "
                     "method"}};
  sec["method"] =
      "Gaze shapes: for each candidate vertical gaze theta the method is calibrated on targets {(0,0,0), (theta, "
      "scan upper, scan lower)} so that its margin midpoints match the scan's at theta; the shape's eye is posed at "
      "theta, the other at 0, and compared per vertex. theta minimises the RMS (2.5 deg grid, then golden section); "
      "where the RMS does not depend on theta (spread < 0.002 mm), theta is the person-scaled angle (Table 4.2's "
      "person, eq. 3.10 extrapolated) at which the scan's upper-lid displacement is reached; where the minimum is a "
      "plateau (within 0.002 mm), its point nearest the person-scaled angle. Every method's RMS at the person-scaled "
      "angle is reported too (rms_at_person_scaled_gaze_mm): one gaze for all. Blink shapes: gaze 0, "
      "thesis calibration, closure bisected so the upper margin midpoint matches the scan's. eyeball-only: lids at "
      "rest.";
}

// The thesis-calibrated engine of every method whose lids move.
Result<std::map<LidMethod, EyelidEngine>> thesis_engines(const Head& head) {
  std::map<LidMethod, EyelidEngine> engines;
  for (LidMethod m : lid_moving_methods()) {
    Result<Calibration> cal = calibrate(head, m, thesis_targets());
    if (!cal) return Error{"ICT head: " + cal.error().message};
    Result<EyelidEngine> e = EyelidEngine::create(head, m, *cal);
    if (!e) return Error{"ICT head: " + e.error().message};
    engines.emplace(m, std::move(*e));
  }
  return engines;
}

// Method m fitted to one scanned shape: gaze fitted for the look shapes,
// closure for the blink, AU7 / AU5 intensity for squint / wide.
Result<ScanFit> fit_method_to_shape(const Head& head, LidMethod m, const EyelidEngine& engine, const ScanShape& sh,
                                    const Mesh& scan, const std::vector<uint32_t>& region) {
  ScanFit fit;
  // The nasal direction is the eye's medial side: toward -X for the left
  // eye (+X is the head's left), so looking in is yaw < 0 there.
  const double nasal = sh.eye == Side::left ? -1.0 : 1.0;
  if (sh.kind == ScanShape::blink) {
    fit = fit_scan_blink(engine, sh.eye, scan, region);
  } else if (sh.kind == ScanShape::in || sh.kind == ScanShape::out) {
    const double sign = sh.kind == ScanShape::in ? nasal : -nasal;
    fit = fit_scan_yaw(engine, sh.eye, scan, region, sign > 0 ? 0.0 : -40.0, sign > 0 ? 40.0 : 0.0);
  } else if (sh.kind == ScanShape::squint || sh.kind == ScanShape::wide) {
    fit = fit_scan_action_unit(engine, sh.eye, sh.kind == ScanShape::squint ? ActionUnit::au7 : ActionUnit::au5,
                               scan, region);
  } else {
    ScanFitOptions o;
    if (sh.kind == ScanShape::up) o.gaze_min_deg = 2.5, o.gaze_max_deg = 40;
    else o.gaze_min_deg = -45, o.gaze_max_deg = -2.5;
    Result<ScanFit> f = fit_scan_gaze(head, m, sh.eye, scan, region, o);
    if (!f) return Error{std::string(sh.name) + ", " + lid_method_name(m) + ": " + f.error().message};
    fit = std::move(*f);
  }
  return fit;
}

// Where palpebra is not below both thesis methods, and why (the section's notes).
struct ScanShortfalls {
  json not_better = json::array();
  std::vector<std::string> why_lines;
  bool blink_not_better = false, gaze_not_better = false, other_not_better = false;
  std::vector<std::string> common_gaze_lines;
  double lash_swing_mm = 0;  // the scan's largest lash displacement on those blink shapes
};

// Whether palpebra is below both thesis methods on one shape (js), and if
// not, by how much and where (sf).
void record_shortfall(const ScanShape& sh, json& methods, std::map<LidMethod, double>& rms, json& js,
                      ScanShortfalls& sf) {
  const LidMethod best = rms[LidMethod::waters_linear] <= rms[LidMethod::eye_muscle] ? LidMethod::waters_linear
                                                                                      : LidMethod::eye_muscle;
  const bool better = rms[LidMethod::palpebra] < rms[best];
  js["palpebra_below_thesis_methods"] = better;
  if (sh.kind == ScanShape::up || sh.kind == ScanShape::down) {
    const auto at_person = [&](LidMethod m) { return methods[lid_method_name(m)]["rms_at_person_scaled_gaze_mm"].get<double>(); };
    const bool common = at_person(LidMethod::palpebra) < std::min(at_person(LidMethod::waters_linear), at_person(LidMethod::eye_muscle));
    js["palpebra_below_thesis_methods_at_person_scaled_gaze"] = common;
    if (!common) {
      char buf[400];
      std::snprintf(buf, sizeof buf, "%s at the person-scaled gaze (%+.1f deg, the same for every method): palpebra "
                    "%.3f mm against waters-linear %.3f and eye-muscle %.3f mm.", sh.name,
                    methods["palpebra"]["person_scaled_gaze_deg"].get<double>(), at_person(LidMethod::palpebra),
                    at_person(LidMethod::waters_linear), at_person(LidMethod::eye_muscle));
      sf.common_gaze_lines.push_back(buf);
    }
  }
  if (!better) {
    sf.not_better.push_back(sh.name);
    char buf[640];
    std::snprintf(buf, sizeof buf, "%s: palpebra %.3f mm RMS against %s %.3f mm (%+.3f mm, %+.1f %%).", sh.name,
                  rms[LidMethod::palpebra], lid_method_name(best), rms[best], rms[LidMethod::palpebra] - rms[best],
                  100.0 * (rms[LidMethod::palpebra] / rms[best] - 1.0));
    std::string line = buf;
    const json& pj = methods["palpebra"]["by_part"];
    const json& tj = methods[lid_method_name(best)]["by_part"];
    std::snprintf(buf, sizeof buf, " By part (RMS, palpebra vs %s): face skin %.3f vs %.3f, eyelashes %.3f vs %.3f, "
                  "socket and tear meshes %.3f vs %.3f mm.", lid_method_name(best),
                  pj["face"]["rms_mm"].get<double>(), tj["face"]["rms_mm"].get<double>(),
                  pj["eyelashes"]["rms_mm"].get<double>(), tj["eyelashes"]["rms_mm"].get<double>(),
                  pj["eye_socket_and_tear_meshes"]["rms_mm"].get<double>(),
                  tj["eye_socket_and_tear_meshes"]["rms_mm"].get<double>());
    line += buf;
    if (sh.kind == ScanShape::blink) {
      std::snprintf(buf, sizeof buf, " At each method's closure of least RMS error, palpebra %.3f mm vs %s %.3f mm.",
                    methods["palpebra"]["rms_at_blink_of_least_rms_mm"].get<double>(), lid_method_name(best),
                    methods[lid_method_name(best)]["rms_at_blink_of_least_rms_mm"].get<double>());
      line += buf;
    }
    sf.why_lines.push_back(line);
    if (sh.kind == ScanShape::blink) {
      sf.blink_not_better = true;
      sf.lash_swing_mm = std::max(sf.lash_swing_mm, methods["eyeball-only"]["by_part"]["eyelashes"]["max_mm"].get<double>());
    }
    else if (sh.kind == ScanShape::up || sh.kind == ScanShape::down) sf.gaze_not_better = true;
    else sf.other_not_better = true;
  }
}

// One scanned shape: its region, the scan's margin displacement and every
// method's fit (js["methods"]); records where palpebra falls short.
Result<json> scan_shape(const Head& head, const io::MeshWithTargets& kit, const std::string& source,
                        const ScanShape& sh, const std::vector<uint32_t>& eyeball_vertices,
                        const std::map<LidMethod, EyelidEngine>& engines, ScanShortfalls& sf, const Tick& tick) {
  Result<Mesh> scan = io::target_mesh(kit, sh.name);
  if (!scan) return Error{source + ": " + scan.error().message};
  const std::vector<uint32_t> region = moved_vertices(head.mesh, *scan, kRegionThresholdMm, eyeball_vertices);
  json js;
  js["shape"] = sh.name;
  js["eye"] = side_name(sh.eye);
  js["kind"] = kind_name(sh.kind);
  js["region_vertices"] = region.size();
  const MarginDisplacement md = margin_displacement(head.mesh, *scan, head.rig[sh.eye]);
  js["scan_upper_mm"] = r3(md.upper_mm);
  js["scan_lower_mm"] = r3(md.lower_mm);
  json methods;
  methods["eyeball-only"] = fit_json(scan_baseline(head, sh.eye, *scan, region), sh.kind, region);
  std::map<LidMethod, double> rms;
  for (LidMethod m : lid_moving_methods()) {
    Result<ScanFit> fit = fit_method_to_shape(head, m, engines.at(m), sh, *scan, region);
    if (!fit) return fit.error();
    rms[m] = fit->error.rms_mm;
    methods[lid_method_name(m)] = fit_json(*fit, sh.kind, region);
    tick(std::string("scan: ") + sh.name + ", " + lid_method_name(m));
  }
  js["methods"] = methods;
  record_shortfall(sh, methods, rms, js, sf);
  return js;
}

// The section's notes on the shapes where palpebra is not below both thesis methods.
void note_shortfalls(const ScanShortfalls& sf, json& sec) {
  sec["palpebra_not_below_thesis_methods"] = sf.not_better;
  if (!sf.common_gaze_lines.empty()) {
    std::string t = "At its own best gaze palpebra is compared above; at one common gaze it is not below both thesis "
                    "methods on: ";
    for (const std::string& l : sf.common_gaze_lines) t += l + " ";
    t += "Why: with its midpoints matched, palpebra's lid shape depends on the gaze only through its globe contact: "
         "the cornea, turned with the eye, pushes the lid skin outward where it passes beneath. At the larger "
         "person-scaled angle that push takes the lid skin further from the scan's shape than at palpebra's own best "
         "angle; the linear muscle methods ignore the eye's rotation, so their error is the same at every angle. "
         "palpebra's RMS against the angle is in rms_curve.";
    sec["at_person_scaled_gaze_note"] = t;
  }
  if (!sf.why_lines.empty()) {
    std::string why;
    for (const std::string& l : sf.why_lines) why += l + " ";
    char swing[32];
    std::snprintf(swing, sizeof swing, "%.1f", sf.lash_swing_mm);
    if (sf.blink_not_better)
      why += "Why (blink shapes): at gaze 0 every method's contraction is 0, so all methods close the lids through the "
             "same closure path (blink_closure.cpp); they differ only in its per-vertex weights (palpebra: the "
             "geodesic band along the skin; waters-linear and eye-muscle: Waters' orbicularis sphincter field) and in "
             "palpebra's globe contact, which holds its lid skin at its rest clearance over the cornea. Every method "
             "moves the separate lash strips by translation with their margin root, while the scan's lashes swing "
             "down with the closing lid (up to " + std::string(swing) + " mm at their tips), so the lashes dominate the error. The gap is a "
             "matter of those weights, not of the gaze coupling palpebra adds; palpebra's shape parameters are not "
             "fitted to this scan. ";
    if (sf.gaze_not_better)
      why += "Why (gaze shapes): see by_part for where the error lies; palpebra's shape parameters are not fitted to "
             "this scan. ";
    if (sf.other_not_better)
      why += "Why (horizontal gaze, squint, wide): the thesis calibration and the action units' fields are the same "
             "for every method at gaze 0; palpebra's lids follow 0.2 of the yaw, the thesis methods' none; see by_part. ";
    sec["not_below_why"] = why.substr(0, why.size() - 1);
  }
}

// The closed seam and the folds on the ICT head (evaluation_seam.hpp), with
// an eyeball-only engine beside the thesis-calibrated ones.
Result<void> seam_and_folds_section(const Head& head, const std::map<LidMethod, EyelidEngine>& engines, json& sec) {
  Result<EyelidEngine> still = EyelidEngine::create(head, LidMethod::eyeball_only, Calibration{});
  if (!still) return Error{"ICT head: " + still.error().message};
  std::vector<const EyelidEngine*> all{&*still};
  for (LidMethod m : lid_moving_methods()) all.push_back(&engines.at(m));
  Result<SeamAndFolds> sf = seam_and_folds(all);
  if (!sf) return Error{"ICT head: " + sf.error().message};
  sec["closed_seam"] = std::move(sf->closed_seam);
  sec["folds"] = std::move(sf->folds);
  return {};
}

}  // namespace

Result<json> scan_section(const io::MeshWithTargets& kit, const std::string& source, const Tick& tick) {
  json sec;
  sec["path"] = source;
  sec["present"] = true;
  Result<Head> head = rig_scanned_head(kit, source);
  if (!head) return head.error();
  describe_scan_method(sec);
  Result<std::map<LidMethod, EyelidEngine>> engines = thesis_engines(*head);
  if (!engines) return engines.error();
  tick("scan: ICT head rigged");
  std::vector<uint32_t> eyeball_vertices;
  for (const EyeRig& e : head->rig.eyes)
    eyeball_vertices.insert(eyeball_vertices.end(), e.eyeball.vertices.begin(), e.eyeball.vertices.end());
  json shapes = json::array();
  ScanShortfalls shortfalls;
  for (const ScanShape& sh : kShapes) {
    Result<json> js = scan_shape(*head, kit, source, sh, eyeball_vertices, *engines, shortfalls, tick);
    if (!js) return js.error();
    shapes.push_back(std::move(*js));
  }
  sec["shapes"] = shapes;
  note_shortfalls(shortfalls, sec);
  if (Result<void> ok = seam_and_folds_section(*head, *engines, sec); !ok) return ok.error();
  tick("scan: ICT closed seam and folds");
  return sec;
}

// ---------------------------------------------------------------- physiology

json physiology_section(const BuiltinSetup& s, PhysiologyData& d, const Tick& tick) {
  json sec;
  d.pitches = angle_steps(-40, 40, 2.5);
  for (LidMethod m : evaluated_methods()) {
    d.sweep_order.push_back(lid_method_name(m));
    d.sweep[lid_method_name(m)] = vertical_gaze_sweep(s.engine(m), Side::left, d.pitches);
  }
  // palpebra calibrated on the physiological curve (−40..+40°) as well.
  const std::string phys = "palpebra (physiological targets)";
  if (Result<Calibration> cal = calibrate(*s.head, LidMethod::palpebra, physiological_targets()); cal) {
    if (Result<EyelidEngine> e = EyelidEngine::create(*s.head, LidMethod::palpebra, *cal); e) {
      d.sweep_order.push_back(phys);
      d.sweep[phys] = vertical_gaze_sweep(*e, Side::left, d.pitches);
    }
  }
  sec["sweep_order"] = d.sweep_order;
  tick("physiology: gaze sweeps");
  // Aperture against Read et al. 2006.
  json ap;
  ap["reference"] = {{"source", "Read, Collins, Carney, Iskander 2006, Optom Vis Sci 83(10)"},
                     {"primary_mm", 9.7}, {"primary_sd_mm", 1.2}, {"down40_mm", 6.4}, {"down40_sd_mm", 1.1}};
  json apm;
  auto at = [&](const std::string& label, double pitch) {
    const auto& v = d.sweep[label];
    for (size_t i = 0; i < d.pitches.size(); ++i)
      if (std::abs(d.pitches[i] - pitch) < 1e-9) return v[i];
    return v.front();
  };
  for (const std::string& label : d.sweep_order) {
    const double a0 = at(label, 0).aperture_mm, a40 = at(label, -40).aperture_mm;
    apm[label] = {{"primary_mm", r3(a0)}, {"down40_mm", r3(a40)},
                  {"primary_within_sd", std::abs(a0 - 9.7) <= 1.2}, {"down40_within_sd", std::abs(a40 - 6.4) <= 1.1}};
  }
  ap["methods"] = apm;
  sec["aperture"] = ap;
  json disp;
  for (const std::string& label : d.sweep_order) {
    json curve = json::array();
    for (size_t i = 0; i < d.pitches.size(); ++i)
      curve.push_back({{"gaze_deg", d.pitches[i]}, {"upper_mm", r3(d.sweep[label][i].upper_lid_mm)},
                       {"lower_mm", r3(d.sweep[label][i].lower_lid_mm)}, {"aperture_mm", r3(d.sweep[label][i].aperture_mm)}});
    disp[label] = curve;
  }
  sec["lid_displacement"] = disp;
  // One blink (nominal, primary gaze) through the palpebra method.
  const BlinkParams bp;
  const BlinkShape blink = nominal_blink(bp, 0, 0);
  d.blink = blink_trace(s.engine(LidMethod::palpebra), Side::left, blink, 0, 1.0);
  d.blink_phases = blink_phases(blink);
  double min_ap = 1e9;
  for (const auto& b : d.blink) min_ap = std::min(min_ap, b.aperture_mm);
  sec["blink"] = {{"method", "palpebra"},
                  {"closing_ms", r2(d.blink_phases.closing_ms())},
                  {"opening_ms", r2(d.blink_phases.opening_ms())},
                  {"opening_to_closing_ratio", r2(d.blink_phases.opening_ms() / d.blink_phases.closing_ms())},
                  {"phase_definition", "closing: closure 1% -> 99%; opening: 99% -> 1%"},
                  {"min_aperture_mm", r3(min_ap)},
                  {"reference", "spontaneous closing ~66 ms, voluntary 77.6 +- 10 ms; opening 2-3x the closing "
                                "(physiology.md)"}};
  tick("physiology: blink");
  // A simulated minute of idle gaze at 1 kHz, micro-movements and blinks off.
  BehaviourSpec spec;
  spec.duration_s = 60;
  spec.fps = 1000;
  spec.seed = 1;
  spec.switches.blinks = false;
  spec.switches.gaze_evoked_blinks = false;
  spec.switches.micro_movements = false;
  spec.switches.blink_eye_dip = false;
  json ms;
  if (Result<std::vector<FrameState>> frames = simulate(spec, s.head->rig.eyeballs()); frames) {
    d.saccades = measure_saccades(*frames);
    std::vector<double> a, dur, vp_rel;
    const MainSequence fit;
    double vp_sq = 0;
    for (const MeasuredSaccade& m : d.saccades) {
      a.push_back(m.amplitude_deg);
      dur.push_back(m.duration_ms);
      const double ref = fit.peak_velocity_deg_s(m.amplitude_deg);
      vp_sq += std::pow((m.peak_velocity_deg_s - ref) / ref, 2);
    }
    const LineFit lf = fit_line(a, dur);
    ms = {{"simulated_s", 60}, {"sample_rate_hz", 1000}, {"seed", 1}, {"mode", "listening"},
          {"saccades", d.saccades.size()},
          {"duration_fit", {{"slope_ms_per_deg", r3(lf.slope)}, {"intercept_ms", r3(lf.intercept)}, {"r2", r3(lf.r2)}}},
          {"published_duration", {{"slope_ms_per_deg", 2.2}, {"intercept_ms", 21.0}, {"source", "classic main-sequence fits"}}},
          {"published_peak_velocity", {{"vmax_deg_s", 473.0}, {"a0_deg", 7.8}, {"source", "Itti, Dhavale & Pighin"}}},
          {"peak_velocity_rms_relative_error",
           d.saccades.empty() ? 0.0 : r3(std::sqrt(vp_sq / double(d.saccades.size())))},
          {"detector", "I-VT on the cyclopean gaze: > 20 deg/s detects, 1 deg/s bounds onset and offset"}};
  } else {
    ms = {{"error", frames.error().message}};
  }
  sec["main_sequence"] = ms;
  tick("physiology: main sequence");
  return sec;
}

// ---------------------------------------------------------------- penetration

json penetration_section(const BuiltinSetup& s, PenetrationData& d, const Tick& tick) {
  const std::vector<double> yaws = angle_steps(-40, 40, 5), pitches = angle_steps(-40, 40, 5), blinks{0, 0.5, 1};
  json sec;
  sec["head"] = "built-in";
  sec["targets"] = "thesis";
  sec["grid"] = {{"yaw_deg", {-40, 40, 5}}, {"pitch_deg", {-40, 40, 5}}, {"blink", blinks},
                 {"poses_per_method", yaws.size() * pitches.size() * blinks.size()}};
  sec["definition"] = "depth = max(0, -min clearance): the deepest lid-skin vertex inside the globe (sclera sphere "
                      "joined with the cornea turned to the gaze), over both eyes; angles as given, not clamped";
  json methods;
  double worst = -1;
  for (LidMethod m : evaluated_methods()) {
    const PenetrationGrid g = penetration_grid(s.engine(m), yaws, pitches, blinks);
    size_t inside = 0;
    for (double v : g.depth_mm) inside += v > 0;
    methods[lid_method_name(m)] = {{"max_depth_mm", r3(g.max_depth_mm)}, {"min_clearance_mm", r3(g.min_clearance_mm)},
                                   {"poses_inside", inside},
                                   {"worst", {{"yaw_deg", g.worst_yaw_deg}, {"pitch_deg", g.worst_pitch_deg}, {"blink", g.worst_blink}}}};
    if (g.max_depth_mm > worst) worst = g.max_depth_mm, d.worst = lid_method_name(m);
    d.grids[lid_method_name(m)] = g;
    tick(std::string("penetration: ") + lid_method_name(m));
  }
  sec["methods"] = methods;
  sec["worst_method"] = d.worst;
  return sec;
}

}  // namespace palpebra::cli
