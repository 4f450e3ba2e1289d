// `palpebra evaluate`, section 6: a picture per basic emotion, and its measured signature.
#include "evaluation_expressions.hpp"

#include <cstdio>

#include "palpebra/expressions/emotion.hpp"
#include "palpebra/expressions/expression_text.hpp"
#include "palpebra/lids/lid_measurements.hpp"
#include "palpebra/render/compose_grid.hpp"
#include "render_options.hpp"

namespace palpebra::cli {

using nlohmann::json;

Result<json> expressions_section(const BuiltinSetup& setup, const std::filesystem::path& dir, const std::string& file) {
  const Head& head = *setup.head;
  const EyelidEngine& engine = setup.engine(LidMethod::palpebra);
  RenderOptions ro;
  ro.still = true;  // figures are stills: high quality multisamples
  ro.size = "400x300";
  ro.camera = "face";
  Result<std::unique_ptr<render::Renderer>> renderer = make_renderer(ro);
  if (!renderer) return Error{"expressions: " + renderer.error().message};
  const FaceMuscles& fm = engine.face_muscles();
  const SideMuscles& left = fm.sides[0];
  const auto clearance = clearance_vertices(head.mesh, head.rig.eyes[0]);
  auto brow_rise = [&](const Mesh& posed, uint32_t v) {
    return double(fm.frame.to_local(posed.positions[v]).y() - fm.frame.to_local(head.mesh.positions[v]).y());
  };
  std::vector<render::Image> panels;
  std::vector<std::string> labels;
  json rows = json::array();
  EyeMeasurement neutral;
  for (int i = -1; i < int(kAllEmotions.size()); ++i) {
    LidState s;
    std::string name = "neutral";
    if (i >= 0) {
      s.expression = emotion_expression(kAllEmotions[size_t(i)], 1.0).value();
      name = emotion_name(kAllEmotions[size_t(i)]);
    }
    Mesh posed = head.mesh;
    Result<render::Image> img = render_state(**renderer, head, engine, s, ro.camera, posed, true);
    if (!img) return Error{"expressions: " + img.error().message};
    panels.push_back(std::move(*img));
    labels.push_back(name);
    const EyeMeasurement m = measure_eye(head.mesh, posed, head.rig.eyes[0], s.gaze.eye[0], clearance);
    if (i < 0) {
      neutral = m;
      continue;
    }
    rows.push_back({{"emotion", name},
                    {"action_units", format_action_units(s.expression)},
                    {"upper_lid_rise_mm", m.upper_lid_mm - neutral.upper_lid_mm},
                    {"aperture_change_mm", m.aperture_mm - neutral.aperture_mm},
                    {"medial_brow_rise_mm", brow_rise(posed, left.brow_medial)},
                    {"lateral_brow_rise_mm", brow_rise(posed, left.brow_lateral)},
                    {"cheek_rise_mm", brow_rise(posed, left.cheek)},
                    {"min_clearance_mm", m.min_clearance_mm}});
  }
  Result<render::Image> grid = render::compose_grid(panels, labels, 4);
  if (!grid) return Error{"expressions: " + grid.error().message};
  if (Result<void> w = render::write_png(*grid, dir / file); !w) return w.error();
  return json{{"file", file}, {"method", "palpebra"}, {"camera", ro.camera}, {"intensity", 1.0}, {"emotions", rows}};
}

void expressions_md(std::ostream& s, const json& x) {
  s << "## 6. Expressions around the eyes\n\n![emotions](" << x["file"].get<std::string>()
    << ")\n\nThe six basic emotions at intensity 1 on the built-in head (" << x["method"].get<std::string>()
    << " method, primary gaze; FACS action units made by muscles, docs/expressions.md). Left eye and brow, "
       "face frame, from neutral:\n\n"
       "| emotion | AUs | upper lid (mm) | aperture (mm) | medial brow (mm) | brow tail (mm) | cheek (mm) | min clearance (mm) |\n"
       "|---|---|---|---|---|---|---|---|\n";
  for (const json& r : x["emotions"]) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "| %s | %s | %+.2f | %+.2f | %+.2f | %+.2f | %+.2f | %.3f |\n",
                  r["emotion"].get<std::string>().c_str(), r["action_units"].get<std::string>().c_str(),
                  r["upper_lid_rise_mm"].get<double>(), r["aperture_change_mm"].get<double>(),
                  r["medial_brow_rise_mm"].get<double>(), r["lateral_brow_rise_mm"].get<double>(),
                  r["cheek_rise_mm"].get<double>(), r["min_clearance_mm"].get<double>());
    s << buf;
  }
  s << "\n";
}

}  // namespace palpebra::cli
