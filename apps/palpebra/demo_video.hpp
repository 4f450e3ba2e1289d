// The demo's video (`palpebra demo`): every frame of the script laid out as
// demo_frame.hpp draws it, encoded to H.264, with the progress bar's frames/s.
#pragma once

#include <string>

#include "animation_job.hpp"
#include "demo_script.hpp"
#include "palpebra/render/video_writer.hpp"

namespace palpebra::cli {

// The encoder settings the demo uses: x264 "veryfast" at CRF 20 (docs/rendering.md
// has the measured cost of each preset at 1920x1080).
render::VideoOptions demo_video_options(double fps);

// What write_demo_video measured, for the bench: from the end of the first
// frame (which compiles the programs) to the encoder's close.
struct DemoVideoTiming {
  double wall_s_after_first = 0;
  double cpu_s_after_first = 0;  // this process (all threads) and ffmpeg
};

// Renders `animation` (the frames of `script`) at `render.size` (1920x1080 by
// default) and `render.quality`, and writes `path`. With `max_frames` >= 0 only
// that many frames (the bench's sample). Returns the frames written.
Result<long> write_demo_video(const std::string& path, const Head& head, const EyelidEngine& engine,
                              const Animation& animation, const DemoScript& script, const RenderOptions& render,
                              long max_frames = -1, bool progress = true, DemoVideoTiming* timing = nullptr);

}  // namespace palpebra::cli
