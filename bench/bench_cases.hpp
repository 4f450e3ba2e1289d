// The benchmark cases' bodies, shared by `palpebra bench` (apps/palpebra/cmd_bench.cpp)
// and the Google Benchmark suite (bench/lids_bench.cpp). Only setup and one
// frame of work live here; timing, medians and reporting are the callers'.
//
// Every per-frame case takes the frame number and derives the same drive from
// it (gaze and blink change every frame), so the eyelid methods and the
// baselines do the same work for the same input.
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "palpebra/behaviour/behaviour_engine.hpp"
#include "palpebra/error.hpp"
#include "palpebra/head/head_rig.hpp"
#include "baselines/dense_blendshapes.hpp"
#include "palpebra/lids/eyelid_engine.hpp"
#include "baselines/naive_waters.hpp"
#include "palpebra/lids/lid_method_traits.hpp"

namespace palpebra::bench {

// The eyelid methods the per-frame cases run, in report order.
inline constexpr std::array<LidMethod, 3> kBenchMethods = lid_moving_methods();

// The drive of frame n: both eyes' gaze sweeping ±20° yaw, ±15° pitch and the
// blink going through [0, 1], all changing every frame.
LidState frame_state(long long frame);

// A head with everything the per-frame cases need, built once.
struct BenchHead {
  std::string name;  // "builtin", "builtin-1mm", "ict"
  Head head;
  std::array<std::optional<EyelidEngine>, kBenchMethods.size()> engines;  // per kBenchMethods entry
  std::array<Mesh, kBenchMethods.size()> posed;                           // each method's output mesh
  DenseBlendshapes dense;
  std::vector<float> dense_out;
  NaiveWaters naive;
  Mesh naive_out;
  // memcpy-touched: the rest positions and normals of the vertices the
  // palpebra method touches, packed, and where they are copied to.
  std::vector<float> touched_rest, touched_out;

  size_t vertex_count() const { return head.mesh.vertex_count(); }
  const EyelidEngine& engine(LidMethod m) const;
};

// The built-in head at the given lid edge length (mm), with its dense deltas
// synthesized from the palpebra method's own poses (eyeLook*/eyeBlink per eye,
// full-mesh arrays).
Result<std::unique_ptr<BenchHead>> make_builtin_bench_head(float lid_edge_mm, std::string name);
// The ICT-FaceKit head: the shipped scanned head (palpebra/io/scanned_head.hpp)
// when `dir` is empty, else the kit's OBJs in `dir` (generic_neutral_mesh.obj and
// the eyeLook*/eyeBlink_{L,R}.obj shapes, centimetres), auto-rigged; its dense
// deltas are the real ICT shapes minus the neutral.
Result<std::unique_ptr<BenchHead>> make_ict_bench_head(const std::filesystem::path& dir = {});

// One frame of each case (the frame's drive from frame_state).
void lids_frame(BenchHead& h, size_t method_index, long long frame);  // pose + normals of the changed region
void dense_blendshapes_frame(BenchHead& h, long long frame);        // 10 dense deltas over every vertex
void naive_waters_frame(BenchHead& h, long long frame);             // 4 muscles over every vertex + all normals
void memcpy_touched_frame(BenchHead& h);                            // copies the palpebra method's bytes
// Bytes memcpy_touched_frame reads plus writes per frame.
size_t memcpy_touched_bytes(const BenchHead& h);

// The dense weights of a drive (eyeBlink, eyeLookDown, eyeLookIn, eyeLookOut,
// eyeLookUp; left eye then right, as ARKit names them).
std::array<float, 10> dense_weights(const LidState& s);
extern const std::array<const char*, 10> kDenseShapeNames;

// What a crowd computes per head-frame.
enum class CrowdMode {
  // Each head's behaviour step, then EyelidEngine::pose into that head's own
  // mesh: globes, lids and the normals of the changed region (CPU skinning).
  pose,
  // Each head's behaviour step, then only what a GPU needs to pose that head
  // in a vertex shader from the engine's precomputed per-vertex weights: both
  // eyes' rotation matrices (Listing) and the lid drive (the contraction of
  // each lid from its table, thesis eq. 3.10, the horizontal follow, blink).
  // No vertex is posed on the CPU. Reported separately, never as `pose`.
  drive,
};
const char* crowd_mode_name(CrowdMode m);

// One head's per-frame output in CrowdMode::drive.
struct HeadDrive {
  std::array<Eigen::Matrix3f, 2> eye_rotation;
  std::array<std::array<float, 2>, 2> contraction{};  // [eye][upper, lower], the method's unit
  std::array<float, 2> yaw_deg{}, blink{};
};

// A crowd: `heads` copies of one head, each with its own behaviour engine (its
// own seed) and its own posed mesh (pose) or drive (drive), sharing the eyelid
// engine.
class Crowd {
 public:
  static Result<Crowd> create(const BenchHead& head, LidMethod method, int heads, CrowdMode mode = CrowdMode::pose);
  // Animates every head for `frames` frames at 60 Hz on `threads` threads; returns wall seconds.
  double run(int frames, int threads);
  int heads() const { return int(behaviour_.size()); }
  CrowdMode mode() const { return mode_; }
  // The head every member is a copy of.
  const BenchHead& head() const { return *head_; }

 private:
  const BenchHead* head_ = nullptr;
  const EyelidEngine* engine_ = nullptr;
  CrowdMode mode_ = CrowdMode::pose;
  std::vector<BehaviourEngine> behaviour_;
  std::vector<Mesh> meshes_;
  std::vector<HeadDrive> drives_;
};

// Head-frames per wall second of `crowd` on `threads` threads: the frame count
// is grown until one run takes at least `min_s`, then the median of `rounds`
// such runs.
double crowd_rate(Crowd& crowd, int threads, double min_s, int rounds);

// A behaviour engine (idle gaze, default switches, 60 fps) that never finishes.
Result<BehaviourEngine> make_bench_behaviour(const Head& head, uint64_t seed);

}  // namespace palpebra::bench
