// `palpebra demo`: the main job. Ten seconds of the scanned head (or --head) in
// listening mode: a scripted look around, a pursuit and a near target, idle gaze
// and blinks, written as demo.glb, demo.mp4 and demo.csv.
#include <cstdio>
#include <filesystem>

#include "animation_job.hpp"
#include "calibration_options.hpp"
#include "commands.hpp"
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
  uint64_t seed = 7;
  double light_cd_m2 = 100;  // --light (parsed and checked in run_demo)
  std::string light;
};

int fail(const std::string& m) {
  std::fprintf(stderr, "palpebra demo: error: %s\n", m.c_str());
  return 1;
}

// The demo's script, in the head frame (mm): look up to the left, down to the
// right, follow a point across, read something near, then idle.
BehaviourSpec demo_spec(const DemoOptions& o) {
  BehaviourSpec s;
  s.duration_s = 10;
  s.fps = o.fps;
  s.seed = o.seed;
  s.pupil.light_cd_m2 = o.light_cd_m2;
  s.mode = GazeMode::listening;
  auto fixate = [](double t, Vec3 p) {
    TargetEvent e;
    e.t_s = t;
    e.kind = TargetKind::fixate;
    e.point_mm = p;
    return e;
  };
  TargetEvent idle;
  idle.t_s = 0;
  idle.kind = TargetKind::idle;
  s.timeline.push_back(idle);
  s.timeline.push_back(fixate(1.2, Vec3(420, 300, 900)));
  s.timeline.push_back(fixate(2.4, Vec3(-450, -380, 800)));
  TargetEvent pursue;
  pursue.t_s = 3.6;
  pursue.kind = TargetKind::pursue;
  pursue.path = {{0.0, Vec3(-350, 60, 700)}, {2.0, Vec3(350, 120, 700)}};
  s.timeline.push_back(pursue);
  s.timeline.push_back(fixate(6.2, Vec3(0, -90, 280)));  // a near target below: vergence, lids down
  TargetEvent back = idle;
  back.t_s = 7.6;
  s.timeline.push_back(back);
  return s;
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
  const BehaviourSpec spec = demo_spec(o);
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
    if (Result<void> w = write_animation_video(mp4, *head, *engine, anim, o.render); !w) return fail(w.error().message);
    std::printf("wrote %s\n", mp4.c_str());
  }
  return 0;
}
}  // namespace

void add_demo_command(CLI::App& app, Runner& run) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* sub = app.add_subcommand("demo", "The main job: 10 s of living eyes as demo.glb, demo.mp4 and demo.csv");
  add_head_options(*sub, o->head);
  add_render_options(*sub, o->render, "face");
  sub->add_option("--out", o->out, "output folder")->capture_default_str();
  sub->add_option("--method", o->method, method_option_help())->capture_default_str();
  sub->add_option("--fps", o->fps, "frames per second")->capture_default_str()->check(CLI::Range(1.0, 240.0));
  sub->add_option("--seed", o->seed, "seed of the idle gaze and blinks")->capture_default_str();
  sub->add_option("--light", o->light, kLightHelp)->type_name("CD_M2");
  sub->add_flag("--no-video", o->no_video, "skip demo.mp4");
  sub->callback([o, &run] { run = [o] { return run_demo(*o); }; });
}

}  // namespace palpebra::cli
