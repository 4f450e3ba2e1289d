// palpebra/behaviour/behaviour_engine.hpp: gaze, blinks and lid saccades per
// frame, deterministic for a given spec and seed.
//
// Quick use:
//   auto engine = BehaviourEngine::create(spec, head.eyes());   // Result<>
//   while (!engine->done()) { FrameState f = engine->step(); ... lids.pose(f, posed) ... }
// or `simulate(spec, eyes)` for all frames at once.
//
// A frame is the eyelid engine's input, a LidState (lids/lid_state.hpp), and
// when it is and what started. What it holds, and what the eyelid engine does
// with it:
//   gaze            each eye's yaw/pitch (deg): saccades, pursuit, fixation,
//                   plus fixational micro-movements and the blink dip; within
//                   spec.limits.
//   blink[eye]      closure in [0, 1] (both eyes blink together).
//   lid_pitch_deg[eye][kUpperLid | kLowerLid]
//                   always set: the vertical eye angle (deg, + up) each lid should follow
//                   now: the eye's pitch without micro-movements or blink dip,
//                   passed through LidDynamics (lid saccades: ~5 ms late,
//                   smaller/slower upward, saturating at 450 deg/s, then
//                   settling on the eye), plus the optional lid drift. It equals
//                   the eye pitch once the eye has been still for a few hundred
//                   ms. An eyelid engine that places lids from the eye pitch
//                   uses this value instead of gaze[eye].pitch_deg; the lag is
//                   lid_pitch_deg - gaze pitch.
//   pupil_mm[eye]   pupil diameter (mm): light reflex, near response (from
//                   the eyes' convergence), hippus (pupil.hpp).
//   events          BehaviourEvent bits for what started in (previous frame, this frame].
//
// Timing: frame n is at t = n / fps. Saccade, blink and microsaccade times are
// drawn in continuous time from separate random streams, so the idle and
// scripted-fixation timeline does not depend on the frame rate (the trace is
// the same process sampled more or less often); pursuit catch-up saccades are
// decided at frame times. step() does not allocate.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "palpebra/behaviour/behaviour_spec.hpp"
#include "palpebra/eyes/eyeball.hpp"
#include "palpebra/lids/lid_state.hpp"

namespace palpebra {

constexpr int kUpperLid = 0;
constexpr int kLowerLid = 1;

enum BehaviourEvent : uint32_t {
  kEventSaccade = 1u << 0,          // a saccade started (any cause)
  kEventCatchUpSaccade = 1u << 1,   // ...it is a pursuit catch-up saccade
  kEventMicrosaccade = 1u << 2,     // a microsaccade started
  kEventBlink = 1u << 3,            // a blink started (any cause)
  kEventGazeEvokedBlink = 1u << 4,  // ...it is gaze-evoked
  kEventTarget = 1u << 5,           // a timeline event took over the gaze
};
// "saccade|blink" style names for a set of events ("" for none); order fixed.
std::string behaviour_event_names(uint32_t events);

// The LidState it carries: gaze, blink, lid_pitch_deg ([eye][kUpperLid/kLowerLid],
// always set) and the spec's scheduled expressions at this frame
// (docs/expressions.md). The eyelid engine poses a frame as it is.
struct FrameState : LidState {
  double t_s = 0;
  uint32_t events = 0;
  bool mutual_gaze = false;  // idle model, looking at the partner (state entered at saccade start)
  std::array<double, 2> pupil_mm{4, 4};  // [eye] pupil diameter (mm; pupil.hpp), from spec.pupil
};

class BehaviourEngine {
 public:
  // Validates the spec (see validate()) and places the eyes: on the first
  // timeline event if it is at t <= 0, else on the partner.
  static Result<BehaviourEngine> create(const BehaviourSpec& spec, const std::array<Eyeball, 2>& eyes);

  // The next frame (t = n / fps); continues past duration_s if called again.
  FrameState step();
  // Whether the next frame lies beyond spec.duration_s.
  bool done() const;
  long long frame_index() const { return n_; }
  const BehaviourSpec& spec() const { return spec_; }

 private:
  BehaviourEngine(const BehaviourSpec& spec, const std::array<Eyeball, 2>& eyes);

  struct Saccade {
    bool active = false;
    double t0 = 0, d = 1;
    SaccadeProfile profile;
    std::array<EyeAngles, 2> from{}, to{};
  };
  enum class Program { idle, fixate, pursue };

  EyeAngles base_at(int eye, double t) const;
  std::array<EyeAngles, 2> bases_at(double t) const;
  void go_to(double t0, const Gaze& target, bool instant, uint32_t flags);
  void apply_event(size_t index, double t0, bool instant);
  void idle_shift(double t0);
  void set_partner(const Vec3& p);
  Vec3 pursuit_point(const TargetEvent& ev, double t_rel) const;
  void pursue(double t);
  void advance_lid_drift(double t, std::array<double, 4>& out);

  BehaviourSpec spec_;
  std::array<Eyeball, 2> eyes_;
  Vec3 cyclops_mm_;
  Vec3 partner_default_;
  long long n_ = 0;
  double t_prev_ = 0;
  uint32_t pending_ = 0;

  std::array<EyeAngles, 2> base_{};
  Saccade sac_;
  double last_saccade_end_ = -1e9;
  Program program_ = Program::idle;
  size_t next_event_ = 0;
  size_t next_scripted_blink_ = 0;

  // Idle model state.
  IdleGazeParams idle_;
  double partner_yaw_ = 0, partner_pitch_ = 0, partner_dist_ = 1000;
  Vec3 partner_ = Vec3(0, 0, 1000);
  bool mutual_ = true;
  double next_shift_s_ = 1e300;

  // Pursuit state.
  size_t pursue_index_ = 0;
  double pursue_t0_ = 0, pursue_end_ = 0;
  std::array<EyeAngles, 2> pursue_prev_{};
  mutable size_t path_hint_ = 0;  // key segment of the last pursuit_point() call

  Pcg32 gaze_rng_, evoked_rng_, drift_rng_;
  BlinkGenerator blinks_;
  FixationalMotion fixational_;
  std::array<LidDynamics, 2> lids_;
  PupilModel pupil_;
  double ipd_mm_ = 63;

  // Lid drift: OU per [eye][lid] on a 20 Hz grid.
  std::array<double, 4> drift_prev_{}, drift_next_{};
  long long drift_k_ = 1;
  double drift_rho_ = 0, drift_innov_ = 0;
};

// All frames of a spec (frame_count(spec) of them).
Result<std::vector<FrameState>> simulate(const BehaviourSpec& spec, const std::array<Eyeball, 2>& eyes);

}  // namespace palpebra
