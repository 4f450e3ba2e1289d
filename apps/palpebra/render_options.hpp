// Options and helpers shared by the commands that render (render, animate, demo).
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "palpebra/error.hpp"
#include "palpebra/lids/eyelid_engine.hpp"
#include "palpebra/render/renderer.hpp"

namespace palpebra::cli {

struct RenderOptions {
  std::string camera = "left-eye";
  std::string size = "1280x720";
  std::string iris_colour;  // "R,G,B" in [0, 1]; empty: the renderer's default
  std::string quality = "high";  // --quality fast|high (render/renderer.hpp's Quality)
  bool still = false;            // a still image: high quality multisamples (render)
};

void add_render_options(CLI::App& sub, RenderOptions& options, const std::string& default_camera);

// Parses "WxH" (each 16..8192).
Result<std::array<int, 2>> parse_size(const std::string& text);

// A headless renderer for the options' size and look.
Result<std::unique_ptr<render::Renderer>> make_renderer(const RenderOptions& options);

// Poses `head` with `engine` for `state` into `posed` (which starts as the rest
// mesh), uploads it, and renders the named camera.
Result<render::Image> render_state(render::Renderer& renderer, const Head& head, const EyelidEngine& engine,
                                   const LidState& state, const std::string& camera, Mesh& posed, bool upload_all);

}  // namespace palpebra::cli
