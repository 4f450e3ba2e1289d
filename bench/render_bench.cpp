// Renderer speed: one 1280x720 headless frame (update the moving vertices, render
// with 4x MSAA, resolve, read back), on whatever EGL gives (llvmpipe on CPU
// machines). The mask pass and the render-only cost are measured alongside.
#include <benchmark/benchmark.h>

#include <optional>

#include "palpebra/eyes/eye_pose.hpp"
#include "palpebra/lids/eyelid_engine.hpp"
#include "palpebra/render/frame_upload.hpp"
#include "palpebra/render/renderer.hpp"
#include "palpebra/builtin_head/builtin_head.hpp"

using namespace palpebra;
using namespace palpebra::render;

namespace {

struct Fixture {
  Head head = make_builtin_head();
  Mesh mesh = head.mesh;
  std::unique_ptr<Renderer> renderer;
  std::optional<EyelidEngine> engine;
  Camera camera;
  explicit Fixture(int msaa) {
    RendererOptions o;
    o.msaa_samples = msaa;
    auto r = Renderer::create_headless(1280, 720, o);
    if (!r) return;
    renderer = std::move(r.value());
    (void)renderer->set_mesh(mesh, head.rig);
    auto e = EyelidEngine::create(head, LidMethod::palpebra);
    if (!e) return;
    engine = std::move(e.value());
    camera = *named_camera("face", mesh, head.rig, 1280.f / 720.f);
  }
  bool ok() const { return renderer && engine; }
};

// The palpebra method poses eyes and lids for a gaze that changes every frame,
// and the renderer gets the vertices it moved and the gaze (frame_upload.hpp).
void pose_and_upload(Fixture& f, int frame) {
  LidState s;
  s.gaze = Gaze::both(20 * std::sin(frame * 0.1), 10 * std::cos(frame * 0.13));
  (void)upload_frame(*f.renderer, *f.engine, s, f.mesh);
}

void BM_RenderFrame1280x720(benchmark::State& state) {
  Fixture f(int(state.range(0)));
  if (!f.ok()) { state.SkipWithError("no headless OpenGL context"); return; }
  int frame = 0;
  for (auto _ : state) {
    pose_and_upload(f, frame++);
    const Image img = f.renderer->render(f.camera);
    benchmark::DoNotOptimize(img.pixels.data());
  }
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["uploaded_vertices"] = double(f.renderer->last_upload().vertices);
  state.counters["mesh_vertices"] = double(f.mesh.vertex_count());
  state.SetLabel(f.renderer->gl_description());
}
BENCHMARK(BM_RenderFrame1280x720)->Arg(4)->Arg(1)->ArgName("msaa")->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_MaskPass1280x720(benchmark::State& state) {
  Fixture f(1);
  if (!f.ok()) { state.SkipWithError("no headless OpenGL context"); return; }
  for (auto _ : state) {
    const Image img = f.renderer->render_mask(f.camera);
    benchmark::DoNotOptimize(img.pixels.data());
  }
  state.counters["fps"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_MaskPass1280x720)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_UpdateVerticesOnly(benchmark::State& state) {
  Fixture f(1);
  if (!f.ok()) { state.SkipWithError("no headless OpenGL context"); return; }
  int frame = 0;
  for (auto _ : state) {
    pose_and_upload(f, frame++);
  }
  state.counters["vertices"] = double(f.engine->touched_vertices().size());
}
BENCHMARK(BM_UpdateVerticesOnly)->Unit(benchmark::kMicrosecond)->UseRealTime();

}  // namespace
