#include "soak_jitter.hpp"

#include <time.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "palpebra/behaviour/behaviour_engine.hpp"

namespace palpebra::cli {

namespace {
double thread_cpu_ns() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e9 + double(t.tv_nsec);
}
FrameTimes summary(std::vector<double> ns) {
  FrameTimes f;
  f.max_ns = *std::max_element(ns.begin(), ns.end());
  std::sort(ns.begin(), ns.end());
  f.median_ns = ns[ns.size() / 2];
  f.p99_ns = ns[std::min(ns.size() - 1, size_t(double(ns.size()) * 0.99))];
  return f;
}
}  // namespace

Result<SoakJitter> measure_soak_jitter(const Head& head, const EyelidEngine& engine, long long frames, uint64_t seed) {
  if (frames < 1) return Error{"soak jitter: expected at least 1 frame"};
  BehaviourSpec spec;
  spec.fps = 60;
  spec.duration_s = double(frames) / spec.fps;
  spec.seed = seed;
  spec.mode = GazeMode::talking;
  Result<BehaviourEngine> behaviour = BehaviourEngine::create(spec, head.rig.eyeballs());
  if (!behaviour) return behaviour.error();
  Mesh mesh = head.mesh;
  std::vector<double> wall(static_cast<size_t>(frames)), cpu(static_cast<size_t>(frames));
  for (long long i = 0; i < frames; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = thread_cpu_ns();
    const FrameState state = behaviour->step();  // the engine poses the frame as it is
    engine.pose(state, mesh);
    cpu[size_t(i)] = thread_cpu_ns() - c0;
    wall[size_t(i)] = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
  }
  SoakJitter j;
  j.frames = frames;
  j.wall = summary(std::move(wall));
  j.cpu = summary(std::move(cpu));
  return j;
}

}  // namespace palpebra::cli
