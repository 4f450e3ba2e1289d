// The demo video's frame (`palpebra demo`): the whole face on the left, both
// eyes close up on the right (one above the other, each at least 40 % of the
// frame's height), a caption strip along the bottom with the state: mode,
// each eye's gaze yaw and pitch, blink, the action units under way, pupils.
//
//   +--------------------+-----------+
//   |                    | right eye |
//   |        face        +-----------+
//   |                    | left eye  |
//   +--------------------+-----------+
//   | caption: mode, gaze, blink, AUs |
//   +--------------------------------+
#pragma once

#include <array>
#include <string>

#include "palpebra/behaviour/behaviour_engine.hpp"
#include "palpebra/error.hpp"
#include "palpebra/lids/eyelid_engine.hpp"
#include "palpebra/render/renderer.hpp"

namespace palpebra::cli {

struct DemoLayout {
  int width = 0, height = 0;
  // In GL's convention (pixels, origin bottom-left), as Renderer::render_views takes them.
  render::Viewport face, right_eye, left_eye;
  int caption_height = 0;  // the strip's rows at the image's bottom
};

// The layout of a width x height frame (1920x1080 for the demo; any size of
// at least 320x180). The close-ups are the head's right eye (-X; on the left
// in the face) above and its left eye below.
DemoLayout demo_layout(int width, int height);

// Image rows (top first) of a viewport's rectangle: {x, y_top, width, height}.
std::array<int, 4> image_rect(const DemoLayout& layout, const render::Viewport& v);

// The three views: the named face camera, and each eye's close-up (the named
// eye camera brought in so the eye spans most of its panel's width).
Result<std::array<render::View, 3>> demo_views(const Head& head, const DemoLayout& layout);

// The caption's two lines for a frame in `mode` (demo_script.hpp).
std::array<std::string, 2> demo_caption(const FrameState& frame, const std::string& mode);

// Poses `frame` into `posed` (upload as render_state does: the whole mesh on
// the first frame), renders the views into `renderer` (of the layout's size),
// labels the close-ups and draws the caption.
Result<render::Image> render_demo_frame(render::Renderer& renderer, const EyelidEngine& engine, const FrameState& frame,
                                        const std::string& mode, Mesh& posed, bool first_frame,
                                        const DemoLayout& layout, const std::array<render::View, 3>& views);

}  // namespace palpebra::cli
