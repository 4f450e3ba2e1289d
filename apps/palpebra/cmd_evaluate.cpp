// `palpebra evaluate`: the thesis's evaluation, reproduced, and the evaluations
// it could not run; writes DIR/report.md, DIR/report.json, DIR/accuracy.md and
// the figures as PNG. Everything is staged in a hidden folder and moved into
// DIR only when the whole run succeeded (no partial output).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <system_error>

#include "commands.hpp"
#include "compare_grid.hpp"
#include "evaluation_expressions.hpp"
#include "evaluation_report.hpp"
#include "evaluation_sections.hpp"
#include "evaluation_shapes.hpp"
#include "evaluation_seam.hpp"
#include "gnuplot.hpp"
#include "palpebra/io/data_dir.hpp"
#include "palpebra/io/scanned_head.hpp"
#include "palpebra/render/compose_grid.hpp"
#include "progress_bar.hpp"
#include "render_options.hpp"

namespace palpebra::cli {

namespace {
namespace fs = std::filesystem;
using nlohmann::json;

struct EvaluateOptions {
  std::string out = "evaluation";
  std::string ict;  // empty: the shipped scanned head's morph targets; else a folder of the kit's OBJs
};

int fail(const std::string& m) {
  std::fprintf(stderr, "palpebra evaluate: error: %s\n", m.c_str());
  return 1;
}

Result<void> write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
  out.close();
  if (!out) return Error{p.string() + ": cannot write"};
  return {};
}

int run_evaluate(const EvaluateOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  Result<std::string> terminal = gnuplot_png_terminal();
  if (!terminal) return fail(terminal.error().message);
  const fs::path out = o.out;
  if (!o.ict.empty() && !fs::exists(fs::path(o.ict) / "generic_neutral_mesh.obj"))
    return fail("--ict " + o.ict + ": no generic_neutral_mesh.obj there (expected the ICT-FaceKit folder)");
  // The scan: the shipped scanned head with its eye shapes, or the kit's OBJs.
  std::string scan_source = o.ict;
  if (o.ict.empty()) {
    Result<fs::path> file = io::find_shipped_head(std::string(io::kScannedHeadFile));
    if (!file) return fail("scan: " + file.error().message);
    scan_source = file->string();
  }
  Result<io::MeshWithTargets> kit = o.ict.empty() ? io::load_scanned_head() : io::load_ict_kit(o.ict);
  if (!kit) return fail("scan: " + kit.error().message);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) return fail(out.string() + ": cannot create the output folder");
  const fs::path stage = out / ".evaluate-partial";
  fs::remove_all(stage, ec);
  fs::create_directories(stage, ec);
  if (ec) return fail(stage.string() + ": cannot create: " + ec.message());
  struct Cleanup {
    fs::path p;
    ~Cleanup() {
      std::error_code e;
      fs::remove_all(p, e);
    }
  } cleanup{stage};

  const long total = 2 + 1 + long(scan_section_steps()) + 1 + 1 + 3 + 4 + 1 + 1;
  long done = 0;
  ProgressBar bar(total, "evaluate");
  const Tick tick = [&](const std::string&) { bar.update(++done); };

  Result<BuiltinSetup> setup = make_builtin_setup();
  if (!setup) return fail(setup.error().message);
  tick("built-in head calibrated");
  json report;
  report["palpebra_version"] = "0.1.0";
  report["table_4_2"] = table_4_2_section(*setup);
  tick("table 4.2");

  // 2. Figs. 4.6-4.9: the compare grid, rows up 15, down 15, up 7.5, down 7.5.
  {
    RenderOptions ro;
    ro.still = true;  // figures are stills: high quality multisamples
    ro.size = "480x300";
    Result<std::unique_ptr<render::Renderer>> renderer = make_renderer(ro);
    if (!renderer) return fail("figures: " + renderer.error().message);
    std::vector<const EyelidEngine*> engines;
    for (const EyelidEngine& e : setup->engines) engines.push_back(&e);
    const std::vector<double> pitches{15, -15, 7.5, -7.5};
    Result<ComparePanels> panels =
        render_compare_panels(**renderer, *setup->head, engines, LidState{}, pitches, true, ro.camera);
    if (!panels) return fail("figures: " + panels.error().message);
    Result<render::Image> grid = render::compose_grid(panels->panels, panels->labels, int(engines.size()));
    if (!grid) return fail("figures: " + grid.error().message);
    const std::string file = "figures-4-6-to-4-9.png";
    if (Result<void> w = render::write_png(*grid, stage / file); !w) return fail(w.error().message);
    json methods = json::array();
    for (const EyelidEngine* e : engines) methods.push_back(lid_method_name(e->method()));
    report["figures"] = {{"file", file}, {"camera", ro.camera}, {"pitches_deg", pitches}, {"methods", methods},
                         {"labels", panels->labels}, {"thesis_figures", {"4.6", "4.7", "4.8", "4.9"}},
                         {"width", grid->width}, {"height", grid->height}};
    tick("figures");
  }

