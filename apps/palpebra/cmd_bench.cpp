// `palpebra bench`: how cheap the eyelid engine is, against the baselines, in one run.
//
// Per-frame cases on each head (the built-in head; the ICT head, shipped as
// assets/heads/ict-facekit.glb; with --scaling the built-in head at coarser resolutions too): the
// three eyelid methods, and the baselines dense-blendshapes, naive-waters and
// memcpy-touched (bench/bench_cases.hpp). Then the behaviour engine, a headless
// 1280x720 render, a crowd of built-in heads on 2 threads, and the auto-rig on
// ICT. Everything is reported as medians over rounds, and the targets as ratios
// measured in the same run, so they hold on a noisy machine.
#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>
#include <thread>
#include <tuple>
#include <sys/resource.h>
#include <unistd.h>

#include "animation_job.hpp"
#include "bench_cases.hpp"
#include "bench_timer.hpp"
#include "demo_script.hpp"
#include "demo_video.hpp"
#include "process_cpu.hpp"
#include "commands.hpp"
#include "palpebra/auto_rig/auto_rig.hpp"
#include "palpebra/io/atomic_file.hpp"
#include "palpebra/io/mesh_file.hpp"
#include "palpebra/shapes/eye_shape_set.hpp"
#include "palpebra/render/frame_upload.hpp"
#include "palpebra/render/renderer.hpp"
#include "soak_jitter.hpp"
#include "dataset_rate.hpp"

