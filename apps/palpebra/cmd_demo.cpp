// `palpebra demo`: the main job. Twenty seconds of the scanned head (or --head):
// listening, a look around, reading, a blink at downgaze, surprise and thinking
// (demo_script.hpp), written as demo.glb, demo.mp4 (demo_frame.hpp's layout:
// the face, both eyes close up, a caption) and demo.csv.
#include <cstdio>
#include <filesystem>

#include "animation_job.hpp"
#include "calibration_options.hpp"
#include "commands.hpp"
#include "demo_script.hpp"
#include "demo_video.hpp"
#include "head_source.hpp"

namespace palpebra::cli {

namespace {
struct DemoOptions {
  HeadOptions head;
  RenderOptions render;
  std::string out = "out";
  std::string method = "palpebra";
  bool no_video = false;
  double fps = 30;
  double duration_s = 20;
  uint64_t seed = 7;
  double light_cd_m2 = 100;  // --light (parsed and checked in run_demo)
  std::string light;
};

int fail(const std::string& m) {
  std::fprintf(stderr, "palpebra demo: error: %s\n", m.c_str());
  return 1;
}

int run_demo(const DemoOptions& options) {
  DemoOptions o = options;
  Result<std::optional<double>> light = parse_light_option(o.light);
  if (!light) return fail(light.error().message);
  if (*light) o.light_cd_m2 = **light;
  const Result<LidMethod> method = method_option(o.method);
  if (!method) return fail(method.error().message);
  std::error_code ec;
  std::filesystem::create_directories(o.out, ec);
  if (ec) return fail(o.out + ": cannot create the output folder: " + ec.message());
  Result<Head> head = load_head(o.head);
  if (!head) return fail(head.error().message);
  const Vec3 eyes_mid = 0.5f * (head->rig.eyes[0].eyeball.centre + head->rig.eyes[1].eyeball.centre);
  const DemoScript script = demo_script(eyes_mid, o.duration_s, o.fps, o.seed, o.light_cd_m2);
  const BehaviourSpec& spec = script.spec;
  Result<std::vector<FrameState>> frames = simulate(spec, head->rig.eyeballs());
  if (!frames) return fail(frames.error().message);
  Animation anim{spec.fps, std::move(*frames)};
  Result<EyelidEngine> engine = make_engine(*head, *method, "");
  if (!engine) return fail(engine.error().message);
  const std::filesystem::path dir(o.out);
  const std::string glb = (dir / "demo.glb").string(), mp4 = (dir / "demo.mp4").string(),
                    csv = (dir / "demo.csv").string();
  Result<GlbReport> r = write_animation_glb(glb, *head, *engine, anim);
  if (!r) return fail(r.error().message);
  std::printf("wrote %s: %zu frames, %zu morph targets (%zu ARKit-named), fit %.4f mm RMS / %.4f mm max\n", glb.c_str(),
              anim.frames.size(), r->targets, r->named_targets, r->rms_mm, r->max_mm);
  if (Result<void> w = write_animation_state_csv(csv, *head, *engine, anim); !w) return fail(w.error().message);
  std::printf("wrote %s\n", csv.c_str());
  if (!o.no_video) {
    if (Result<long> w = write_demo_video(mp4, *head, *engine, anim, script, o.render); !w) return fail(w.error().message);
    std::printf("wrote %s\n", mp4.c_str());
  }
  return 0;
}
}  // namespace

void add_demo_command(CLI::App& app, Runner& run) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* sub = app.add_subcommand(
      "demo", "The main job: 20 s of living eyes (listening, a look around, reading, a blink at downgaze, surprise, "
              "thinking) as demo.glb, demo.mp4 (the face and both eyes close up, captioned) and demo.csv");
  add_head_options(*sub, o->head);
  o->render.size = "1920x1080";
  add_render_options(*sub, o->render, "face");
  sub->remove_option(sub->get_option("--camera"));  // the demo's frame has its own views (demo_frame.hpp)
  sub->add_option("--duration", o->duration_s, "seconds (the script's segments after it are left out)")
      ->capture_default_str()
      ->check(CLI::Range(0.1, 600.0));
  sub->add_option("--out", o->out, "output folder")->capture_default_str();
  sub->add_option("--method", o->method, method_option_help())->capture_default_str();
  sub->add_option("--fps", o->fps, "frames per second")->capture_default_str()->check(CLI::Range(1.0, 240.0));
  sub->add_option("--seed", o->seed, "seed of the idle gaze and blinks")->capture_default_str();
  sub->add_option("--light", o->light, kLightHelp)->type_name("CD_M2");
  sub->add_flag("--no-video", o->no_video, "skip demo.mp4");
  sub->callback([o, &run] { run = [o] { return run_demo(*o); }; });
}

}  // namespace palpebra::cli