  // 6. Expressions: a picture per emotion.
  {
    Result<json> ex = expressions_section(*setup, stage, "expressions.png");
    if (!ex) return fail(ex.error().message);
    report["expressions"] = std::move(*ex);
    tick("expressions");
  }

  Result<json> scan = scan_section(*kit, scan_source, tick);
  if (!scan) return fail("scan: " + scan.error().message);
  if (!(*scan)["present"].get<bool>())
    for (size_t i = 1; i < scan_section_steps(); ++i) tick("scan skipped");
  // The closed seam and the folds: closed_seam.<method> is the worse of the two
  // heads (the ICT head when present), folds.<head>.<method> per head.
  {
    std::vector<const EyelidEngine*> engines;
    for (const EyelidEngine& e : setup->engines) engines.push_back(&e);
    Result<SeamAndFolds> builtin = seam_and_folds(engines);
    if (!builtin) return fail("closed seam: " + builtin.error().message);
    json seam = json::object(), by_head = json::object();
    by_head["builtin"] = builtin->closed_seam;
    report["folds"]["builtin"] = builtin->folds;
    if ((*scan)["present"].get<bool>()) {
      by_head["ict"] = (*scan)["closed_seam"];
      report["folds"]["ict"] = (*scan)["folds"];
      scan->erase("closed_seam");
      scan->erase("folds");
    }
    for (const auto& [head_name, methods] : by_head.items())
      for (const auto& [method, m] : methods.items())
        for (const char* k : {"max_gap_mm", "max_overhang_mm", "max_standoff_mm"})
          seam[method][k] = std::max(seam[method].contains(k) ? seam[method][k].get<double>() : 0.0, m[k].get<double>());
    for (auto& [method, m] : seam.items()) m["by_head"] = json::object();
    for (const auto& [head_name, methods] : by_head.items())
      for (const auto& [method, m] : methods.items()) seam[method]["by_head"][head_name] = m;
    report["closed_seam"] = seam;
    report["closed_seam_definition"] = closed_seam_definition();
    report["folds_definition"] = folds_definition();
    tick("closed seam and folds");
  }
  report["scan"] = std::move(*scan);
  // 3c. `palpebra shapes` on the kit's neutral head against its own shapes.
  {
    Result<json> shapes = exported_shapes_section(*kit, stage);
    if (!shapes) return fail("exported shapes: " + shapes.error().message);
    report["exported_shapes"] = std::move(*shapes);
    tick("exported shapes");
  }

  PhysiologyData physiology;
  report["physiology"] = physiology_section(*setup, physiology, tick);
  PenetrationData penetration;
  report["penetration"] = penetration_section(*setup, penetration, tick);

  Result<std::vector<std::string>> plots = write_evaluation_plots(stage, *terminal, physiology, penetration);
  if (!plots) return fail(plots.error().message);
  report["physiology"]["plots"] = {"aperture.png", "lid-displacement.png", "blink.png", "main-sequence.png"};
  report["penetration"]["heat_map"] = "penetration-heatmap.png";
  report["plotter"] = "gnuplot (" + *terminal + " terminal)";
  tick("plots");

  if (auto w = write_text(stage / "report.json", report.dump(2) + "\n"); !w) return fail(w.error().message);
  if (auto w = write_text(stage / "report.md", report_markdown(report)); !w) return fail(w.error().message);
  if (auto w = write_text(stage / "accuracy.md", accuracy_markdown(report, "docs/images/evaluation-aperture.png")); !w)
    return fail(w.error().message);
  bar.finish();

  // Move everything staged into place.
  for (const fs::directory_entry& e : fs::directory_iterator(stage)) {
    const fs::path dest = out / e.path().filename();
    if (fs::is_directory(dest)) fs::remove_all(dest, ec);
    fs::rename(e.path(), dest, ec);
    if (ec) return fail(dest.string() + ": cannot move into place: " + ec.message());
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::fprintf(stderr, "palpebra evaluate: wrote %s/report.md, report.json, accuracy.md and the figures in %.1f s\n",
               out.string().c_str(), s);
  return 0;
}
}  // namespace

void add_evaluate_command(CLI::App& app, Runner& run) {
  auto o = std::make_shared<EvaluateOptions>();
  CLI::App* sub = app.add_subcommand(
      "evaluate", "Run the thesis's evaluation and the ones it could not run; write a report with tables and figures");
  sub->add_option("--out", o->out, "output folder (report.md, report.json, accuracy.md, PNG figures)")->capture_default_str();
  sub->add_option("--ict", o->ict, "ICT-FaceKit folder of the kit's OBJs (default: the shipped scanned head, assets/heads/ict-facekit.glb, and its eye shapes)");
  sub->callback([o, &run] { run = [o] { return run_evaluate(*o); }; });
}

}  // namespace palpebra::cli