namespace palpebra::cli {

namespace {

struct BenchOptions {
  std::string json;
  bool quick = false;
  std::string ict = "auto";  // "auto" (the shipped scanned head), "none", or a folder of the kit's OBJs
  bool scaling = false;
  int crowd_heads = 0;  // 0: 64, or 16 with --quick
  int threads = 2;
  bool render = true;
};

struct CaseInfo {
  std::string head, kind;  // kind: "lids", "baseline", "behaviour", "render"
  size_t vertices = 0, touched = 0;
};

struct Target {
  std::string what, head;
  double value = 0, bound = 0;
  bool at_most = false;  // value <= bound, else value >= bound
  bool met() const { return at_most ? value <= bound : value >= bound; }
};

// The render case: the palpebra method posed into its own mesh, the changed
// vertices uploaded, one 1280x720 frame rendered and read back.
struct RenderCase {
  std::unique_ptr<render::Renderer> renderer;
  render::Camera camera;
  Mesh mesh;
  const EyelidEngine* engine = nullptr;
};

Result<std::shared_ptr<RenderCase>> make_render_case(const bench::BenchHead& h) {
  auto rc = std::make_shared<RenderCase>();
  auto r = render::Renderer::create_headless(1280, 720);
  if (!r) return r.error();
  rc->renderer = std::move(*r);
  rc->mesh = h.head.mesh;
  if (auto ok = rc->renderer->set_mesh(rc->mesh, h.head.rig); !ok) return ok.error();
  auto cam = render::named_camera("face", rc->mesh, h.head.rig, 1280.f / 720.f);
  if (!cam) return cam.error();
  rc->camera = *cam;
  rc->engine = &h.engine(LidMethod::palpebra);
  return rc;
}

void render_frame(RenderCase& rc, long long frame) {
  const LidState s = bench::frame_state(frame);
  (void)render::upload_frame(*rc.renderer, *rc.engine, s, rc.mesh);
  const render::Image img = rc.renderer->render(rc.camera);
  if (img.pixels.empty()) std::fprintf(stderr, "palpebra bench: render returned no pixels\n");
}

// The viewer's own per-frame work at fast quality (the figure
// render.viewer_fps_1280x720): pose, upload, draw the face camera into a
// 1280x720 framebuffer and wait for it (glFinish), no read-back.
struct ViewerCase {
  std::unique_ptr<render::Renderer> renderer;
  render::Camera camera;
  Mesh mesh;
  const EyelidEngine* engine = nullptr;
};

void viewer_frame(ViewerCase& vc, long long frame) {
  const LidState s = bench::frame_state(frame);
  (void)render::upload_frame(*vc.renderer, *vc.engine, s, vc.mesh);
  vc.renderer->draw_offscreen(vc.camera);
}

Result<std::shared_ptr<ViewerCase>> make_viewer_case(const bench::BenchHead& h) {
  auto vc = std::make_shared<ViewerCase>();
  auto r = render::Renderer::create_headless(1280, 720, render::renderer_options(render::Quality::fast));
  if (!r) return r.error();
  vc->renderer = std::move(*r);
  vc->mesh = h.head.mesh;
  if (auto ok = vc->renderer->set_mesh(vc->mesh, h.head.rig); !ok) return ok.error();
  auto cam = render::named_camera("face", vc->mesh, h.head.rig, 1280.f / 720.f);
  if (!cam) return cam.error();
  vc->camera = *cam;
  vc->engine = &h.engine(LidMethod::palpebra);
  // llvmpipe compiles a program's variants on first use: warm them up.
  for (int f = 0; f < 3; ++f) viewer_frame(*vc, f);
  return vc;
}

const TimedCase* find_case(const std::vector<TimedCase>& cases, const std::string& name) {
  for (const TimedCase& c : cases)
    if (c.name == name) return &c;
  return nullptr;
}

// A crowd's rate: `heads` heads of `head` posed (or only driven) on threads.
struct CrowdResult {
  std::string key, label, head;
  bench::CrowdMode mode;
  size_t vertices = 0, touched = 0;
  double hfps = 0;
};

// Everything one `palpebra bench` run measures, step by step (run_bench).
struct BenchRun {
  std::vector<std::string> notes;
  std::filesystem::path ict_dir;
  std::vector<std::unique_ptr<bench::BenchHead>> heads;
  double auto_rig_ms = -1;
  // `palpebra shapes`' set of the 14 eye shapes, made per head (palpebra method): name, ms.
  std::vector<std::pair<std::string, double>> shapes_ms;
  // the export
  double export_s = -1, export_cpu_s = -1, export_clip_s = 60;
  size_t export_frames = 0;
  GlbReport export_report;
  // the per-frame cases
  std::vector<TimedCase> cases;
  std::vector<CaseInfo> info;
  TimerOptions to;
  std::string gl;
  // crowds and soak jitter
  int crowd_heads = 64;
  std::vector<CrowdResult> crowds;
  std::optional<SoakJitter> jitter;
  // ratios and targets
  nlohmann::ordered_json by_head = nlohmann::ordered_json::object();
  std::map<std::string, std::map<std::string, double>> ratio;
  std::string ratio_head;
  double behaviour_x = 0;
  std::vector<Target> targets;
  // `palpebra dataset` (160x96 eye crops, 640x480 faces)
  std::vector<DatasetRate> dataset;
  // render figures (null in the JSON when not measured)
  std::string viewer_case;        // the timed case behind viewer_fps
  std::optional<double> viewer_fps, demo_fps;
  std::optional<double> viewer_cpu_ms, demo_cpu_ms;  // CPU per frame, all threads (and ffmpeg for the demo)
  std::string demo_head;
};

void progress(const std::string& s) { std::fprintf(stderr, "palpebra bench: %s\n", s.c_str()); }

// Bad arguments fail before any timing.
bool check_arguments(const BenchOptions& o, BenchRun& run) {
  if (!o.json.empty()) {
    const std::filesystem::path dir = std::filesystem::absolute(o.json).parent_path();
    if (!std::filesystem::is_directory(dir)) {
      std::fprintf(stderr, "palpebra bench: --json %s: the folder %s does not exist\n", o.json.c_str(),
                   dir.string().c_str());
      return false;
    }
  }
  // --ict auto: the shipped scanned head; a folder: the kit's OBJs there.
  std::filesystem::path& ict_dir = run.ict_dir;
  if (o.ict != "auto" && o.ict != "none") ict_dir = o.ict;
  if (!ict_dir.empty() && !std::filesystem::exists(ict_dir / "generic_neutral_mesh.obj")) {
    std::fprintf(stderr, "palpebra bench: --ict %s: expected an ICT-FaceKit folder with generic_neutral_mesh.obj\n",
                 ict_dir.string().c_str());
    return false;
  }
  return true;
}

// The built-in head (and with --scaling its coarser versions), then the ICT
// head when there is one, with the auto-rig timed on it.
bool prepare_heads(const BenchOptions& o, BenchRun& run) {
  const bool quick = o.quick;
  std::vector<std::unique_ptr<bench::BenchHead>>& heads = run.heads;
  std::vector<std::string>& notes = run.notes;
  const std::filesystem::path& ict_dir = run.ict_dir;
  std::vector<std::pair<float, std::string>> builtin = {{0.5f, "builtin"}};
  if (o.scaling) builtin.insert(builtin.end(), {{1.0f, "builtin-1mm"}, {2.0f, "builtin-2mm"}});
  for (const auto& [edge, name] : builtin) {
    progress("preparing " + name + " (lid edge " + std::to_string(edge) + " mm)");
    auto h = bench::make_builtin_bench_head(edge, name);
    if (!h) {
      std::fprintf(stderr, "palpebra bench: %s: %s\n", name.c_str(), h.error().message.c_str());
      if (name == "builtin") return false;
      notes.push_back(name + " skipped: " + h.error().message);
      continue;
    }
    heads.push_back(std::move(*h));
  }
  if (o.ict != "none") {
    progress("preparing ict from " + (ict_dir.empty() ? std::string("the shipped ict-facekit.glb") : ict_dir.string()));
    auto h = bench::make_ict_bench_head(ict_dir);
    if (!h) {
      std::fprintf(stderr, "palpebra bench: ICT head: %s\n", h.error().message.c_str());
      return false;
    }
    const Mesh& ict_mesh = (*h)->head.mesh;
    run.auto_rig_ms = 1e3 * median_seconds([&] { (void)auto_rig(ict_mesh); }, quick ? 1 : 5);
    heads.push_back(std::move(*h));
  }
  return true;
}

// The export: an idle clip simulated and written as an animated .glb (60 s at
// 60 fps; 5 s with --quick), on the first head, palpebra method. Wall and
// process CPU seconds (all threads): on a shared machine the CPU time is the
// steadier number.
void time_export(const BenchOptions& o, BenchRun& run) {
  run.export_clip_s = o.quick ? 5 : 60;
  const bench::BenchHead& h = *run.heads.front();
  BehaviourSpec spec;
  spec.duration_s = run.export_clip_s;
  spec.fps = 60;
  spec.seed = 5;
  const std::filesystem::path glb =
      std::filesystem::temp_directory_path() / ("palpebra_bench_export_" + std::to_string(::getpid()) + ".glb");
  progress("timing the export of a " + std::to_string(int(run.export_clip_s)) + " s clip");
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  Result<std::vector<FrameState>> frames = simulate(spec, h.head.rig.eyeballs());
  if (frames) {
    run.export_frames = frames->size();
    const Animation anim{spec.fps, std::move(*frames)};
    if (Result<GlbReport> r = write_animation_glb(glb.string(), h.head, h.engine(LidMethod::palpebra), anim)) {
      run.export_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      run.export_cpu_s = double(std::clock() - c0) / CLOCKS_PER_SEC;
      run.export_report = *r;
    }
  }
  std::error_code ec;
  std::filesystem::remove(glb, ec);
  if (run.export_s < 0) run.notes.push_back("export timing failed");
}

// The 14 ARKit eye shapes (`palpebra shapes`: one pose per shape, minus
// rest) made on each head with the palpebra method: the median of 3 (1 with
// --quick), the engine built beforehand.
void time_shapes(const BenchOptions& o, BenchRun& run) {
  for (const auto& hp : run.heads) {
    const EyelidEngine& engine = hp->engine(LidMethod::palpebra);
    progress("timing the 14 eye shapes on " + hp->name);
    size_t count = 0;
    const double s = median_seconds(
        [&] {
          Result<EyeShapeSet> set = make_eye_shape_set(engine, ShapeSetKind::eyes, LookAngles{});
          count = set ? set->shapes.size() : 0;
        },
        o.quick ? 1 : 3);
    if (count != 14) {
      run.notes.push_back("eye shapes failed on " + hp->name);
      continue;
    }
    run.shapes_ms.emplace_back(hp->name, 1e3 * s);
  }
}

// The per-frame cases, timed together: per head the lid methods and the
// baselines; on the first head the behaviour engine and the render.
bool time_frame_cases(const BenchOptions& o, BenchRun& run) {
  std::vector<TimedCase>& cases = run.cases;
  std::vector<CaseInfo>& info = run.info;
  auto add = [&](const bench::BenchHead& h, std::string name, std::string kind, std::function<void(long long)> f) {
    cases.push_back(TimedCase{h.name + "/" + name, std::move(f)});
    info.push_back({h.name, std::move(kind), h.vertex_count(),
                    h.engine(LidMethod::palpebra).touched_without_expression().size()});
  };
  for (auto& hp : run.heads) {
    bench::BenchHead* h = hp.get();
    for (size_t m = 0; m < bench::kBenchMethods.size(); ++m)
      add(*h, lid_method_name(bench::kBenchMethods[m]), "lids", [h, m](long long f) { bench::lids_frame(*h, m, f); });
    add(*h, "dense-blendshapes", "baseline", [h](long long f) { bench::dense_blendshapes_frame(*h, f); });
    add(*h, "naive-waters", "baseline", [h](long long f) { bench::naive_waters_frame(*h, f); });
    add(*h, "memcpy-touched", "baseline", [h](long long) { bench::memcpy_touched_frame(*h); });
  }
  bench::BenchHead& main_head = *run.heads.front();
  auto behaviour = bench::make_bench_behaviour(main_head.head, 1);
  if (!behaviour) {
    std::fprintf(stderr, "palpebra bench: behaviour: %s\n", behaviour.error().message.c_str());
    return false;
  }
  auto behaviour_engine = std::make_shared<BehaviourEngine>(std::move(*behaviour));
  auto sink = std::make_shared<double>(0);
  add(main_head, "behaviour", "behaviour", [behaviour_engine, sink](long long) {
    const FrameState f = behaviour_engine->step();
    *sink += f.gaze.eye[0].yaw_deg + f.blink[0];
  });
  if (o.render) {
    auto rc = make_render_case(main_head);
    if (!rc) {
      run.notes.push_back("render skipped: " + rc.error().message);
    } else {
      run.gl = (*rc)->renderer->gl_description();
      std::shared_ptr<RenderCase> r = *rc;
      add(main_head, "render-1280x720", "render", [r](long long f) { render_frame(*r, f); });
    }
    // The viewer figure on the viewer's default head (the scanned one) when it is here.
    bench::BenchHead& viewer_head = *(run.heads.back()->name == "ict" ? run.heads.back() : run.heads.front());
    auto vc = make_viewer_case(viewer_head);
    if (!vc) {
      run.notes.push_back("viewer render skipped: " + vc.error().message);
    } else {
      std::shared_ptr<ViewerCase> v = *vc;
      run.viewer_case = viewer_head.name + "/viewer-fast-1280x720";
      // CPU per frame over 10 frames, beside the timed case's wall time.
      const double c0 = cpu_seconds();
      for (int f = 0; f < 10; ++f) viewer_frame(*v, 100 + f);
      run.viewer_cpu_ms = (cpu_seconds() - c0) * 100;
      add(viewer_head, "viewer-fast-1280x720", "render", [v](long long f) { viewer_frame(*v, f); });
    }
  }
  run.to.batch_s = o.quick ? 0.01 : 0.1;
  run.to.rounds = o.quick ? 3 : 9;
  progress("timing " + std::to_string(cases.size()) + " cases, " + std::to_string(run.to.rounds) + " rounds");
  time_cases(cases, run.to);
  return true;
}

// The crowds: the full-resolution head posed (CPU skinning), the same at a
// crowd level of detail (the built-in head at 3 mm lid edges), and the
// drive-only mode (eye rotations + lid drive for GPU skinning, no vertices).
bool time_crowds(const BenchOptions& o, BenchRun& run) {
  const int crowd_heads = run.crowd_heads = o.crowd_heads > 0 ? o.crowd_heads : (o.quick ? 16 : 64);
  std::unique_ptr<bench::BenchHead> lod_head;
  {
    progress("preparing the crowd level of detail (built-in head, lid edge 3 mm)");
    auto h = bench::make_builtin_bench_head(3.0f, "builtin-3mm");
    if (h) lod_head = std::move(*h);
    else run.notes.push_back("crowd LOD skipped: " + h.error().message);
  }
  auto time_crowd = [&](const bench::BenchHead& h, bench::CrowdMode mode, std::string key, std::string label) -> bool {
    progress("crowd (" + label + ") of " + std::to_string(crowd_heads) + " heads on " + std::to_string(o.threads) +
        " threads");
    auto crowd = bench::Crowd::create(h, LidMethod::palpebra, crowd_heads, mode);
    if (!crowd) {
      std::fprintf(stderr, "palpebra bench: crowd: %s\n", crowd.error().message.c_str());
      return false;
    }
    const double hfps = bench::crowd_rate(*crowd, o.threads, 2 * run.to.batch_s, run.to.rounds);
    run.crowds.push_back({std::move(key), std::move(label), h.name, mode, h.vertex_count(),
                          h.engine(LidMethod::palpebra).touched_without_expression().size(), hfps});
    return true;
  };
  bench::BenchHead& main_head = *run.heads.front();
  if (!time_crowd(main_head, bench::CrowdMode::pose, "crowd", "pose, full resolution")) return false;
  if (lod_head && !time_crowd(*lod_head, bench::CrowdMode::pose, "crowd_lod", "pose, LOD 3 mm lid edges")) return false;
  if (!time_crowd(main_head, bench::CrowdMode::drive, "crowd_drive", "drive only, for GPU skinning")) return false;
  return true;
}

// The demo figure (render.demo_fps_1920x1080): the demo's first frames
// (its script on the viewer's head) rendered at high quality in its
// 1920x1080 layout and encoded as the demo encodes them, to a temporary
// file; the frames after the first (which compiles the programs) over the
// wall seconds from its end to the encoder's close (encoding included).
void time_demo_video(const BenchOptions& o, BenchRun& run) {
  if (!o.render) return;
  const bench::BenchHead& h = *(run.heads.back()->name == "ict" ? run.heads.back() : run.heads.front());
  const long frames = o.quick ? 15 : 60;
  progress("timing " + std::to_string(frames) + " demo frames at 1920x1080, high quality, encoded");
  const Vec3 mid = 0.5f * (h.head.rig.eyes[0].eyeball.centre + h.head.rig.eyes[1].eyeball.centre);
  const DemoScript script = demo_script(mid, double(frames) / 30.0, 30, 7, 100);
  Result<std::vector<FrameState>> states = simulate(script.spec, h.head.rig.eyeballs());
  if (!states) {
    run.notes.push_back("demo timing skipped: " + states.error().message);
    return;
  }
  const Animation anim{30, std::move(*states)};
  RenderOptions ro;
  ro.size = "1920x1080";
  ro.quality = "high";
  const std::filesystem::path mp4 =
      std::filesystem::temp_directory_path() / ("palpebra_bench_demo_" + std::to_string(::getpid()) + ".mp4");
  DemoVideoTiming timing;
  Result<long> n =
      write_demo_video(mp4.string(), h.head, h.engine(LidMethod::palpebra), anim, script, ro, frames, false, &timing);
  std::error_code ec;
  std::filesystem::remove(mp4, ec);
  if (!n) {
    run.notes.push_back("demo timing skipped: " + n.error().message);
    return;
  }
  run.demo_fps = double(*n - 1) / timing.wall_s_after_first;
  run.demo_cpu_ms = 1e3 * timing.cpu_s_after_first / double(*n - 1);
  run.demo_head = h.name;
}

// Soak/jitter: one long session, every frame timed (soak_jitter.hpp).
void time_soak_jitter(const BenchOptions& o, BenchRun& run) {
  const bench::BenchHead& main_head = *run.heads.front();
  const long long jitter_frames = o.quick ? 600 : 6000;
  progress("soak jitter: " + std::to_string(jitter_frames) + " frames of behaviour + pose, each timed");
  Result<SoakJitter> jitter = measure_soak_jitter(main_head.head, main_head.engine(LidMethod::palpebra), jitter_frames, 3);
  if (jitter) run.jitter = *jitter;
  else run.notes.push_back("soak jitter skipped: " + jitter.error().message);
}

// `palpebra dataset`'s rate: eye crops (160x96, left-eye camera) and faces
// (640x480, face camera) of the bench's main head, images, masks, labels and
// records written, per core of CPU time.
void time_dataset(const BenchOptions& o, BenchRun& run) {
  if (!o.render) return;
  // The shipped scanned head when the bench has it (`--head default`), else the built-in head.
  bool ict = false;
  for (const auto& h : run.heads) ict = ict || h->name == "ict";
  const std::string head = ict ? "default" : "builtin";
  for (const auto& [size, camera, n] : {std::tuple{"160x96", "left-eye", o.quick ? 4 : 60},
                                        std::tuple{"640x480", "face", o.quick ? 2 : 15}}) {
    progress(std::string("timing palpebra dataset at ") + size);
    Result<DatasetRate> r = measure_dataset_rate(head, size, camera, n);
    if (!r) {
      run.notes.push_back(std::string("dataset ") + size + " skipped: " + r.error().message);
      continue;
    }
    run.dataset.push_back(*r);
  }
}

// The ratios (same run) per head, and the targets they are held to.
void compute_targets(const BenchOptions& o, BenchRun& run) {
  const std::vector<TimedCase>& cases = run.cases;
  auto& ratio = run.ratio;
  const bench::BenchHead& main_head = *run.heads.front();
  for (const auto& h : run.heads) {
    const double p = find_case(cases, h->name + "/palpebra")->median_ns();
    auto r = [&](const char* c) { return find_case(cases, h->name + "/" + c)->median_ns(); };
    ratio[h->name] = {{"palpebra_vs_memcpy", p / r("memcpy-touched")},
                      {"dense_blendshapes_vs_palpebra", r("dense-blendshapes") / p},
                      {"naive_waters_vs_palpebra", r("naive-waters") / p}};
    run.by_head[h->name] = ratio[h->name];
  }
  const std::string ratio_head = run.ratio_head = ratio.count("ict") ? "ict" : "builtin";
  run.behaviour_x = (1.0 / 60) / (find_case(cases, main_head.name + "/behaviour")->median_ns() * 1e-9);
  std::vector<Target>& targets = run.targets;
  for (const auto& h : run.heads)
    if (h->name == "builtin" || h->name == "ict")
      targets.push_back({"palpebra / memcpy-touched", h->name, ratio[h->name]["palpebra_vs_memcpy"], 2, true});
  targets.push_back({"dense-blendshapes / palpebra", ratio_head, ratio[ratio_head]["dense_blendshapes_vs_palpebra"], 10});
  targets.push_back({"naive-waters / palpebra", ratio_head, ratio[ratio_head]["naive_waters_vs_palpebra"], 100});
  targets.push_back({"crowd head-frames/s (" + std::to_string(o.threads) + " threads)", "builtin", run.crowds.front().hfps, 1e5});
  for (size_t i = 1; i < run.crowds.size(); ++i)
    targets.push_back({"crowd head-frames/s, " + run.crowds[i].label, run.crowds[i].head, run.crowds[i].hfps, 1e5});
  targets.push_back({"behaviour engine x real time", "builtin", run.behaviour_x, 1e5});
  if (run.jitter)
    targets.push_back({"soak frame max / median (CPU time)", main_head.name, run.jitter->cpu.max_over_median(), 10, true});
  for (const DatasetRate& d : run.dataset)
    if (d.size == "160x96") targets.push_back({"dataset images/s per core, 160x96", d.head, d.images_per_s_per_core(), 50});
  if (!run.viewer_case.empty()) {
    run.viewer_fps = 1e9 / find_case(cases, run.viewer_case)->median_ns();
    targets.push_back({"viewer fps, fast, 1280x720 (pose, upload, draw, finish)",
                       run.viewer_case.substr(0, run.viewer_case.find('/')), *run.viewer_fps, 30});
  }
  if (run.demo_fps) targets.push_back({"demo fps, high, 1920x1080, encoding included", run.demo_head, *run.demo_fps, 10});
  if (ratio_head != "ict") run.notes.push_back("the dense and naive targets are for the ICT head; shown on the built-in head");
}

// The table on stdout.
void print_report(const BenchOptions& o, const BenchRun& run) {
  const bool quick = o.quick;
  const std::vector<TimedCase>& cases = run.cases;
  const std::vector<CaseInfo>& info = run.info;
  const bench::BenchHead& main_head = *run.heads.front();
  const std::string cpu = cpu_model();
  const unsigned cores = std::thread::hardware_concurrency();
  std::printf("palpebra bench%s: medians of %d rounds\nCPU: %s (%u hardware threads)\n", quick ? " --quick" : "",
              run.to.rounds, cpu.c_str(), cores);
  if (!run.gl.empty()) std::printf("GL: %s\n", run.gl.c_str());
  std::printf("\n%-12s %8s %8s  %-18s %14s %14s %14s\n", "head", "vertices", "touched", "case", "ns/frame", "min",
              "max");
  for (size_t i = 0; i < cases.size(); ++i) {
    const TimedCase& c = cases[i];
    const std::string short_name = c.name.substr(info[i].head.size() + 1);
    std::printf("%-12s %8zu %8zu  %-18s %14.0f %14.0f %14.0f\n", info[i].head.c_str(), info[i].vertices,
                info[i].touched, short_name.c_str(), c.median_ns(), c.min_ns(), c.max_ns());
  }
  std::printf("\nmemcpy-touched copies %zu bytes per frame on %s\n", bench::memcpy_touched_bytes(main_head),
              main_head.name.c_str());
  for (const CrowdResult& c : run.crowds)
    std::printf("crowd (%s): %d heads of %s (%zu vertices, %zu touched) on %d threads: %.0f head-frames/s\n",
                c.label.c_str(), run.crowd_heads, c.head.c_str(), c.vertices, c.touched, o.threads, c.hfps);
  std::printf("  pose: behaviour step + EyelidEngine::pose (globes, lids, normals) into each head's own mesh\n"
              "  drive: behaviour step + both eyes' rotation matrices + each lid's contraction, blink, yaw;\n"
              "         no vertex posed on the CPU (for a GPU that skins with the engine's weights)\n");
  std::printf("behaviour engine: %.0fx real time\n", run.behaviour_x);
  if (run.viewer_fps)
    std::printf("viewer (fast, 1280x720, %s): %.1f fps (pose, upload, draw, finish; no read-back), %.1f ms CPU a frame\n",
                run.viewer_case.substr(0, run.viewer_case.find('/')).c_str(), *run.viewer_fps,
                run.viewer_cpu_ms.value_or(-1));
  if (run.demo_fps)
    std::printf("demo (high, 1920x1080, %s): %.1f frames/s, encoding included, %.1f ms CPU a frame (with ffmpeg)\n",
                run.demo_head.c_str(), *run.demo_fps, run.demo_cpu_ms.value_or(-1));
  if (run.auto_rig_ms >= 0) std::printf("auto-rig (ict): %.1f ms\n", run.auto_rig_ms);
  for (const auto& [head, ms] : run.shapes_ms) std::printf("eye shapes (%s): the 14 ARKit eye shapes in %.1f ms\n", head.c_str(), ms);
  if (run.export_s >= 0)
    std::printf("export: a %.0f s clip at 60 fps (%zu frames) simulated and written as .glb in %.1f s (%.1f s CPU); "
                "%zu morph targets, fit %.4f mm RMS, %.4f mm max; %zu poses in %zu pass%s\n",
                run.export_clip_s, run.export_frames, run.export_s, run.export_cpu_s, run.export_report.targets,
                run.export_report.rms_mm, run.export_report.max_mm, run.export_report.posed_frames,
                run.export_report.passes, run.export_report.passes == 1 ? "" : "es");
  if (run.jitter)
    for (const auto& [clock, t] : {std::pair{"CPU", run.jitter->cpu}, std::pair{"wall", run.jitter->wall}})
      std::printf("soak jitter (%s): %lld frames of behaviour + pose: median %.0f ns, p99 %.0f ns, max %.0f ns "
                  "(max/median %.2f)\n",
                  clock, run.jitter->frames, t.median_ns, t.p99_ns, t.max_ns, t.max_over_median());
  for (const DatasetRate& d : run.dataset) {
    std::printf("dataset %s (%s camera, %s head): %.1f images/s per core (%.1f ms CPU, %.1f ms wall per image, %d images)\n",
                d.size.c_str(), d.camera.c_str(), d.head.c_str(), d.images_per_s_per_core(), 1e3 * d.cpu_s_per_image,
                1e3 * d.wall_s_per_image, d.images);
    if (d.size == "160x96") {
      const double per_core = d.images_per_s_per_core();
      std::printf("  1M eye crops: %.1f h on one 2-core machine, %.1f min on a 100-node array of 2-core machines\n",
                  1e6 / (2 * per_core) / 3600, 1e6 / (200 * per_core) / 60);
    }
  }
  std::printf("\nratios (same run):\n");
  for (const auto& [head, r] : run.ratio)
    std::printf("  %-12s palpebra/memcpy %.2f   dense/palpebra %.2f   naive-waters/palpebra %.1f\n", head.c_str(),
                r.at("palpebra_vs_memcpy"), r.at("dense_blendshapes_vs_palpebra"), r.at("naive_waters_vs_palpebra"));
  std::printf("\ntargets:\n");
  for (const Target& t : run.targets)
    std::printf("  %-4s %-40s %-8s %12.2f  (%s %g)\n", t.met() ? "met" : "MISS", t.what.c_str(), t.head.c_str(),
                t.value, t.at_most ? "<=" : ">=", t.bound);
  for (const std::string& n : run.notes) std::printf("note: %s\n", n.c_str());
}

// The same results as JSON to --json (when given).
bool write_json(const BenchOptions& o, const BenchRun& run) {
  if (o.json.empty()) return true;
  const std::vector<TimedCase>& cases = run.cases;
  const std::vector<CaseInfo>& info = run.info;
  const bench::BenchHead& main_head = *run.heads.front();
  const int crowd_heads = run.crowd_heads;
  nlohmann::ordered_json j;
  j["machine"] = {{"cpu", cpu_model()}, {"hardware_threads", std::thread::hardware_concurrency()}};
  j["settings"] = {{"quick", o.quick}, {"rounds", run.to.rounds}, {"batch_s", run.to.batch_s}, {"threads", o.threads}};
  if (!run.gl.empty()) j["settings"]["gl"] = run.gl;
  j["heads"] = nlohmann::ordered_json::array();
  for (const auto& h : run.heads)
    j["heads"].push_back({{"name", h->name},
                          {"vertices", h->vertex_count()},
                          {"triangles", h->head.mesh.triangle_count()},
                          {"touched_palpebra", h->engine(LidMethod::palpebra).touched_vertices().size()},
                          {"memcpy_touched_bytes", bench::memcpy_touched_bytes(*h)}});
  j["cases"] = nlohmann::ordered_json::array();
  for (size_t i = 0; i < cases.size(); ++i)
    j["cases"].push_back({{"name", cases[i].name},
                          {"head", info[i].head},
                          {"kind", info[i].kind},
                          {"vertices", info[i].vertices},
                          {"touched_palpebra", info[i].touched},
                          {"ns_per_frame", cases[i].median_ns()},
                          {"min_ns", cases[i].min_ns()},
                          {"max_ns", cases[i].max_ns()},
                          {"iterations_per_round", cases[i].iterations}});
  j["ratios"] = run.ratio.at(run.ratio_head);
  j["ratios"]["head"] = run.ratio_head;
  j["ratios_by_head"] = run.by_head;
  for (const CrowdResult& c : run.crowds)
    j[c.key] = {{"head", c.head},          {"mode", bench::crowd_mode_name(c.mode)},
                {"label", c.label},        {"vertices", c.vertices},
                {"touched", c.touched},    {"heads", crowd_heads},
                {"threads", o.threads},    {"head_frames_per_s", c.hfps}};
  j["behaviour"] = {{"realtime_x", run.behaviour_x}};
  if (!run.dataset.empty()) {
    nlohmann::ordered_json d;
    d["head"] = run.dataset.front().head;
    d["msaa"] = 4;
    for (const DatasetRate& r : run.dataset) {
      d["images_per_s_" + r.size] = r.images_per_s_per_core();
      d["cpu_ms_per_image_" + r.size] = 1e3 * r.cpu_s_per_image;
      d["wall_ms_per_image_" + r.size] = 1e3 * r.wall_s_per_image;
      d["images_timed_" + r.size] = r.images;
      if (r.size == "160x96") {
        d["hours_for_1m_160x96_one_2_core_machine"] = 1e6 / (2 * r.images_per_s_per_core()) / 3600;
        d["hours_for_1m_160x96_100_nodes_2_cores"] = 1e6 / (200 * r.images_per_s_per_core()) / 3600;
      }
    }
    j["dataset"] = d;
  }
  // The viewer's per-frame work at fast quality and the demo's frames/s at
  // high quality with encoding; null when not measured (--no-render, no GL).
  auto figure = [](const std::optional<double>& v) { return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(); };
  j["render"] = {{"viewer_fps_1280x720", figure(run.viewer_fps)},
                 {"demo_fps_1920x1080", figure(run.demo_fps)},
                 {"viewer_head", run.viewer_case.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(run.viewer_case.substr(0, run.viewer_case.find('/')))},
                 {"demo_head", run.demo_head.empty() ? nlohmann::ordered_json() : nlohmann::ordered_json(run.demo_head)},
                 {"viewer_cpu_ms_per_frame", figure(run.viewer_cpu_ms)},
                 {"demo_cpu_ms_per_frame", figure(run.demo_cpu_ms)}};
  if (run.jitter) {
    const SoakJitter& jitter = *run.jitter;
    j["soak_jitter"] = {{"head", main_head.name},
                        {"frames", jitter.frames},
                        {"median_ns", jitter.cpu.median_ns},
                        {"p99_ns", jitter.cpu.p99_ns},
                        {"max_ns", jitter.cpu.max_ns},
                        {"max_over_median", jitter.cpu.max_over_median()},
                        {"wall_median_ns", jitter.wall.median_ns},
                        {"wall_p99_ns", jitter.wall.p99_ns},
                        {"wall_max_ns", jitter.wall.max_ns},
                        {"wall_max_over_median", jitter.wall.max_over_median()}};
  }
  if (run.auto_rig_ms >= 0) j["auto_rig"] = {{"head", "ict"}, {"ms", run.auto_rig_ms}};
  if (!run.shapes_ms.empty()) {
    j["eye_shapes"] = nlohmann::ordered_json::array();
    for (const auto& [head, ms] : run.shapes_ms) j["eye_shapes"].push_back({{"head", head}, {"shapes", 14}, {"ms", ms}});
  }
  if (run.export_s >= 0)
    j["export"] = {{"head", run.heads.front()->name},
                   {"clip_s", run.export_clip_s},
                   {"fps", 60},
                   {"frames", run.export_frames},
                   {"wall_s", run.export_s},
                   {"cpu_s", run.export_cpu_s},
                   {"targets", run.export_report.targets},
                   {"named_targets", run.export_report.named_targets},
                   {"rms_mm", run.export_report.rms_mm},
                   {"max_mm", run.export_report.max_mm},
                   {"sampled_frames", run.export_report.sampled_frames},
                   {"posed_frames", run.export_report.posed_frames},
                   {"passes", run.export_report.passes}};
  j["targets"] = nlohmann::ordered_json::array();
  for (const Target& t : run.targets)
    j["targets"].push_back({{"what", t.what}, {"head", t.head}, {"value", t.value},
                            {t.at_most ? "at_most" : "at_least", t.bound}, {"met", t.met()}});
  j["notes"] = run.notes;
  if (auto ok = io::write_bytes_atomically(o.json, j.dump(2) + "\n"); !ok) {
    std::fprintf(stderr, "palpebra bench: %s\n", ok.error().message.c_str());
    return false;
  }
  return true;
}

int run_bench(const BenchOptions& o) {
  BenchRun run;
  if (!check_arguments(o, run)) return 1;
  if (!prepare_heads(o, run)) return 1;
  time_export(o, run);
  time_shapes(o, run);
  if (!time_frame_cases(o, run)) return 1;
  if (!time_crowds(o, run)) return 1;
  time_soak_jitter(o, run);
  time_dataset(o, run);
  time_demo_video(o, run);
  compute_targets(o, run);
  print_report(o, run);
  return write_json(o, run) ? 0 : 1;
}

}  // namespace

void add_bench_command(CLI::App& app, Runner& run) {
  auto o = std::make_shared<BenchOptions>();
  CLI::App* sub = app.add_subcommand(
      "bench", "Time the eyelid methods against dense blendshapes, naive Waters and memcpy, a crowd, the behaviour "
               "engine, rendering and the auto-rig; report medians and ratios");
  sub->add_option("--json", o->json, "also write the results as JSON to this file");
  sub->add_flag("--quick", o->quick, "short rounds (a smoke test; ratios are noisier)");
  sub->add_option("--ict", o->ict, "ICT head: 'auto' (the shipped scanned head), 'none', or a folder of the kit's OBJs")
      ->capture_default_str();
  sub->add_flag("--scaling", o->scaling, "also time the built-in head at 1 mm and 2 mm lid edges (cost vs vertices)");
  sub->add_option("--crowd-heads", o->crowd_heads, "heads in the crowd (default 64; 16 with --quick)")
      ->check(CLI::Range(1, 100000));
  sub->add_option("--threads", o->threads, "threads for the crowd")->check(CLI::Range(1, 256))->capture_default_str();
  sub->add_flag("!--no-render", o->render, "skip the headless render case");
  sub->callback([o, &run] { run = [o] { return run_bench(*o); }; });
}

}  // namespace palpebra::cli
