// `palpebra animate`: behaviour (a spec, a gaze CSV or a Live Link Face capture)
// through the eyelid engine, out as animated glTF, video, state CSV, Live Link CSV.
#include <cstdio>

#include "animation_job.hpp"
#include "calibration_options.hpp"
#include "gaze_options.hpp"
#include "commands.hpp"
#include "head_source.hpp"
#include "palpebra/behaviour/imported_gaze.hpp"
#include "palpebra/io/behaviour_spec_file.hpp"
#include "palpebra/io/gaze_csv.hpp"
#include "palpebra/io/gaze_timeline.hpp"
#include "palpebra/io/livelink_csv.hpp"

namespace palpebra::cli {

namespace {
struct AnimateOptions {
  HeadOptions head;
  RenderOptions render;
  std::string spec, gaze, livelink;
  double livelink_fps = 60;
  std::string livelink_convention = "auto";  // device | flipped | auto (io/livelink_csv.hpp)
  std::string livelink_blink_dip = "hold";   // hold | keep
  std::string method = "palpebra";
  std::string calibration, targets = "thesis";
  std::string out, video, frames, csv, livelink_out;
  uint64_t seed = 1;
  double blink_rate = 17;
  std::string light;       // --light CD_M2 ("" = the spec's, or the default)
  GazeOptions expression;  // --au / --emotion, held over the whole clip
  MorphTolerance fit;      // --fit-rms-mm / --fit-max-mm
};

int fail(const std::string& m) {
  std::fprintf(stderr, "palpebra animate: error: %s\n", m.c_str());
  return 1;
}

// The recording on an even frame grid (io/gaze_timeline.hpp: kept when it is
// already even, else interpolated linearly), so the glb, the video and the
// state CSV all follow the input's own timeline; then lid saccades and, without
// a blink column, generated blinks.
Result<Animation> from_recording(const std::string& name, const io::GazeRecording& recorded, const AnimateOptions& o,
                                 std::optional<double> light) {
  Result<io::UniformGaze> uniform = io::uniform_gaze_timeline(name, recorded);
  if (!uniform) return uniform.error();
  if (uniform->resampled)
    std::fprintf(stderr, "palpebra animate: %s: uneven sample times; resampled onto %zu frames at %.6g fps\n",
                 name.c_str(), uniform->recording.samples.size(), uniform->fps);
  const io::GazeRecording& rec = uniform->recording;
  ImportedGazeOptions io_options;
  io_options.seed = o.seed;
  io_options.blink.rate_per_min = o.blink_rate;
  if (light) io_options.pupil.light_cd_m2 = *light;
  ImportedGazeAnimator animator(io_options);
  Animation a;
  a.fps = uniform->fps;
  for (const io::GazeSample& s : rec.samples)
    a.frames.push_back(rec.has_blink ? animator.step(s.t_s, s.gaze, s.blink) : animator.step(s.t_s, s.gaze));
  return a;
}

int run_animate(const AnimateOptions& o) {
  const int sources = int(!o.spec.empty()) + int(!o.gaze.empty()) + int(!o.livelink.empty());
  if (sources != 1) return fail("give exactly one of --spec FILE, --gaze FILE.csv or --livelink FILE.csv");
  if (o.out.empty() && o.video.empty() && o.frames.empty() && o.csv.empty() && o.livelink_out.empty())
    return fail("nothing to write: give --out FILE.glb, --video FILE.mp4, --frames DIR, --csv FILE.csv or --livelink-out FILE.csv");
  const Result<LidMethod> method = method_option(o.method);
  if (!method) return fail(method.error().message);
  if (!(o.blink_rate >= 0 && o.blink_rate <= 120)) return fail("--blink-rate: expected blinks per minute in [0, 120]");
  Result<std::optional<double>> light = parse_light_option(o.light);
  if (!light) return fail(light.error().message);
  Result<Expression> held = expression_from(o.expression);
  if (!held) return fail(held.error().message);
  Result<Head> head = load_head(o.head);
  if (!head) return fail(head.error().message);

  Animation anim;
  if (!o.spec.empty()) {
    Result<BehaviourSpec> spec = io::load_behaviour_spec(o.spec);
    if (!spec) return fail(spec.error().message);
    if (*light) spec->pupil.light_cd_m2 = **light;
    Result<std::vector<FrameState>> frames = simulate(*spec, head->rig.eyeballs());
    if (!frames) return fail(o.spec + ": " + frames.error().message);
    anim.fps = spec->fps;
    anim.frames = std::move(*frames);
  } else if (!o.gaze.empty()) {
    Result<io::GazeRecording> rec = io::read_gaze_csv(o.gaze);
    if (!rec) return fail(rec.error().message);
    Result<Animation> a = from_recording(o.gaze, *rec, o, *light);
    if (!a) return fail(a.error().message);
    anim = std::move(*a);
  } else {
    Result<io::LiveLinkCapture> cap = io::read_livelink_csv(o.livelink, o.livelink_fps);
    if (!cap) return fail(cap.error().message);
    io::LiveLinkImportOptions import_options;
    import_options.convention = o.livelink_convention == "device"    ? io::LiveLinkConvention::device
                        : o.livelink_convention == "flipped" ? io::LiveLinkConvention::flipped
                                                             : io::LiveLinkConvention::automatic;
    import_options.blink_dip = o.livelink_blink_dip == "keep" ? io::BlinkDip::keep : io::BlinkDip::hold;
    const io::LiveLinkGaze gaze = io::import_livelink_gaze(*cap, import_options);
    // The cross-check's findings (rotations against the eyeLook* curves), then what was done.
    for (const std::string& w : gaze.warnings)
      std::fprintf(stderr, "palpebra animate: warning: %s: %s\n", o.livelink.c_str(), w.c_str());
    if (gaze.from_curves)
      std::fprintf(stderr, "palpebra animate: %s: no eye rotations; gaze from the eyeLook* curves at 30° full scale\n",
                   o.livelink.c_str());
    if (gaze.held_blinks)
      std::fprintf(stderr,
                   "palpebra animate: %s: gaze held through %zu blink span%s (the tracker's blink dip; "
                   "--livelink-blink-dip keep keeps it)\n",
                   o.livelink.c_str(), gaze.held_blinks, gaze.held_blinks == 1 ? "" : "s");
    Result<Animation> a = from_recording(o.livelink, gaze.recording, o, *light);
    if (!a) return fail(a.error().message);
    anim = std::move(*a);
  }
  // Imported angles beyond the eye's range are clamped, with one warning.
  size_t clamped = 0;
  for (FrameState& f : anim.frames) {
    std::vector<std::string> w;
    f.gaze = clamp_gaze(f.gaze, GazeLimits{}, &w);
    clamped += w.empty() ? 0 : 1;
  }
  if (clamped) std::fprintf(stderr, "palpebra animate: warning: %zu frames had gaze beyond the eye's range; clamped\n", clamped);
  // --au / --emotion layer over every frame (on top of the spec's schedule).
  if (!held->is_zero())
    for (FrameState& f : anim.frames) f.expression = combine_expressions(f.expression, *held);
  for (const FrameState& f : anim.frames)
    if (Result<LidState> v = validate_lid_state(f); !v) return fail(v.error().message);

  Result<EyelidEngine> engine = make_engine(*head, *method, o.calibration, o.targets);
  if (!engine) return fail(engine.error().message);
  std::fprintf(stderr, "palpebra animate: %zu frames at %.3g fps, method %s\n", anim.frames.size(), anim.fps,
               lid_method_name(*method));
  if (!o.out.empty()) {
    Result<GlbReport> r = write_animation_glb(o.out, *head, *engine, anim, o.fit);
    if (!r) return fail(r.error().message);
    std::fprintf(stderr,
                 "palpebra animate: wrote %s (%zu morph targets, %zu named; fit %.4f mm RMS, %.4f mm max; %zu poses in "
                 "%zu pass%s)\n",
                 o.out.c_str(), r->targets, r->named_targets, r->rms_mm, r->max_mm, r->posed_frames, r->passes,
                 r->passes == 1 ? "" : "es");
  }
  if (!o.csv.empty()) {
    if (Result<void> r = write_animation_state_csv(o.csv, *head, *engine, anim); !r) return fail(r.error().message);
    std::fprintf(stderr, "palpebra animate: wrote %s\n", o.csv.c_str());
  }
  if (!o.livelink_out.empty()) {
    if (Result<void> r = write_animation_livelink(o.livelink_out, anim); !r) return fail(r.error().message);
    std::fprintf(stderr, "palpebra animate: wrote %s\n", o.livelink_out.c_str());
  }
  if (!o.video.empty()) {
    if (Result<void> r = write_animation_video(o.video, *head, *engine, anim, o.render); !r) return fail(r.error().message);
    std::fprintf(stderr, "palpebra animate: wrote %s\n", o.video.c_str());
  }
  if (!o.frames.empty()) {
    if (Result<void> r = write_animation_frames(o.frames, *head, *engine, anim, o.render); !r) return fail(r.error().message);
    std::fprintf(stderr, "palpebra animate: wrote %zu frames to %s\n", anim.frames.size(), o.frames.c_str());
  }
  return 0;
}
}  // namespace

void add_animate_command(CLI::App& app, Runner& run) {
  auto o = std::make_shared<AnimateOptions>();
  CLI::App* sub = app.add_subcommand("animate", "Animate eyes and lids from a behaviour spec, a gaze CSV or a Live Link Face CSV");
  add_head_options(*sub, o->head);
  add_render_options(*sub, o->render, "eyes");
  add_expression_options(*sub, o->expression);
  sub->add_option("--spec", o->spec, "behaviour spec (.toml or .json; see docs/behaviour-spec.md)");
  sub->add_option("--gaze", o->gaze, "gaze CSV: t_s,yaw_deg,pitch_deg[,yaw_r_deg,pitch_r_deg][,blink]");
  sub->add_option("--livelink", o->livelink, "Live Link Face CSV capture");
  sub->add_option("--livelink-fps", o->livelink_fps, "timecode frame rate of the Live Link capture (--livelink-out writes on a 60 fps base)")->capture_default_str();
  sub->add_option("--livelink-convention", o->livelink_convention,
                  "how the capture's eye rotations turn: device (Live Link Face's: pitch + down, yaw + toward the "
                  "subject's right), flipped (both the other way), auto (follow the eyeLook* curves where decisive, "
                  "else device)")
      ->capture_default_str()
      ->check(CLI::IsMember({"device", "flipped", "auto"}));
  sub->add_option("--livelink-blink-dip", o->livelink_blink_dip,
                  "the tracker's downward gaze during blinks: hold (gaze held through each blink, EyeBlink > 0.5 "
                  "widened by 30 ms) or keep")
      ->capture_default_str()
      ->check(CLI::IsMember({"hold", "keep"}));
  sub->add_option("--method", o->method, method_option_help())->capture_default_str();
  sub->add_option("--calibration", o->calibration, "calibration tables from `palpebra calibrate --out`");
  sub->add_option("--targets", o->targets, "targets to calibrate on the fly")->capture_default_str();
  sub->add_option("--seed", o->seed, "seed for generated blinks on recorded gaze")->capture_default_str();
  sub->add_option("--blink-rate", o->blink_rate, "blinks per minute added to recorded gaze without a blink column")
      ->capture_default_str();
  sub->add_option("--light", o->light, kLightHelp)->type_name("CD_M2");
  sub->add_option("--out", o->out, "animated glTF (.glb)");
  sub->add_option("--fit-rms-mm", o->fit.rms_mm,
                  "morph-basis fit tolerance, RMS over the lid region (mm); the .glb export fails when missed")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));
  sub->add_option("--fit-max-mm", o->fit.max_mm,
                  "morph-basis fit tolerance, worst lid vertex in any frame (mm); the .glb export fails when missed")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 10.0));
  sub->add_option("--video", o->video, "MP4 video (H.264)");
  sub->add_option("--frames", o->frames, "PNG frames (frame_00000.png, ...) into this folder");
  sub->add_option("--csv", o->csv, "state CSV, one row per frame");
  sub->add_option("--livelink-out", o->livelink_out,
                  "Live Link Face CSV of the eye curves and rotations (device convention: pitch + down, yaw + toward "
                  "the subject's right)");
  sub->callback([o, &run] { run = [o] { return run_animate(*o); }; });
}

}  // namespace palpebra::cli
