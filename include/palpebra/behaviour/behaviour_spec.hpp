// palpebra/behaviour/behaviour_spec.hpp: what the behaviour engine is asked to
// do, as plain data (the TOML/JSON loader is in io/behaviour_spec_file.hpp).
//
// A spec is a duration, a frame rate, a seed, an idle mode and a timeline of
// target events. Without a timeline the eyes follow the idle (Eyes Alive) model
// for `mode` around the partner. Each event takes over the gaze from its time
// until the next event:
//   fixate  look at point_mm (a saccade on the main sequence; near points
//           converge the eyes), then hold with fixational micro-movements;
//   pursue  follow a moving point (path keys, times relative to the event) by
//           smooth pursuit with catch-up saccades; after the last key, fixate it;
//   idle    return to the idle model in `mode` (around point_mm if given, else
//           the spec's partner).
// Points are millimetres in the head frame (+Y up, +Z forward, +X the head's left).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "palpebra/behaviour/blink.hpp"
#include "palpebra/behaviour/fixational_motion.hpp"
#include "palpebra/behaviour/idle_gaze.hpp"
#include "palpebra/behaviour/lid_dynamics.hpp"
#include "palpebra/behaviour/main_sequence.hpp"
#include "palpebra/behaviour/pupil.hpp"
#include "palpebra/error.hpp"
#include "palpebra/eyes/gaze.hpp"
#include "palpebra/expressions/expression_schedule.hpp"

namespace palpebra {

enum class TargetKind { fixate, pursue, idle };
enum class PathInterpolation { linear, cubic };  // cubic: Catmull-Rom through the keys
const char* target_kind_name(TargetKind k);

struct PathKey {
  double t_s = 0;                      // relative to the event's t_s
  Vec3 point_mm = Vec3(0, 0, 1000);
};

struct TargetEvent {
  double t_s = 0;                      // when the event takes over (s)
  TargetKind kind = TargetKind::fixate;
  std::optional<Vec3> point_mm;        // fixate: required; idle: partner override
  std::vector<PathKey> path;           // pursue: >= 1 key, times increasing, first >= 0
  PathInterpolation interpolation = PathInterpolation::linear;
  GazeMode mode = GazeMode::listening; // idle
};

// Per-feature switches.
struct BehaviourSwitches {
  bool blinks = true;              // spontaneous blinks (scripted blink_times_s still blink)
  bool gaze_evoked_blinks = true;  // blinks with large gaze shifts
  bool lid_saccades = true;        // off: lid_pitch_deg = eye pitch
  bool micro_movements = true;     // drift, tremor, microsaccades
  bool blink_eye_dip = true;       // eyes rotate down and nasally during blinks
  bool lid_drift = false;          // slow idiosyncratic lid drift (Becker & Fuchs 1988)
};

// Smooth pursuit (gain < 1 lets a position error build up) and catch-up saccades.
struct PursuitParams {
  double gain = 0.9;                    // eye velocity / target velocity
  double catch_up_threshold_deg = 2.5;  // position error that triggers a catch-up saccade
  double refractory_ms = 100;           // no catch-up sooner than this after a saccade
};

// Gaze-evoked blinks: for a gaze shift of A >= threshold_deg, a blink starts
// with the saccade with probability min(max_probability, base + slope (A - threshold)).
// Defaults 0.3 at 25 deg rising 2.5 % per degree to 0.8 (Peters & Qureshi 2010
// and animators' practice; humotion uses 0.33 after every saccade).
struct GazeEvokedBlinkParams {
  double threshold_deg = 25;
  double base_probability = 0.3;
  double slope_per_deg = 0.025;
  double max_probability = 0.8;
  double probability(double amplitude_deg) const;
};

// Slow lid drift during fixation: an Ornstein-Uhlenbeck offset per lid.
struct LidDriftParams {
  double rms_deg = 0.4;        // about 0.1 mm at the lid margin
  double time_constant_s = 3;
};

struct BehaviourSpec {
  double duration_s = 10;
  double fps = 60;
  uint64_t seed = 1;
  GazeMode mode = GazeMode::listening;       // idle mode when nothing is scripted
  std::optional<Vec3> partner_mm;            // default: 1 m ahead of the eyes' midpoint
  std::vector<TargetEvent> timeline;         // sorted by t_s
  std::vector<double> blink_times_s;         // scripted blinks (always on)
  BehaviourSwitches switches;
  GazeLimits limits;
  MainSequence main_sequence;
  double saccade_skew = 0.4;                 // acceleration share of the profile tapers
  BlinkParams blink;                         // rate_per_min: spontaneous rate (default 17)
  LidSaccadeParams lid;
  FixationalParams fixational;
  PursuitParams pursuit;
  GazeEvokedBlinkParams gaze_evoked;
  LidDriftParams lid_drift;
  std::optional<IdleGazeParams> idle;        // overrides idle_gaze_params(mode) for every mode
  std::vector<ExpressionEvent> expressions;  // FACS expressions over time (docs/expressions.md)
  PupilParams pupil;                         // light level, light reflex, near response, hippus (pupil.hpp)
};

// Checks every field; the error names it ("timeline[2].path[1].t_s: ...").
Result<void> validate(const BehaviourSpec& spec);

// Number of frames simulate() produces: frames at t = n / fps for t <= duration_s.
long long frame_count(const BehaviourSpec& spec);

}  // namespace palpebra
