// `palpebra shapes HEAD --out FILE.glb|FOLDER`: the ARKit eye shapes (and the
// brow and cheek set) made for a head by the eyelid engine, as a .glb with
// sparse morph targets or a folder of OBJ files, with the report of how far a
// runtime's linear blend is from the engine and whether blinking while looking
// down stays out of the eye. docs/shapes.md.
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "calibration_options.hpp"
#include "commands.hpp"
#include "head_source.hpp"
#include "palpebra/io/shapes_glb.hpp"
#include "palpebra/io/shapes_obj.hpp"
#include "palpebra/lids/lid_measurements.hpp"
#include "palpebra/shapes/blend_clearance.hpp"
#include "palpebra/shapes/clearance_lift.hpp"
#include "palpebra/shapes/correctives.hpp"
#include "palpebra/shapes/eye_shape_set.hpp"
#include "palpebra/shapes/linear_blend_error.hpp"

namespace palpebra::cli {

namespace {

struct ShapesOptions {
  HeadOptions head;
  std::string method = "palpebra";
  std::string calibration, targets = "thesis";
  std::string set = "eyes";
  LookAngles angles;
  std::string out;
  bool json = false;
  bool no_lift = false;
  bool no_correctives = false;
};

int fail(const std::string& m) {
  std::fprintf(stderr, "palpebra shapes: error: %s\n", m.c_str());
  return 1;
}

std::string lower_extension(const std::filesystem::path& p) {
  std::string e = p.extension().string();
  for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

nlohmann::ordered_json vec_json(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

// The visible lid edge's midpoint (the point `pose --json` measures) as its two
// rest vertices and the weight between them, so that a client can find it.
nlohmann::ordered_json probe_json(const Mesh& rest, const EyeRig& eye, bool upper) {
  const MarginPoint m = visible_margin_midpoint(rest, eye, upper);
  return {{"a", vec_json(rest.positions[m.a])}, {"b", vec_json(rest.positions[m.b])}, {"t", m.t}};
}

nlohmann::ordered_json family_json(const BlendErrorFamily& f) {
  nlohmann::ordered_json cases = nlohmann::ordered_json::array();
  for (const BlendErrorCase& c : f.cases) cases.push_back({{"case", c.label}, {"rms_mm", c.rms_mm}, {"max_mm", c.max_mm}});
  return {{"rms_mm", f.rms_mm}, {"max_mm", f.max_mm}, {"worst", f.worst}, {"cases", cases}};
}

int run_shapes(const ShapesOptions& o) {
  if (o.out.empty()) return fail("--out: expected FILE.glb or a FOLDER for OBJ files");
  const std::optional<ShapeSetKind> kind = shape_set_kind_from_name(o.set);
  if (!kind) return fail("--set '" + o.set + "': unknown shape set; expected eyes or eyes+brows");
  const Result<LidMethod> method = method_option(o.method);
  if (!method) return fail(method.error().message);
  const std::filesystem::path out = o.out;
  const std::string ext = lower_extension(out);
  const bool glb = ext == ".glb";
  if (ext == ".vrm") return fail("--out " + o.out + ": VRM output is not implemented yet (docs/shapes.md); expected FILE.glb or a FOLDER");
  if (!glb && !ext.empty()) return fail("--out " + o.out + ": expected FILE.glb or a FOLDER (no extension) for OBJ files");
  std::vector<std::string> warnings;
  Result<LookAngles> angles = clamp_look_angles(o.angles, GazeLimits{}, &warnings);
  if (!angles) return fail("--" + [&] {
    std::string m = angles.error().message;
    for (char& c : m)
      if (c == '_') c = '-';
    return m;
  }());
  for (const std::string& w : warnings) {
    std::string m = w;
    for (size_t i = 0; i < m.find(' ') && i < m.size(); ++i)
      if (m[i] == '_') m[i] = '-';
    std::fprintf(stderr, "palpebra shapes: warning: --%s\n", m.c_str());
  }

  Result<Head> head = load_head(o.head);
  if (!head) return fail(head.error().message);
  // A head file's materials and textures, for the .glb (read first: a missing
  // texture fails before any work).
  std::vector<io::SourceMaterial> materials;
  if (glb && !io::is_builtin_head(o.head.head) && !io::is_default_head(o.head.head)) {
    Result<std::vector<io::SourceMaterial>> m = io::load_mesh_materials(o.head.head);
    if (!m) return fail(m.error().message);
    materials = std::move(*m);
  }
  Result<EyelidEngine> engine = make_engine(*head, *method, o.calibration, o.targets);
  if (!engine) return fail(engine.error().message);
  Result<EyeShapeSet> set = make_eye_shape_set(*engine, *kind, *angles);
  if (!set) return fail(set.error().message);
  // The base shapes made safe for linear blending (shapes/clearance_lift.hpp).
  ClearanceLift lift;
  if (!o.no_lift) lift = lift_for_clearance(*head, *set);

  // The report: computed before anything is written. The clearance is of the
  // base shapes alone; the blend error with and without the correctives.
  const BlendClearance clearance = blink_look_down_clearance(*head, *set);
  const LinearBlendError base_blend = linear_blend_error(*engine, *set);
  std::vector<std::string> correctives;
  if (!o.no_correctives) correctives = add_correctives(*engine, *set);
  const LinearBlendError blend = correctives.empty() ? base_blend : linear_blend_error(*engine, *set);
  nlohmann::ordered_json j;
  j["head"] = o.head.head;
  j["method"] = lid_method_name(*method);
  j["calibration"] = o.calibration.empty() ? o.targets : o.calibration;
  j["set"] = shape_set_kind_name(*kind);
  j["look_angles_deg"] = {{"up", angles->up_deg}, {"down", angles->down_deg}, {"in", angles->in_deg}, {"out", angles->out_deg}};
  const Mesh& rest = head->mesh;
  for (Side s : {Side::left, Side::right})
    j["probes"][side_name(s)] = {{"upper", probe_json(rest, head->rig[s], true)},
                                 {"lower", probe_json(rest, head->rig[s], false)}};
  Mesh shaped = rest;
  nlohmann::ordered_json shapes = nlohmann::ordered_json::array();
  for (const EyeShape& shape : set->shapes) {
    double max_mm = 0;
    for (size_t i = 0; i < shape.vertices.size(); ++i) {
      shaped.positions[shape.vertices[i]] = rest.positions[shape.vertices[i]] + shape.deltas[i];
      max_mm = std::max(max_mm, double(shape.deltas[i].norm()));
    }
    nlohmann::ordered_json sj = {{"name", shape.definition.name},
                                 {"side", shape.definition.side ? side_name(*shape.definition.side) : "both"},
                                 {"vertices", shape.vertices.size()},
                                 {"max_delta_mm", max_mm}};
    if (shape.definition.angle_deg > 0) sj["angle_deg"] = shape.definition.angle_deg;
    // The exported amount at each eye's visible lid edge (the eyes at rest).
    for (Side s : {Side::left, Side::right}) {
      const EyeMeasurement m = measure_eye(rest, shaped, head->rig[s], EyeAngles{}, {});
      sj["eyes"][side_name(s)] = {{"upper_lid_mm", m.upper_lid_mm}, {"lower_lid_mm", m.lower_lid_mm}, {"aperture_mm", m.aperture_mm}};
    }
    shapes.push_back(sj);
    for (uint32_t v : shape.vertices) shaped.positions[v] = rest.positions[v];
  }
  j["shapes"] = shapes;
  j["linear_blend"] = {{"in_between", family_json(blend.in_between)}, {"combinations", family_json(blend.combinations)}};
  j["linear_blend_base_only"] = {{"in_between", family_json(base_blend.in_between)},
                                 {"combinations", family_json(base_blend.combinations)}};
  j["blink_look_down_clearance"] = {{"min_clearance_mm", clearance.min_clearance_mm},
                                    {"worst_blink", clearance.worst_blink},
                                    {"worst_look_down", clearance.worst_down},
                                    {"blends", clearance.clearance_mm.size()},
                                    {"blink_weights", clearance.blink_weights},
                                    {"look_down_weights", clearance.down_weights},
                                    {"clearance_mm", clearance.clearance_mm},
                                    {"ok", clearance.min_clearance_mm >= -kBlendClearanceToleranceMm}};
  nlohmann::ordered_json lj = nlohmann::ordered_json::array();
  for (const ClearanceLift::Lifted& l : lift.shapes)
    lj.push_back({{"name", l.name}, {"vertices", l.vertices}, {"max_mm", l.max_mm}, {"rms_mm", l.rms_mm}});
  j["clearance_lift"] = {{"applied", !o.no_lift}, {"shapes", lj}};
  j["correctives"] = correctives;

  // The file, written atomically (nothing on any error above).
  if (glb) {
    io::ShapesFileInfo info;
    info.method = lid_method_name(*method);
    info.calibration = j["calibration"].get<std::string>();
    info.flip_v = lower_extension(o.head.head) == ".obj";
    info.materials = std::move(materials);
    if (Result<void> w = io::write_shapes_glb(out, *head, *set, info); !w) return fail(w.error().message);
  } else {
    io::ShapesObjSource source;
    if (lower_extension(o.head.head) == ".obj") {
      source.obj_file = o.head.head;
      source.units = o.head.units.empty() ? io::Units::mm : *io::units_from_name(o.head.units);
    }
    if (Result<void> w = io::write_shapes_obj_folder(out, *head, *set, source); !w) return fail(w.error().message);
  }
  j["out"] = o.out;
  j["warnings"] = warnings;
  if (o.json) {
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("palpebra shapes: %zu shapes (%s, %s) -> %s\n", set->shapes.size() - correctives.size(), shape_set_kind_name(*kind),
                lid_method_name(*method), o.out.c_str());
    std::printf("  linear blend vs engine, in-between angles: RMS %.3f mm, max %.3f mm (%s)\n", blend.in_between.rms_mm,
                blend.in_between.max_mm, blend.in_between.worst.c_str());
    std::printf("  linear blend vs engine, blink x look: RMS %.3f mm, max %.3f mm (%s)\n", blend.combinations.rms_mm,
                blend.combinations.max_mm, blend.combinations.worst.c_str());
    std::printf("  blink x look-down, base shapes blended linearly: min clearance %.3f mm (blink %.1f, look-down %.1f)\n",
                clearance.min_clearance_mm, clearance.worst_blink, clearance.worst_down);
    for (const ClearanceLift::Lifted& l : lift.shapes)
      std::printf("  clearance lift of %s: %zu vertices, max %.3f mm, RMS %.3f mm\n", l.name.c_str(), l.vertices, l.max_mm,
                  l.rms_mm);
    if (!correctives.empty()) {
      std::printf("  base shapes alone, linear blend vs engine: in-between max %.3f mm, blink x look max %.3f mm\n",
                  base_blend.in_between.max_mm, base_blend.combinations.max_mm);
      std::string names;
      for (const std::string& n : correctives) names += (names.empty() ? "" : ", ") + n;
      std::printf("  %zu correctives (where the base shapes miss by > 0.2 mm; docs/shapes.md): %s\n", correctives.size(),
                  names.c_str());
    }
  }
  return 0;
}

}  // namespace

void add_shapes_command(CLI::App& app, Runner& run) {
  auto o = std::make_shared<ShapesOptions>();
  CLI::App* sub = app.add_subcommand("shapes", "Make the ARKit eye shapes for a head: .glb with sparse morph targets or a folder of OBJs");
  sub->add_option("head", o->head.head, "head: default (the scanned ICT-FaceKit head), builtin, or a mesh file (.obj, .gltf, .glb)")
      ->required();
  sub->add_option("--units", o->head.units, "units of a head file: mm, cm or m (default: mm for OBJ, metres for glTF)")
      ->check(CLI::IsMember({"mm", "cm", "m"}));
  sub->add_option("--rig", o->head.rig, "rig file written by `palpebra rig` (default: rig the head on the fly)");
  sub->add_option("--method", o->method, method_option_help())->capture_default_str();
  sub->add_option("--calibration", o->calibration, "calibration tables from `palpebra calibrate --out` (default: solve on the fly)");
  sub->add_option("--targets", o->targets, "targets to calibrate on the fly: thesis, physiological or FILE.csv")->capture_default_str();
  sub->add_option("--set", o->set, "which shapes: eyes (the 14 eye shapes) or eyes+brows (also browInnerUp, browDown*, browOuterUp*, cheekSquint*)")
      ->capture_default_str();
  sub->add_option("--look-up-deg", o->angles.up_deg, "angle of eyeLookUp* (deg, up to 35)")->capture_default_str();
  sub->add_option("--look-down-deg", o->angles.down_deg, "angle of eyeLookDown* (deg, up to 45)")->capture_default_str();
  sub->add_option("--look-in-deg", o->angles.in_deg, "angle of eyeLookIn* (deg, up to 45)")->capture_default_str();
  sub->add_option("--look-out-deg", o->angles.out_deg, "angle of eyeLookOut* (deg, up to 45)")->capture_default_str();
  sub->add_option("--out", o->out, "FILE.glb, or a FOLDER for neutral.obj and one OBJ per shape")->required();
  sub->add_flag("--json", o->json, "print the report as JSON on stdout");
  sub->add_flag("--no-correctives", o->no_correctives,
                "write the base shapes only (no in-between or combination correctives)");
  sub->add_flag("--no-lift", o->no_lift,
                "keep the engine's exact blink and look-down shapes (linear blends of them may then enter the eye)");
  sub->callback([o, &run] { run = [o] { return run_shapes(*o); }; });
}

}  // namespace palpebra::cli
