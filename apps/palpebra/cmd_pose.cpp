// `palpebra pose`: pose the head's eyes and lids for one gaze, report and write it.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "calibration_options.hpp"
#include "commands.hpp"
#include "gaze_options.hpp"
#include "head_source.hpp"
#include "palpebra/expressions/brow_line.hpp"
#include "palpebra/expressions/expression_text.hpp"
#include "palpebra/expressions/face_muscles.hpp"
#include "palpebra/io/mesh_file.hpp"
#include "palpebra/evaluation/flipped_triangles.hpp"
#include "palpebra/lids/lid_measurements.hpp"
#include "palpebra/lids/seam_measurement.hpp"

namespace palpebra::cli {

namespace {
struct PoseOptions {
  HeadOptions head;
  GazeOptions gaze;
  std::string method = "palpebra";
  std::string calibration;
  std::string targets = "thesis";
  std::string out;
  bool json = false;
};

nlohmann::ordered_json eye_json(const EyeMeasurement& m, const SeamMeasurement& seam) {
  return {{"yaw_deg", m.yaw_deg},
          {"pitch_deg", m.pitch_deg},
          {"upper_lid_mm", m.upper_lid_mm},
          {"lower_lid_mm", m.lower_lid_mm},
          {"aperture_mm", m.aperture_mm},
          {"fissure_width_mm", m.fissure_width_mm},
          {"min_clearance_mm", m.min_clearance_mm},
          {"margin_loop", m.margin_loop},
          {"margin_gap_mm", {{"min", seam.gap_min_mm}, {"max", seam.gap_max_mm}}},
          {"overhang_mm", seam.overhang_mm},
          {"standoff_mm", seam.standoff_mm}};
}

int fail(const std::string& message) {
  std::fprintf(stderr, "palpebra pose: error: %s\n", message.c_str());
  return 1;
}

int run_pose(const PoseOptions& o) {
  const Result<LidMethod> method = method_option(o.method);
  if (!method) return fail(method.error().message);
  Result<Head> head = load_head(o.head);
  if (!head) return fail(head.error().message);
  std::vector<std::string> warnings;
  Result<LidState> state = lid_state_from(o.gaze, *head, warnings);
  if (!state) return fail(state.error().message);
  for (const std::string& w : warnings) std::fprintf(stderr, "palpebra pose: warning: %s\n", w.c_str());

  if (Result<LidState> valid = validate_lid_state(*state); !valid) return fail(valid.error().message);
  Result<EyelidEngine> engine = make_engine(*head, *method, o.calibration, o.targets);
  if (!engine) return fail(engine.error().message);
  Mesh posed = head->mesh;
  engine->pose(*state, posed);

  if (!o.out.empty()) {
    Result<void> saved = io::save_mesh(posed, o.out);
    if (!saved) return fail(saved.error().message);
  }
  if (o.json) {
    nlohmann::ordered_json j;
    j["method"] = lid_method_name(*method);
    Result<std::array<SeamProbe, 2>> probes = make_seam_probes(*head);
    if (!probes) return fail(probes.error().message);
    for (Side s : {Side::left, Side::right}) {
      const EyeRig& eye = head->rig[s];
      const EyeMeasurement m = measure_eye(head->mesh, posed, eye, state->gaze[s], clearance_vertices(head->mesh, eye));
      const SeamMeasurement seam = measure_seam((*probes)[size_t(s)], posed, eye, state->gaze[s]);
      j["eyes"][side_name(s)] = eye_json(m, seam);
    }
    j["flipped_triangles"] = count_flipped_triangles(head->mesh, posed);
    j["blink"] = state->blink[0];
    nlohmann::ordered_json ex = nlohmann::ordered_json::object();
    for (ActionUnit au : kAllActionUnits)
      for (Side s : {Side::left, Side::right})
        if (const double v = state->expression.at(au, s); v != 0)
          ex["AU" + std::to_string(action_unit_number(au))][side_name(s)] = v;
    j["expression"] = {{"action_units", ex}, {"text", format_action_units(state->expression)}};
    // Where the brow muscles were placed (brow_line.hpp): each landmark in the
    // face frame (mm from midway between the eye centres) and how it was found.
    if (engine->expressions_available()) {
      for (Side s : {Side::left, Side::right}) {
        const BrowLine& b = engine->face_muscles().sides[size_t(s)].brow;
        nlohmann::ordered_json side;
        for (const auto& [name, p] : {std::pair<const char*, const BrowPoint*>{"medial", &b.medial},
                                      {"middle", &b.middle}, {"tail", &b.tail}})
          side[name] = {{"face_frame_mm", {p->local.x(), p->local.y(), p->local.z()}},
                        {"source", std::string(brow_source_name(p->source))}};
        side["from_canthi"] = b.from_canthi;
        j["expression"]["brow_landmarks"][side_name(s)] = side;
      }
    }
    if (!state->expression.is_zero())
      if (Result<void> av = engine->expressions_available(); !av) warnings.push_back("skin action units off: " + av.error().message);
    j["warnings"] = warnings;
    if (!o.out.empty()) j["out"] = o.out;
    std::printf("%s\n", j.dump(2).c_str());
  } else if (!o.out.empty()) {
    std::fprintf(stderr, "palpebra pose: wrote %s\n", o.out.c_str());
  }
  return 0;
}
}  // namespace

void add_pose_command(CLI::App& app, Runner& run) {
  auto o = std::make_shared<PoseOptions>();
  CLI::App* sub = app.add_subcommand("pose", "Pose eyes and lids for a gaze; write the mesh and/or print measurements");
  add_head_options(*sub, o->head);
  add_gaze_options(*sub, o->gaze);
  sub->add_option("--method", o->method, method_option_help())->capture_default_str();
  sub->add_option("--calibration", o->calibration, "calibration tables from `palpebra calibrate --out` (default: solve on the fly)");
  sub->add_option("--targets", o->targets, "targets to calibrate on the fly: thesis, physiological or FILE.csv")
      ->capture_default_str();
  sub->add_option("--out", o->out, "write the posed head (.obj, .gltf or .glb)");
  sub->add_flag("--json", o->json, "print per-eye measurements as JSON on stdout");
  sub->callback([o, &run] { run = [o] { return run_pose(*o); }; });
}

}  // namespace palpebra::cli
