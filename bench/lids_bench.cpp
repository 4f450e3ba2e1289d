// Eyelid deformation per frame against the baselines (dense blendshapes, naive
// Waters, memcpy of the touched bytes), on the built-in head and on the shipped
// ICT head (assets/heads/ict-facekit.glb), plus the crowd. The bodies are bench_cases.cpp's, the same
// ones `palpebra bench` times; compare the cases of one run as ratios.
#include <benchmark/benchmark.h>

#include "bench_cases.hpp"
#include "palpebra/geometry/mesh.hpp"
#include "palpebra/builtin_head/builtin_head.hpp"
#include "palpebra/lids/eyelid_engine.hpp"

using namespace palpebra;
using namespace palpebra::bench;

namespace {

// Heads are built once, on first use (0: built-in, 1: ICT).
BenchHead* head(int which) {
  static std::unique_ptr<BenchHead> heads[2];
  static bool tried[2] = {false, false};
  if (!tried[which]) {
    tried[which] = true;
    if (which == 0) {
      auto h = make_builtin_bench_head(BuiltinHeadOptions{}.lid_edge_mm, "builtin");
      if (h) heads[0] = std::move(*h);
    } else {
      auto h = make_ict_bench_head();
      if (h) heads[1] = std::move(*h);
    }
  }
  return heads[which].get();
}

bool need(benchmark::State& state, BenchHead*& h) {
  h = head(int(state.range(0)));
  if (!h) state.SkipWithError(state.range(0) ? "no ICT head (the shipped ict-facekit.glb was not found)" : "no built-in head");
  return h != nullptr;
}

void counters(benchmark::State& state, const BenchHead& h) {
  state.counters["vertices"] = double(h.vertex_count());
  state.counters["touched"] = double(h.engine(LidMethod::palpebra).touched_vertices().size());
  state.SetLabel(h.name);
}

void BM_Lids(benchmark::State& state, size_t method) {
  BenchHead* h;
  if (!need(state, h)) return;
  long long f = 0;
  for (auto _ : state) lids_frame(*h, method, f++);
  counters(state, *h);
}
BENCHMARK_CAPTURE(BM_Lids, waters_linear, 0)->Arg(0)->Arg(1)->ArgName("ict")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Lids, eye_muscle, 1)->Arg(0)->Arg(1)->ArgName("ict")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Lids, palpebra, 2)->Arg(0)->Arg(1)->ArgName("ict")->Unit(benchmark::kMicrosecond);

void BM_DenseBlendshapes(benchmark::State& state) {
  BenchHead* h;
  if (!need(state, h)) return;
  long long f = 0;
  for (auto _ : state) {
    dense_blendshapes_frame(*h, f++);
    benchmark::ClobberMemory();
  }
  counters(state, *h);
}
BENCHMARK(BM_DenseBlendshapes)->Arg(0)->Arg(1)->ArgName("ict")->Unit(benchmark::kMicrosecond);

void BM_NaiveWaters(benchmark::State& state) {
  BenchHead* h;
  if (!need(state, h)) return;
  long long f = 0;
  for (auto _ : state) naive_waters_frame(*h, f++);
  counters(state, *h);
}
BENCHMARK(BM_NaiveWaters)->Arg(0)->Arg(1)->ArgName("ict")->Unit(benchmark::kMicrosecond);

void BM_MemcpyTouched(benchmark::State& state) {
  BenchHead* h;
  if (!need(state, h)) return;
  for (auto _ : state) {
    memcpy_touched_frame(*h);
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(memcpy_touched_bytes(*h)));
  counters(state, *h);
}
BENCHMARK(BM_MemcpyTouched)->Arg(0)->Arg(1)->ArgName("ict")->Unit(benchmark::kMicrosecond);

// The normal refresh alone, after a palpebra pose (gaze 15° up, blink 0.5),
// over the lid vertices the palpebra method touches and their one-ring (what
// pose() refreshes): the
// blocked path update_normals takes (local 4-float copies, aligned vector
// arithmetic) against the plain triangle-list path over the same
// NormalUpdate with its blocks removed. Arguments: head, blocked (1) or not.
void BM_NormalRefresh(benchmark::State& state) {
  BenchHead* h;
  if (!need(state, h)) return;
  const EyelidEngine& engine = h->engine(LidMethod::palpebra);
  // The vertices whose normals pose() refreshes: the touched ones less the
  // globes (whose normals turn with them).
  std::vector<char> globe(h->head.mesh.positions.size(), 0);
  for (const EyeRig& e : h->head.rig.eyes)
    for (uint32_t v : e.eyeball.vertices) globe[v] = 1;
  std::vector<uint32_t> lid;
  for (uint32_t v : engine.touched_without_expression())
    if (!globe[v]) lid.push_back(v);
  NormalUpdate u = make_normal_update(h->head.mesh, lid);
  if (state.range(1) == 0) u.blocks.clear();
  Mesh m = h->head.mesh;
  LidState s;
  for (int e = 0; e < 2; ++e) s.gaze.eye[e].pitch_deg = 15, s.blink[e] = 0.5;
  engine.pose(s, m);
  for (auto _ : state) {
    update_normals(m, u);
    benchmark::ClobberMemory();
  }
  state.counters["refreshed"] = double(u.vertices.size());
  state.counters["triangles"] = double(u.triangles.size());
  state.counters["blocks"] = double(u.blocks.size());
  state.counters["block_vertices"] = double(u.block_vertices.size());
  state.counters["block_triangles"] = double(u.block_triangles.size());
  state.SetLabel(h->name + (state.range(1) ? ", blocked" : ", triangle list"));
}
BENCHMARK(BM_NormalRefresh)->ArgsProduct({{0, 1}, {0, 1}})->ArgNames({"ict", "blocked"})->Unit(benchmark::kMicrosecond);

// A crowd of built-in heads, each with its own behaviour, on 2 threads: one
// iteration is 10 frames of every head. Counter: head-frames per second.
// Arguments: heads, lid edge of the built-in head in tenths of a mm (5: the
// full-resolution head, 30: the crowd level of detail), mode (0 pose: every
// head's mesh posed on the CPU; 1 drive: eye rotations and lid drive only, for
// GPU skinning; see bench_cases.hpp: CrowdMode).
void BM_Crowd(benchmark::State& state) {
  static std::unique_ptr<BenchHead> lod;
  BenchHead* h = head(0);
  if (state.range(1) != 5) {
    if (!lod) {
      auto l = make_builtin_bench_head(float(state.range(1)) / 10, "builtin-lod");
      if (l) lod = std::move(*l);
    }
    h = lod.get();
  }
  if (!h) {
    state.SkipWithError("no built-in head");
    return;
  }
  const CrowdMode mode = state.range(2) ? CrowdMode::drive : CrowdMode::pose;
  auto crowd = Crowd::create(*h, LidMethod::palpebra, int(state.range(0)), mode);
  if (!crowd) {
    state.SkipWithError(crowd.error().message.c_str());
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(crowd->run(10, 2));
  state.counters["head_frames_per_s"] =
      benchmark::Counter(10.0 * double(state.range(0)), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["vertices"] = double(h->vertex_count());
  state.SetLabel(std::string(crowd_mode_name(mode)) + ", " + h->name);
}
BENCHMARK(BM_Crowd)
    ->Args({64, 5, 0})
    ->Args({64, 30, 0})
    ->Args({64, 5, 1})
    ->ArgNames({"heads", "lid_edge_dmm", "drive"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
