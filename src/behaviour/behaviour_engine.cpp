// The behaviour engine: scripted and idle gaze (Eyes Alive, Lee, Badler &
// Badler 2002), main-sequence saccades, smooth pursuit with catch-up saccades,
// blinks with gaze-dependent kinematics, fixational micro-movements and lid
// saccades (Becker & Fuchs 1988), composed per frame.
#include "palpebra/behaviour/behaviour_engine.hpp"

#include <algorithm>
#include <cmath>

#include "palpebra/behaviour/portable_math.hpp"
#include "palpebra/eyes/listing.hpp"

namespace palpebra {

namespace {
constexpr double kDriftGridHz = 20.0;

double cyclopean_distance(const std::array<EyeAngles, 2>& a, const std::array<EyeAngles, 2>& b) {
  const double dy = 0.5 * ((a[0].yaw_deg + a[1].yaw_deg) - (b[0].yaw_deg + b[1].yaw_deg));
  const double dp = 0.5 * ((a[0].pitch_deg + a[1].pitch_deg) - (b[0].pitch_deg + b[1].pitch_deg));
  return std::sqrt(dy * dy + dp * dp);
}

uint64_t stream_seed(uint64_t seed, int k) {
  SplitMix64 sm(seed);
  uint64_t v = 0;
  for (int i = 0; i <= k; ++i) v = sm.next();
  return v;
}

BlinkParams engine_blink_params(const BehaviourSpec& s) {
  BlinkParams b = s.blink;
  b.spontaneous = b.spontaneous && s.switches.blinks;
  return b;
}
}  // namespace

std::string behaviour_event_names(uint32_t e) {
  static const std::pair<uint32_t, const char*> names[] = {
      {kEventSaccade, "saccade"}, {kEventCatchUpSaccade, "catch_up"}, {kEventMicrosaccade, "microsaccade"},
      {kEventBlink, "blink"},     {kEventGazeEvokedBlink, "gaze_evoked"}, {kEventTarget, "target"}};
  std::string out;
  for (const auto& [bit, name] : names)
    if (e & bit) {
      if (!out.empty()) out += '|';
      out += name;
    }
  return out;
}

BehaviourEngine::BehaviourEngine(const BehaviourSpec& spec, const std::array<Eyeball, 2>& eyes)
    : spec_(spec),
      eyes_(eyes),
      gaze_rng_(stream_seed(spec.seed, 0), 0x67617A65ull /* "gaze" */),
      evoked_rng_(stream_seed(spec.seed, 1), 0x65766F6Bull /* "evok" */),
      drift_rng_(stream_seed(spec.seed, 2), 0x64726674ull /* "drft" */),
      blinks_(engine_blink_params(spec), stream_seed(spec.seed, 3)),
      fixational_(spec.fixational, spec.main_sequence, stream_seed(spec.seed, 4)),
      lids_{LidDynamics(spec.lid), LidDynamics(spec.lid)},
      pupil_(spec.pupil, stream_seed(spec.seed, 5)) {
  for (Eyeball& e : eyes_) e.vertices.clear();
  cyclops_mm_ = 0.5f * (eyes_[0].centre + eyes_[1].centre);
  ipd_mm_ = static_cast<double>((eyes_[0].centre - eyes_[1].centre).norm());
  Vec3 fwd = eyes_[0].primary_direction + eyes_[1].primary_direction;
  fwd = fwd.norm() > 1e-6f ? fwd.normalized() : Vec3::UnitZ();
  partner_default_ = spec_.partner_mm ? *spec_.partner_mm : Vec3(cyclops_mm_ + 1000.f * fwd);

  const double rho = portable::exp(-1.0 / (kDriftGridHz * spec_.lid_drift.time_constant_s));
  drift_rho_ = rho;
  drift_innov_ = spec_.lid_drift.rms_deg * std::sqrt(1.0 - rho * rho);
  for (int i = 0; i < 4; ++i) {
    drift_prev_[i] = spec_.lid_drift.rms_deg * drift_rng_.normal();
    drift_next_[i] = drift_rho_ * drift_prev_[i] + drift_innov_ * drift_rng_.normal();
  }

  // Initial gaze: the first event if it starts at 0, else idle on the partner.
  if (!spec_.timeline.empty() && spec_.timeline[0].t_s <= 0) {
    apply_event(0, 0.0, true);
    next_event_ = 1;
  } else {
    program_ = Program::idle;
    idle_ = spec_.idle ? *spec_.idle : idle_gaze_params(spec_.mode);
    set_partner(partner_default_);
    mutual_ = true;
    go_to(0.0, look_at(eyes_, partner_), true, 0);
    next_shift_s_ = gaze_rng_.log_normal_with_mean(idle_.mutual_interval_mean_s, idle_.interval_log_sigma);
  }
  pending_ &= kEventTarget;  // frame 0 reports a timeline event placed at t = 0
  for (int i = 0; i < 2; ++i) lids_[i].reset(0.0, base_[i].pitch_deg);
}

Result<BehaviourEngine> BehaviourEngine::create(const BehaviourSpec& spec, const std::array<Eyeball, 2>& eyes) {
  Result<void> ok = validate(spec);
  if (!ok) return ok.error();
  return BehaviourEngine(spec, eyes);
}

bool BehaviourEngine::done() const { return static_cast<double>(n_) / spec_.fps > spec_.duration_s + 1e-9; }

EyeAngles BehaviourEngine::base_at(int i, double t) const {
  if (!sac_.active) return base_[i];
  const double s = sac_.profile.position((t - sac_.t0) / sac_.d);
  return EyeAngles{sac_.from[i].yaw_deg + (sac_.to[i].yaw_deg - sac_.from[i].yaw_deg) * s,
                   sac_.from[i].pitch_deg + (sac_.to[i].pitch_deg - sac_.from[i].pitch_deg) * s};
}

std::array<EyeAngles, 2> BehaviourEngine::bases_at(double t) const { return {base_at(0, t), base_at(1, t)}; }

void BehaviourEngine::set_partner(const Vec3& p) {
  partner_ = p;
  const Vec3 d = p - cyclops_mm_;
  partner_dist_ = std::max(50.0, static_cast<double>(d.norm()));
  yaw_pitch_of(d, partner_yaw_, partner_pitch_);
}

void BehaviourEngine::go_to(double t0, const Gaze& target, bool instant, uint32_t flags) {
  const std::array<EyeAngles, 2> to = target.eye;
  if (instant) {
    base_ = to;
    sac_.active = false;
    return;
  }
  const std::array<EyeAngles, 2> from = bases_at(t0);
  const double a = cyclopean_distance(from, to);
  if (a < 1e-3) {
    base_ = to;
    sac_.active = false;
    return;
  }
  const SaccadeKinematics k = saccade_kinematics(a, spec_.main_sequence, spec_.saccade_skew);
  sac_.active = true;
  sac_.t0 = t0;
  sac_.d = k.duration_s;
  sac_.profile = k.profile;
  sac_.from = from;
  sac_.to = to;
  base_ = to;
  pending_ |= kEventSaccade | flags;
  // No spontaneous blink may start before the saccade is halfway through its
  // deceleration (past its peak velocity).
  blinks_.block_starts(t0, t0 + k.duration_s * (1.0 - 0.5 * k.profile.fall));
  if (spec_.switches.micro_movements) fixational_.recentre(t0, k.duration_s);
  if (spec_.switches.gaze_evoked_blinks && a >= spec_.gaze_evoked.threshold_deg) {
    const double pitch = 0.5 * (from[0].pitch_deg + from[1].pitch_deg);
    if (evoked_rng_.bernoulli(spec_.gaze_evoked.probability(a)) && blinks_.trigger(t0, pitch))
      pending_ |= kEventGazeEvokedBlink;
  }
}

Vec3 BehaviourEngine::pursuit_point(const TargetEvent& ev, double t) const {
  const std::vector<PathKey>& k = ev.path;
  if (t <= k.front().t_s) return k.front().point_mm;
  if (t >= k.back().t_s) return k.back().point_mm;
  // Key segment [lo, lo+1] containing t: walk from the last segment used
  // (pursuit time only moves forward), no allocation.
  size_t lo = std::min(path_hint_, k.size() - 2);
  while (lo > 0 && k[lo].t_s > t) --lo;
  while (lo + 2 < k.size() && k[lo + 1].t_s <= t) ++lo;
  path_hint_ = lo;
  const size_t hi = lo + 1;
  const double t0 = k[lo].t_s, t1 = k[hi].t_s, h = t1 - t0;
  const double u = (t - t0) / h;
  const Vec3d p0 = k[lo].point_mm.cast<double>(), p1 = k[hi].point_mm.cast<double>();
  if (ev.interpolation == PathInterpolation::linear || k.size() < 3) return (p0 + u * (p1 - p0)).cast<float>();
  // Catmull-Rom (cubic Hermite with central-difference tangents; one-sided at the ends).
  auto tangent = [&](size_t i) -> Vec3d {
    const size_t a = i == 0 ? 0 : i - 1, b = std::min(i + 1, k.size() - 1);
    return (k[b].point_mm.cast<double>() - k[a].point_mm.cast<double>()) / (k[b].t_s - k[a].t_s);
  };
  const Vec3d m0 = tangent(lo) * h, m1 = tangent(hi) * h;
  const double u2 = u * u, u3 = u2 * u;
  const Vec3d p = (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 + (u3 - u2) * m1;
  return p.cast<float>();
}

void BehaviourEngine::apply_event(size_t index, double t0, bool instant) {
  const TargetEvent& ev = spec_.timeline[index];
  pending_ |= kEventTarget;
  switch (ev.kind) {
    case TargetKind::fixate:
      program_ = Program::fixate;
      go_to(t0, look_at(eyes_, *ev.point_mm), instant, 0);
      break;
    case TargetKind::idle:
      program_ = Program::idle;
      idle_ = spec_.idle ? *spec_.idle : idle_gaze_params(ev.mode);
      set_partner(ev.point_mm ? *ev.point_mm : partner_default_);
      mutual_ = true;
      go_to(t0, look_at(eyes_, partner_), instant, 0);
      next_shift_s_ = t0 + std::max(gaze_rng_.log_normal_with_mean(idle_.mutual_interval_mean_s,
                                                                    idle_.interval_log_sigma),
                                    (sac_.active ? sac_.d : 0.0) + 0.06);
      break;
    case TargetKind::pursue: {
      program_ = Program::pursue;
      pursue_index_ = index;
      path_hint_ = 0;
      pursue_t0_ = t0;
      pursue_end_ = t0 + ev.path.back().t_s;
      // Aim at where the target will be when the saccade lands.
      const std::array<EyeAngles, 2> from = bases_at(t0);
      const Gaze now = look_at(eyes_, pursuit_point(ev, 0.0));
      const double d = instant ? 0.0 : spec_.main_sequence.duration_s(cyclopean_distance(from, now.eye));
      go_to(t0, look_at(eyes_, pursuit_point(ev, d)), instant, 0);
      pursue_prev_ = now.eye;
      break;
    }
  }
}

void BehaviourEngine::idle_shift(double t0) {
  bool to_mutual = false;
  if (!mutual_) to_mutual = gaze_rng_.bernoulli(idle_.return_probability);
  Gaze target;
  if (to_mutual) {
    target = look_at(eyes_, partner_);
  } else {
    const GazeOffset o = draw_gaze_offset(gaze_rng_, idle_);
    const Vec3 dir = gaze_direction(partner_yaw_ + o.yaw_deg, partner_pitch_ + o.pitch_deg);
    target = look_at(eyes_, Vec3(cyclops_mm_ + static_cast<float>(partner_dist_) * dir));
  }
  mutual_ = to_mutual;
  go_to(t0, target, false, 0);
  const double mean = mutual_ ? idle_.mutual_interval_mean_s : idle_.away_interval_mean_s;
  const double interval = gaze_rng_.log_normal_with_mean(mean, idle_.interval_log_sigma);
  next_shift_s_ = t0 + std::max(interval, (sac_.active ? sac_.d : 0.0) + 0.06);
}

void BehaviourEngine::pursue(double t) {
  const TargetEvent& ev = spec_.timeline[pursue_index_];
  if (t >= pursue_end_) {
    // Path over: hold on its last point (a corrective saccade if off by > 0.5 deg).
    program_ = Program::fixate;
    const Gaze last = look_at(eyes_, ev.path.back().point_mm);
    if (!sac_.active && cyclopean_distance(base_, last.eye) > 0.5) go_to(t, last, false, 0);
    return;
  }
  const Gaze target = look_at(eyes_, pursuit_point(ev, t - pursue_t0_));
  const std::array<EyeAngles, 2> prev = pursue_prev_;
  pursue_prev_ = target.eye;
  if (sac_.active) return;
  const double g = spec_.pursuit.gain;
  for (int i = 0; i < 2; ++i) {
    base_[i].yaw_deg += g * (target.eye[i].yaw_deg - prev[i].yaw_deg);
    base_[i].pitch_deg += g * (target.eye[i].pitch_deg - prev[i].pitch_deg);
  }
  if (t - last_saccade_end_ < spec_.pursuit.refractory_ms * 1e-3) return;
  const double err = cyclopean_distance(base_, target.eye);
  if (err <= spec_.pursuit.catch_up_threshold_deg) return;
  // Catch-up saccade to the target's position extrapolated to the landing time.
  const double dt = t - t_prev_;
  if (dt <= 0) return;
  auto predicted = [&](double ahead) {
    Gaze p = target;
    for (int i = 0; i < 2; ++i) {
      p.eye[i].yaw_deg += (target.eye[i].yaw_deg - prev[i].yaw_deg) / dt * ahead;
      p.eye[i].pitch_deg += (target.eye[i].pitch_deg - prev[i].pitch_deg) / dt * ahead;
    }
    return p;
  };
  Gaze aim = predicted(spec_.main_sequence.duration_s(err));
  aim = predicted(spec_.main_sequence.duration_s(cyclopean_distance(base_, aim.eye)));
  go_to(t, aim, false, kEventCatchUpSaccade);
}

void BehaviourEngine::advance_lid_drift(double t, std::array<double, 4>& out) {
  const double dt = 1.0 / kDriftGridHz;
  while (drift_k_ * dt < t) {
    drift_prev_ = drift_next_;
    for (int i = 0; i < 4; ++i) drift_next_[i] = drift_rho_ * drift_prev_[i] + drift_innov_ * drift_rng_.normal();
    ++drift_k_;
  }
  const double w = 1.0 - (drift_k_ * dt - t) * kDriftGridHz;
  for (int i = 0; i < 4; ++i) out[i] = drift_prev_[i] + w * (drift_next_[i] - drift_prev_[i]);
}

FrameState BehaviourEngine::step() {
  const double t = static_cast<double>(n_) / spec_.fps;

  // 1. Gaze events up to t, in time order: timeline events and idle shifts.
  for (;;) {
    const double te = next_event_ < spec_.timeline.size() ? spec_.timeline[next_event_].t_s : 1e300;
    const double ts = program_ == Program::idle ? next_shift_s_ : 1e300;
    if (std::min(te, ts) > t) break;
    if (sac_.active && sac_.t0 + sac_.d <= std::min(te, ts)) {
      sac_.active = false;
      last_saccade_end_ = sac_.t0 + sac_.d;
    }
    if (te <= ts) {
      apply_event(next_event_, te, false);
      ++next_event_;
    } else {
      idle_shift(ts);
    }
  }
  if (sac_.active && sac_.t0 + sac_.d <= t) {
    sac_.active = false;
    last_saccade_end_ = sac_.t0 + sac_.d;
  }
  if (program_ == Program::pursue) pursue(t);

  // 2. The smooth eye angles (no micro-movements, no blink dip).
  std::array<EyeAngles, 2> base = bases_at(t);
  for (EyeAngles& b : base) b.pitch_deg = std::clamp(b.pitch_deg, -spec_.limits.down_deg, spec_.limits.up_deg);
  const double pitch = 0.5 * (base[0].pitch_deg + base[1].pitch_deg);

  // 3. Blinks (scripted ones first, then spontaneous and gaze-evoked).
  while (next_scripted_blink_ < spec_.blink_times_s.size() && spec_.blink_times_s[next_scripted_blink_] <= t) {
    blinks_.trigger(spec_.blink_times_s[next_scripted_blink_], pitch);
    ++next_scripted_blink_;
  }
  const BlinkSample b = blinks_.advance(t, pitch);
  if (b.started) pending_ |= kEventBlink;

  // 4. Fixational micro-movements.
  FixationalMotion::Sample fm;
  if (spec_.switches.micro_movements) {
    fm = fixational_.advance(t, !sac_.active && program_ != Program::pursue);
    if (fm.microsaccade_started) pending_ |= kEventMicrosaccade;
  }

  // 5. Compose.
  FrameState f;
  f.t_s = t;
  const double dip = spec_.switches.blink_eye_dip ? b.dip_deg : 0.0;
  std::array<std::array<double, 2>, 2> lid_pitch{};
  for (int i = 0; i < 2; ++i) {
    const double nasal = eyes_[i].side == Side::left ? -1.0 : 1.0;  // toward the midline
    f.gaze.eye[i].yaw_deg = base[i].yaw_deg + fm.yaw_deg + nasal * dip * spec_.blink.dip_nasal_ratio;
    f.gaze.eye[i].pitch_deg = base[i].pitch_deg + fm.pitch_deg - dip;
    f.gaze.eye[i].yaw_deg = std::clamp(f.gaze.eye[i].yaw_deg, -spec_.limits.horizontal_deg, spec_.limits.horizontal_deg);
    f.gaze.eye[i].pitch_deg = std::clamp(f.gaze.eye[i].pitch_deg, -spec_.limits.down_deg, spec_.limits.up_deg);
    const double lid = spec_.switches.lid_saccades ? lids_[i].step(t, base[i].pitch_deg) : base[i].pitch_deg;
    lid_pitch[i] = {lid, lid};
  }
  if (spec_.switches.lid_drift) {
    std::array<double, 4> d{};
    advance_lid_drift(t, d);
    for (int i = 0; i < 2; ++i)
      for (int l = 0; l < 2; ++l) lid_pitch[i][l] += d[2 * i + l];
  }
  f.lid_pitch_deg = lid_pitch;
  f.blink = {b.closure, b.closure};
  // Pupils (consensual: both the same), narrowing with the smooth convergence.
  const double convergence = eyes_[0].side == Side::left ? base[1].yaw_deg - base[0].yaw_deg : base[0].yaw_deg - base[1].yaw_deg;
  const double pupil = pupil_.step(t, near_dioptres(convergence, ipd_mm_));
  f.pupil_mm = {pupil, pupil};
  // Scheduled expressions (no random draws: the gaze and blink streams are untouched).
  if (!spec_.expressions.empty()) f.expression = expression_at(spec_.expressions, t);
  f.mutual_gaze = program_ == Program::idle && mutual_;
  f.events = pending_;
  pending_ = 0;
  t_prev_ = t;
  ++n_;
  return f;
}

Result<std::vector<FrameState>> simulate(const BehaviourSpec& spec, const std::array<Eyeball, 2>& eyes) {
  Result<BehaviourEngine> engine = BehaviourEngine::create(spec, eyes);
  if (!engine) return engine.error();
  std::vector<FrameState> frames;
  const long long n = frame_count(spec);
  frames.reserve(static_cast<size_t>(n));
  for (long long i = 0; i < n; ++i) frames.push_back(engine->step());
  return frames;
}

}  // namespace palpebra
