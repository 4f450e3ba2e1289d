// Behaviour engine speed: simulated seconds per wall second at 60 fps (target
// >= 100,000x real time). Reported as the counter "realtime_x".
#include <benchmark/benchmark.h>

#include "palpebra/behaviour/behaviour_engine.hpp"

using namespace palpebra;

namespace {
std::array<Eyeball, 2> bench_eyes() { return average_adult_eyes(); }

void run_engine(benchmark::State& state, const BehaviourSpec& spec) {
  auto engine = BehaviourEngine::create(spec, bench_eyes());
  if (!engine) {
    state.SkipWithError(engine.error().message.c_str());
    return;
  }
  double sink = 0;
  for (auto _ : state) {
    const FrameState f = engine->step();
    sink += f.gaze.eye[0].yaw_deg + f.blink[0] + f.lid_pitch(Side::right, kUpperLid);
  }
  benchmark::DoNotOptimize(sink);
  // Each iteration is one frame = 1/fps simulated seconds.
  state.counters["realtime_x"] =
      benchmark::Counter(1.0 / spec.fps, benchmark::Counter::kIsIterationInvariantRate);
}

BehaviourSpec long_spec() {
  BehaviourSpec s;
  s.duration_s = 1e6;  // never done within a benchmark
  s.fps = 60;
  return s;
}
}  // namespace

// Idle gaze (Eyes Alive, listening) with the default switches.
static void BM_BehaviourIdleDefault60fps(benchmark::State& state) { run_engine(state, long_spec()); }
BENCHMARK(BM_BehaviourIdleDefault60fps);

// Idle talking with every feature on (lid drift too).
static void BM_BehaviourIdleAllFeatures60fps(benchmark::State& state) {
  BehaviourSpec s = long_spec();
  s.mode = GazeMode::talking;
  s.switches.lid_drift = true;
  run_engine(state, s);
}
BENCHMARK(BM_BehaviourIdleAllFeatures60fps);

// Smooth pursuit of a cubic path through points 250 mm apart every 2 s at
// 0.7 m (about 10-20 deg/s, with catch-up saccades; a look-at every frame).
static void BM_BehaviourPursuit60fps(benchmark::State& state) {
  BehaviourSpec s = long_spec();
  TargetEvent p{0.0, TargetKind::pursue};
  for (int k = 0; k <= 100000; ++k)
    p.path.push_back({2.0 * k, Vec3(float(250 * ((k % 3) - 1)), float(100 * ((k % 2) - 0.5)), 700.f)});
  p.interpolation = PathInterpolation::cubic;
  s.timeline.push_back(p);
  run_engine(state, s);
}
BENCHMARK(BM_BehaviourPursuit60fps);

// LidDynamics alone (imported gaze), one sample.
static void BM_LidDynamicsStep(benchmark::State& state) {
  LidDynamics lid;
  double t = 0, x = 0;
  for (auto _ : state) {
    t += 1.0 / 60;
    x += lid.step(t, 10.0 * ((int(t) & 1) ? 1 : -1));
  }
  benchmark::DoNotOptimize(x);
}
BENCHMARK(BM_LidDynamicsStep);
