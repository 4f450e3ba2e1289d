// apps/viewer/viewer_options.hpp: the viewer's command line (viewer_options.cpp).
#pragma once

#include <optional>
#include <string>

#include "viewer_app.hpp"

namespace palpebra::viewer {

struct ViewerOptions {
  int width = 1280, height = 720;  // window size (--size)
  int frames = 0;                  // run this many frames, then exit (0: until closed)
  std::string screenshot;          // PNG written after the last of --frames
  bool screenshot_ui = false;      // include the control panel in screenshots
};

// Parses the command line into `app` (head, rig, split, method, start
// expression) and `options`. Returns the exit code when the viewer must stop
// now (--help: 0; a bad option: its message on stderr and 2 or CLI11's code).
std::optional<int> parse_viewer_options(int argc, char** argv, App& app, ViewerOptions& options);

}  // namespace palpebra::viewer
