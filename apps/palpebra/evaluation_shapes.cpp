// Section 3c of `palpebra evaluate`: the exported ARKit shapes against the scan's.
#include "evaluation_shapes.hpp"

#include <cmath>
#include <string>

#include "evaluation_sections.hpp"
#include "palpebra/evaluation/vertex_error.hpp"
#include "palpebra/auto_rig/auto_rig.hpp"
#include "palpebra/io/scanned_head.hpp"
#include "palpebra/io/shapes_glb.hpp"
#include "palpebra/shapes/clearance_lift.hpp"
#include "palpebra/shapes/eye_shape_set.hpp"

namespace palpebra::cli {

namespace {

using json = nlohmann::json;

double r3(double v) { return std::round(v * 1000.0) / 1000.0; }

// ICT's name for an ARKit shape: eyeBlinkLeft -> eyeBlink_L.
std::string kit_name(const std::string& arkit) {
  for (const char* side : {"Left", "Right"}) {
    const std::string s = side;
    if (arkit.size() > s.size() && arkit.compare(arkit.size() - s.size(), s.size(), s) == 0)
      return arkit.substr(0, arkit.size() - s.size()) + (s == "Left" ? "_L" : "_R");
  }
  return arkit;
}

}  // namespace

Result<nlohmann::json> exported_shapes_section(const io::MeshWithTargets& kit, const std::filesystem::path& stage) {
  Head head;
  head.mesh = kit.mesh;
  Result<HeadRig> rig = auto_rig(head.mesh);
  if (!rig) return Error{"cannot rig the ICT head: " + rig.error().message};
  head.rig = std::move(*rig);
  if (head.mesh.normals.size() != head.mesh.positions.size()) compute_normals(head.mesh);
  Result<Calibration> cal = calibrate(head, LidMethod::palpebra, thesis_targets());
  if (!cal) return Error{"ICT head: " + cal.error().message};
  Result<EyelidEngine> engine = EyelidEngine::create(head, LidMethod::palpebra, *cal);
  if (!engine) return Error{"ICT head: " + engine.error().message};
  Result<EyeShapeSet> exact = make_eye_shape_set(*engine, ShapeSetKind::eyes, LookAngles{});
  if (!exact) return exact.error();
  EyeShapeSet exported = *exact;
  lift_for_clearance(head, exported);
  io::ShapesFileInfo info;
  info.method = "palpebra";
  info.calibration = "thesis";
  const std::string file = "shapes-ict.glb";
  if (Result<void> w = io::write_shapes_glb(stage / file, head, exported, info); !w) return w.error();

  std::vector<uint32_t> eyeballs;
  for (const EyeRig& e : head.rig.eyes) eyeballs.insert(eyeballs.end(), e.eyeball.vertices.begin(), e.eyeball.vertices.end());
  json shapes = json::array();
  double sum_exported = 0, sum_exact = 0;
  for (size_t k = 0; k < exported.shapes.size(); ++k) {
    const EyeShape& s = exported.shapes[k];
    const std::string kit_shape = kit_name(s.definition.name);
    Result<Mesh> scan = io::target_mesh(kit, kit_shape);
    if (!scan) return Error{"ICT head: " + scan.error().message};
    const std::vector<uint32_t> region = moved_vertices(head.mesh, *scan, 0.1, eyeballs);
    json j;
    j["shape"] = s.definition.name;
    j["kit_shape"] = kit_shape;
    j["region_vertices"] = region.size();
    for (const auto& [label, set] : {std::pair<const char*, const EyeShapeSet*>{"exported", &exported}, {"exact", &*exact}}) {
      Mesh m = head.mesh;
      const EyeShape& shape = set->shapes[k];
      for (size_t i = 0; i < shape.vertices.size(); ++i) m.positions[shape.vertices[i]] += shape.deltas[i];
      const VertexError e = vertex_error(m, *scan, region);
      j[label] = {{"rms_mm", r3(e.rms_mm)}, {"max_mm", r3(e.max_mm)},
                  {"by_part", ict_parts_error(region, vertex_distances(m, *scan, region))}};
      (std::string(label) == "exported" ? sum_exported : sum_exact) += e.rms_mm;
    }
    shapes.push_back(j);
  }
  json sec;
  sec["file"] = file;
  sec["definition"] =
      "The 14 ARKit eye shapes `palpebra shapes` writes for ICT-FaceKit's neutral head (palpebra method, thesis "
      "calibration, 30 degree look angles, eyes at rest, blink and look-down lifted for linear blending, no "
      "correctives), each as rest + delta against the kit's shape of the same meaning, over the vertices the scan "
      "moves by more than 0.1 mm (eyeballs excluded). 'exact' is the engine's shape before the clearance lift. The "
      "angles are the export's, not fitted per shape as in section 3.";
  sec["shapes"] = shapes;
  sec["mean_rms_mm"] = {{"exported", r3(sum_exported / double(exported.shapes.size()))},
                        {"exact", r3(sum_exact / double(exported.shapes.size()))}};
  return sec;
}

}  // namespace palpebra::cli
