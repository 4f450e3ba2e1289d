// The viewer's command line (viewer_options.hpp).
#include "viewer_options.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>

#include "palpebra/expressions/expression_text.hpp"

namespace palpebra::viewer {
namespace {

bool parse_size(const std::string& s, int& w, int& h) {
  return std::sscanf(s.c_str(), "%dx%d", &w, &h) == 2 && w > 0 && h > 0;
}

// The start expression of --emotion, then --au on top; its action units set
// the sliders (and what R resets them to).
std::optional<int> set_start_expression(App& app, const std::string& emotion_text, const std::string& au_text) {
  Expression start;
  if (!emotion_text.empty()) {
    auto e = parse_emotion(emotion_text);
    if (!e) {
      std::fprintf(stderr, "palpebra-viewer: --emotion: %s\n", e.error().message.c_str());
      return 2;
    }
    start = *e;
  }
  if (!au_text.empty()) {
    auto a = parse_action_units(au_text);
    if (!a) {
      std::fprintf(stderr, "palpebra-viewer: --au: %s\n", a.error().message.c_str());
      return 2;
    }
    start = combine_expressions(start, *a);
  }
  for (size_t i = 0; i < kActionUnitCount; ++i)
    for (size_t sd = 0; sd < 2; ++sd) app.au[i][sd] = app.au_start[i][sd] = float(start.intensity[i][sd]);
  app.expression_panel_open = !start.is_zero();
  app.au_per_side = false;
  for (size_t i = 0; i < kActionUnitCount; ++i) app.au_per_side |= app.au[i][0] != app.au[i][1];
  return std::nullopt;
}

}  // namespace

std::optional<int> parse_viewer_options(int argc, char** argv, App& app, ViewerOptions& o) {
  CLI::App cli{"palpebra-viewer: eyes and lids that follow the mouse"};
  std::string method_name = "palpebra", size = "1280x720";
  cli.add_option("--head", app.head_spec, "default (the scanned ICT-FaceKit head), builtin (the procedural head), or a head mesh file (OBJ/glTF)")
      ->capture_default_str();
  cli.add_option("--units", app.units, "units of the head file: mm, cm or m")->check(CLI::IsMember({"mm", "cm", "m"}));
  cli.add_option("--rig", app.rig, "rig file written by `palpebra rig` for --head (default: rig the head on the fly)");
  cli.add_option("--method", method_name, "lid method: " + lid_method_list());
  cli.add_option("--split", app.split, "1, 2 or 4 panels side by side (gaze-locked)")->check(CLI::IsMember({1, 2, 4}));
  cli.add_option("--size", size, "window size WxH");
  cli.add_option("--frames", o.frames, "run this many frames, then exit (with --screenshot)")->check(CLI::NonNegativeNumber);
  cli.add_option("--screenshot", o.screenshot, "PNG written after --frames frames");
  cli.add_flag("--screenshot-ui", o.screenshot_ui, "include the control panel in screenshots");
  std::string au_text, emotion_text;
  cli.add_option("--au", au_text, "start with these action units, e.g. 1:0.5,5L:1 (supported: " + supported_action_units() + ")");
  cli.add_option("--emotion", emotion_text, "start with a basic emotion NAME[:intensity] (" + supported_emotions() + ")");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e);
  }
  app.rig_head = app.head_spec;
  if (std::optional<int> exit = set_start_expression(app, emotion_text, au_text)) return exit;
  if (!parse_size(size, o.width, o.height)) {
    std::fprintf(stderr, "palpebra-viewer: --size '%s': expected WxH, e.g. 1280x720\n", size.c_str());
    return 2;
  }
  auto method = lid_method_from_name(method_name);
  if (!method) {
    std::fprintf(stderr, "palpebra-viewer: --method '%s': expected one of %s\n", method_name.c_str(),
                 lid_method_list().c_str());
    return 2;
  }
  app.method_index = int(std::find(kMethods.begin(), kMethods.end(), *method) - kMethods.begin());
  if (!o.screenshot.empty() && o.frames == 0) o.frames = 1;
  return std::nullopt;
}

}  // namespace palpebra::viewer
