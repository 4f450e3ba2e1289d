// The benchmark cases' bodies (see bench_cases.hpp).
#include "bench_cases.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <thread>

#include "palpebra/eyes/eye_pose.hpp"
#include "palpebra/head/auto_rig.hpp"
#include "palpebra/head/builtin_head.hpp"
#include "palpebra/io/mesh_file.hpp"
#include "palpebra/io/scanned_head.hpp"

namespace palpebra::bench {

const std::array<const char*, 10> kDenseShapeNames = {
    "eyeBlink_L", "eyeLookDown_L", "eyeLookIn_L", "eyeLookOut_L", "eyeLookUp_L",
    "eyeBlink_R", "eyeLookDown_R", "eyeLookIn_R", "eyeLookOut_R", "eyeLookUp_R"};

LidState frame_state(long long frame) {
  const double f = double(frame);
  LidState s;
  s.gaze = Gaze::both(20 * std::sin(f * 0.1), 15 * std::cos(f * 0.13));
  const double b = 0.5 - 0.5 * std::cos(f * 0.21);
  s.blink = {b, b};
  return s;
}

std::array<float, 10> dense_weights(const LidState& s) {
  std::array<float, 10> w{};
  for (int e = 0; e < 2; ++e) {
    const double yaw = s.gaze.eye[e].yaw_deg, pitch = s.gaze.eye[e].pitch_deg;
    // Nasal is toward −x for the left eye (+x is the head's left), +x for the right.
    const double nasal = e == 0 ? -yaw : yaw;
    float* o = w.data() + 5 * e;
    o[0] = float(s.blink[e]);
    o[1] = float(std::max(0.0, -pitch) / 25);
    o[2] = float(std::max(0.0, nasal) / 25);
    o[3] = float(std::max(0.0, -nasal) / 25);
    o[4] = float(std::max(0.0, pitch) / 25);
  }
  return w;
}

const EyelidEngine& BenchHead::engine(LidMethod m) const {
  for (size_t i = 0; i < kBenchMethods.size(); ++i)
    if (kBenchMethods[i] == m) return *engines[i];
  return *engines.back();
}

namespace {

// Engines, output meshes, the naive baseline and the memcpy buffers: the part
// of the setup that does not depend on where the head came from.
Result<void> prepare(BenchHead& h) {
  Head& head = h.head;
  if (head.mesh.normals.size() != head.mesh.positions.size()) compute_normals(head.mesh);
  for (size_t i = 0; i < kBenchMethods.size(); ++i) {
    auto e = EyelidEngine::create(head, kBenchMethods[i]);
    if (!e) return Error{h.name + ", " + lid_method_name(kBenchMethods[i]) + ": " + e.error().message};
    h.engines[i] = std::move(e.value());
    h.posed[i] = head.mesh;
  }
  auto naive = make_naive_waters(h.engine(LidMethod::waters_linear));
  if (!naive) return Error{h.name + ", naive-waters: " + naive.error().message};
  h.naive = *naive;
  h.naive_out = head.mesh;
  // The bytes pose() reads and writes for the bench's states (gaze and blink,
  // no expression: the expression skin is not touched then).
  const auto& touched = h.engine(LidMethod::palpebra).touched_without_expression();
  h.touched_rest.reserve(6 * touched.size());
  for (uint32_t v : touched)
    for (const Vec3* p : {&head.mesh.positions[v], &head.mesh.normals[v]})
      h.touched_rest.insert(h.touched_rest.end(), {p->x(), p->y(), p->z()});
  h.touched_out.assign(h.touched_rest.size(), 0.f);
  return {};
}

Result<void> set_dense(BenchHead& h, const std::vector<Mesh>& targets) {
  const std::vector<std::string> names(kDenseShapeNames.begin(), kDenseShapeNames.end());
  auto d = make_dense_blendshapes(h.head.mesh, targets, names);
  if (!d) return Error{h.name + ": " + d.error().message};
  h.dense = std::move(*d);
  h.dense_out.assign(h.dense.rest.size(), 0.f);
  return {};
}

}  // namespace

Result<std::unique_ptr<BenchHead>> make_builtin_bench_head(float lid_edge_mm, std::string name) {
  auto h = std::make_unique<BenchHead>();
  h->name = std::move(name);
  BuiltinHeadOptions o;
  o.lid_edge_mm = lid_edge_mm;
  h->head = make_builtin_head(o);
  if (auto ok = prepare(*h); !ok) return ok.error();
  // Dense deltas from the palpebra method's own poses: the shape's extreme
  // (25° gaze, full blink) on one eye, the other eye at rest.
  const EyelidEngine& engine = h->engine(LidMethod::palpebra);
  std::vector<Mesh> targets;
  for (int e = 0; e < 2; ++e) {
    const double nasal_yaw = e == 0 ? -25 : 25;
    const std::array<std::array<double, 3>, 5> shapes = {{// yaw, pitch, blink
                                                          {0, 0, 1},
                                                          {0, -25, 0},
                                                          {nasal_yaw, 0, 0},
                                                          {-nasal_yaw, 0, 0},
                                                          {0, 25, 0}}};
    for (const auto& sh : shapes) {
      LidState s;
      s.gaze.eye[e] = EyeAngles{sh[0], sh[1]};
      s.blink[e] = sh[2];
      Mesh m = h->head.mesh;
      engine.pose(s, m);
      targets.push_back(std::move(m));
    }
  }
  if (auto ok = set_dense(*h, targets); !ok) return ok.error();
  return h;
}

Result<std::unique_ptr<BenchHead>> make_ict_bench_head(const std::filesystem::path& dir) {
  Result<io::MeshWithTargets> kit = dir.empty() ? io::load_scanned_head() : io::load_ict_kit(dir);
  if (!kit) return kit.error();
  auto h = std::make_unique<BenchHead>();
  h->name = "ict";
  h->head.mesh = kit->mesh;
  auto rig = auto_rig(h->head.mesh);
  if (!rig) return Error{(dir.empty() ? std::string(io::kScannedHeadFile) : dir.string()) + ": cannot rig: " + rig.error().message};
  h->head.rig = std::move(*rig);
  if (auto ok = prepare(*h); !ok) return ok.error();
  std::vector<Mesh> targets;
  for (const char* name : kDenseShapeNames) {
    auto t = io::target_mesh(*kit, name);
    if (!t) return t.error();
    targets.push_back(std::move(*t));
  }
  if (auto ok = set_dense(*h, targets); !ok) return ok.error();
  return h;
}

void lids_frame(BenchHead& h, size_t method_index, long long frame) {
  h.engines[method_index]->pose(frame_state(frame), h.posed[method_index]);
}

void dense_blendshapes_frame(BenchHead& h, long long frame) {
  const auto w = dense_weights(frame_state(frame));
  evaluate_dense_blendshapes(h.dense, w, h.dense_out);
}

void naive_waters_frame(BenchHead& h, long long frame) {
  const LidState s = frame_state(frame);
  const EyelidEngine& waters = h.engine(LidMethod::waters_linear);
  std::array<std::array<double, 2>, 2> k;
  for (int e = 0; e < 2; ++e) k[e] = waters.contractions(Side(e), s.gaze.eye[e].pitch_deg);  // thesis eq. 3.10
  apply_naive_waters(h.naive, h.head.mesh, k, h.naive_out);
}

void memcpy_touched_frame(BenchHead& h) {
  std::memcpy(h.touched_out.data(), h.touched_rest.data(), h.touched_rest.size() * sizeof(float));
}

size_t memcpy_touched_bytes(const BenchHead& h) { return 2 * h.touched_rest.size() * sizeof(float); }

Result<BehaviourEngine> make_bench_behaviour(const Head& head, uint64_t seed) {
  BehaviourSpec spec;
  spec.duration_s = 1e6;  // the longest spec allowed: never done within a bench
  spec.fps = 60;
  spec.seed = seed;
  return BehaviourEngine::create(spec, head.rig.eyeballs());
}

const char* crowd_mode_name(CrowdMode m) { return m == CrowdMode::pose ? "pose" : "drive"; }

Result<Crowd> Crowd::create(const BenchHead& head, LidMethod method, int heads, CrowdMode mode) {
  Crowd c;
  c.head_ = &head;
  c.engine_ = &head.engine(method);
  c.mode_ = mode;
  c.behaviour_.reserve(size_t(heads));
  for (int i = 0; i < heads; ++i) {
    auto b = make_bench_behaviour(head.head, uint64_t(i + 1));
    if (!b) return b.error();
    c.behaviour_.push_back(std::move(*b));
  }
  if (mode == CrowdMode::pose) c.meshes_.assign(size_t(heads), head.head.mesh);
  else c.drives_.resize(size_t(heads));
  return c;
}

namespace {
void drive_head(const EyelidEngine& engine, const LidState& s, HeadDrive& d) {
  for (int e = 0; e < 2; ++e) {
    d.eye_rotation[size_t(e)] = eye_rotation(engine.head().rig.eyes[size_t(e)].eyeball, s.gaze.eye[e]).toRotationMatrix();
    const Side side = Side(e);
    d.contraction[size_t(e)] = {float(engine.contractions(side, s.lid_pitch(side, 0))[0]),
                                float(engine.contractions(side, s.lid_pitch(side, 1))[1])};
    d.yaw_deg[size_t(e)] = float(s.gaze.eye[e].yaw_deg);
    d.blink[size_t(e)] = float(s.blink[size_t(e)]);
  }
}
}  // namespace

double Crowd::run(int frames, int threads) {
  threads = std::max(1, std::min(threads, heads()));
  auto work = [this, frames, threads](int t) {
    // Thread t animates every threads-th head, frame by frame.
    for (int f = 0; f < frames; ++f)
      for (size_t i = size_t(t); i < behaviour_.size(); i += size_t(threads)) {
        const FrameState s = behaviour_[i].step();
        if (mode_ == CrowdMode::pose) engine_->pose(s, meshes_[i]);
        else drive_head(*engine_, s, drives_[i]);
      }
  };
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work, t);
  work(0);
  for (auto& th : pool) th.join();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double crowd_rate(Crowd& crowd, int threads, double min_s, int rounds) {
  int frames = 1;
  while (true) {
    const double s = crowd.run(frames, threads);
    if (s >= min_s || frames > (1 << 24)) break;
    frames = std::max(frames * 2, int(frames * 1.2 * min_s / std::max(s, 1e-9)));
  }
  std::vector<double> rate;
  for (int r = 0; r < rounds; ++r) rate.push_back(double(crowd.heads()) * frames / crowd.run(frames, threads));
  std::sort(rate.begin(), rate.end());
  return rate[rate.size() / 2];
}

}  // namespace palpebra::bench
