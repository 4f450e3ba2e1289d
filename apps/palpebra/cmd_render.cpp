// `palpebra render`: a headless picture of a pose, or a labelled grid comparing methods.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "calibration_options.hpp"
#include "compare_grid.hpp"
#include "commands.hpp"
#include "gaze_options.hpp"
#include "head_source.hpp"
#include "palpebra/render/camera.hpp"
#include "palpebra/render/compose_grid.hpp"
#include "palpebra/render/mask_label.hpp"
#include "render_options.hpp"

namespace palpebra::cli {

namespace {
struct RenderCommandOptions {
  HeadOptions head;
  GazeOptions gaze;
  RenderOptions render;
  std::string method = "palpebra";
  std::string compare;  // comma-separated methods
  std::string pitches;  // comma-separated pitches: one grid row each
  std::string calibration;
  std::string targets = "thesis";
  std::string out;
  std::string mask;
};

int fail(const std::string& m) {
  std::fprintf(stderr, "palpebra render: error: %s\n", m.c_str());
  return 1;
}

Result<std::vector<LidMethod>> methods_of(const RenderCommandOptions& o) {
  std::vector<LidMethod> out;
  std::string list = o.compare.empty() ? o.method : o.compare;
  std::stringstream ss(list);
  for (std::string name; std::getline(ss, name, ',');) {
    auto m = lid_method_from_name(name);
    if (!m) return Error{"'" + name + "': unknown method; expected one of " + lid_method_list()};
    out.push_back(*m);
  }
  if (out.empty()) return Error{"--compare: expected a comma-separated list of methods"};
  return out;
}

int run_render(const RenderCommandOptions& o) {
  if (o.out.empty()) return fail("--out FILE.png is required");
  Result<std::vector<LidMethod>> methods = methods_of(o);
  if (!methods) return fail(methods.error().message);
  Result<Head> head = load_head(o.head);
  if (!head) return fail(head.error().message);
  std::vector<std::string> warnings;
  Result<LidState> state = lid_state_from(o.gaze, *head, warnings);
  if (!state) return fail(state.error().message);
  for (const std::string& w : warnings) std::fprintf(stderr, "palpebra render: warning: %s\n", w.c_str());
  if (Result<LidState> valid = validate_lid_state(*state); !valid) return fail(valid.error().message);
  Result<std::unique_ptr<render::Renderer>> renderer = make_renderer(o.render);
  if (!renderer) return fail(renderer.error().message);
  if (Result<render::Camera> cam = render::named_camera(o.render.camera, head->mesh, head->rig, 1.f); !cam)
    return fail(cam.error().message);

  // One grid row per pitch (--pitches), one column per method.
  std::vector<double> pitches;
  if (o.pitches.empty()) {
    pitches.push_back(state->gaze[Side::left].pitch_deg);
  } else {
    std::stringstream ss(o.pitches);
    for (std::string p; std::getline(ss, p, ',');) {
      char* end = nullptr;
      const double v = std::strtod(p.c_str(), &end);
      if (p.empty() || *end != 0 || !std::isfinite(v) || v < -90 || v > 90)
        return fail("--pitches '" + o.pitches + "': '" + p + "' is not a pitch in degrees");
      pitches.push_back(v);
    }
  }
  std::vector<EyelidEngine> engines;
  for (LidMethod m : *methods) {
    Result<EyelidEngine> engine = make_engine(*head, m, o.calibration, o.targets);
    if (!engine) return fail(engine.error().message);
    engines.push_back(std::move(*engine));
  }
  std::vector<const EyelidEngine*> engine_ptrs;
  for (const EyelidEngine& engine : engines) engine_ptrs.push_back(&engine);
  Result<ComparePanels> rendered = render_compare_panels(**renderer, *head, engine_ptrs, *state,
                                                         o.pitches.empty() ? std::vector<double>{} : pitches,
                                                         !o.pitches.empty(), o.render.camera);
  if (!rendered) return fail(rendered.error().message);
  std::vector<render::Image>& panels = rendered->panels;
  const std::vector<std::string>& labels = rendered->labels;
  render::Image mask;
  if (!o.mask.empty()) {
    auto cam = render::named_camera(o.render.camera, head->mesh, head->rig,
                                    float((*renderer)->width()) / float((*renderer)->height()));
    if (!cam) return fail(cam.error().message);
    mask = render::colourise_mask((*renderer)->render_mask(*cam));
  }
  render::Image out;
  if (o.compare.empty() && pitches.size() == 1) {
    out = std::move(panels.front());
  } else {
    const int n = int(engines.size());
    const int columns = pitches.size() > 1 ? n : (n == 4 ? 2 : std::min(n, 3));
    Result<render::Image> grid = render::compose_grid(panels, labels, columns);
    if (!grid) return fail(grid.error().message);
    out = std::move(*grid);
  }
  if (Result<void> w = render::write_png(out, o.out); !w) return fail(w.error().message);
  if (!o.mask.empty())
    if (Result<void> w = render::write_png(mask, o.mask); !w) return fail(w.error().message);
  std::fprintf(stderr, "palpebra render: wrote %s (%dx%d)\n", o.out.c_str(), out.width, out.height);
  return 0;
}
}  // namespace

void add_render_command(CLI::App& app, Runner& run) {
  auto o = std::make_shared<RenderCommandOptions>();
  CLI::App* sub = app.add_subcommand("render", "Render a pose headless to PNG, or a labelled grid comparing methods");
  add_head_options(*sub, o->head);
  add_gaze_options(*sub, o->gaze);
  add_render_options(*sub, o->render, "left-eye");
  sub->add_option("--method", o->method, "lid method: " + lid_method_list())->capture_default_str();
  sub->add_option("--compare", o->compare, "comma-separated methods to render side by side, labelled");
  sub->add_option("--calibration", o->calibration, "calibration tables from `palpebra calibrate --out`");
  sub->add_option("--targets", o->targets, "targets to calibrate on the fly")->capture_default_str();
  sub->add_option("--pitches", o->pitches, "comma-separated pitches (deg): one grid row each, e.g. 15,-15");
  sub->add_option("--mask", o->mask, "also write the part mask (sclera, iris, pupil, skin) as a colour PNG");
  sub->add_option("--out", o->out, "output PNG")->required();
  sub->callback([o, &run] { run = [o] { return run_render(*o); }; });
}

}  // namespace palpebra::cli
