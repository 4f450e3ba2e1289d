// The animation pipeline shared by `animate` and `demo`: frames of behaviour in,
// an animated glTF, a video, a state CSV and a Live Link Face CSV out.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "palpebra/behaviour/behaviour_engine.hpp"
#include "palpebra/error.hpp"
#include "palpebra/lids/eyelid_engine.hpp"
#include "palpebra/lids/morph_basis.hpp"
#include "render_options.hpp"

namespace palpebra::cli {

struct Animation {
  double fps = 30;
  std::vector<FrameState> frames;
};

// `--light CD_M2` (animate, demo): the luminance the pupils adapt to, a number
// in [1e-6, 1e6] cd/m^2 (the range validate() allows for pupil.light_cd_m2);
// nullopt for "" (not given). The error names the option.
Result<std::optional<double>> parse_light_option(const std::string& text);
constexpr const char* kLightHelp =
    "luminance the pupils adapt to (cd/m^2, 1e-6 to 1e6; overrides the spec's pupil.light_cd_m2; default 100)";
struct GlbReport {
  size_t targets = 0, named_targets = 0;
  double rms_mm = 0, max_mm = 0;  // morph-basis reconstruction error over the lid region
  size_t sampled_frames = 0;      // frames the residual targets were learnt from
  size_t passes = 0;              // fitting passes over every frame (1 unless a frame missed the tolerance)
  size_t posed_frames = 0;        // engine poses spent on the fit
};

// Animated glTF: eye nodes with rotations, lid morph targets fitted to the exact
// deformation (named ARKit-style targets, then residuals). Poses every frame
// once (all cores); the same animation gives the same bytes. When the fit
// misses `tolerance` (by default 0.05 mm RMS and 0.2 mm max over the lid
// region) even with the largest basis, it is an error naming both, and no file
// is written.
Result<GlbReport> write_animation_glb(const std::string& path, const Head& head, const EyelidEngine& engine,
                                      const Animation& animation, const MorphTolerance& tolerance = {});

// MP4 through the renderer and ffmpeg, with a progress bar on stderr.
Result<void> write_animation_video(const std::string& path, const Head& head, const EyelidEngine& engine,
                                   const Animation& animation, const RenderOptions& render);

// PNG frames (frame_00000.png, ...) in `directory`, with a progress bar.
Result<void> write_animation_frames(const std::string& directory, const Head& head, const EyelidEngine& engine,
                                    const Animation& animation, const RenderOptions& render);

// One row per frame: gaze, blink, measured lid displacement and aperture, events.
Result<void> write_animation_state_csv(const std::string& path, const Head& head, const EyelidEngine& engine,
                                       const Animation& animation);

// The eye curves and rotations as Live Link Face CSV.
Result<void> write_animation_livelink(const std::string& path, const Animation& animation);

}  // namespace palpebra::cli
