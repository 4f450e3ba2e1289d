// Behaviour spec: validation of every field, with the field named in the error.
#include "palpebra/behaviour/behaviour_spec.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace palpebra {

const char* target_kind_name(TargetKind k) {
  switch (k) {
    case TargetKind::fixate: return "fixate";
    case TargetKind::pursue: return "pursue";
    case TargetKind::idle: return "idle";
  }
  return "?";
}

double GazeEvokedBlinkParams::probability(double a) const {
  if (a < threshold_deg) return 0;
  return std::clamp(base_probability + slope_per_deg * (a - threshold_deg), 0.0, max_probability);
}

long long frame_count(const BehaviourSpec& s) {
  if (!(s.fps > 0) || !(s.duration_s >= 0)) return 0;
  return static_cast<long long>(std::floor(s.duration_s * s.fps + 1e-9)) + 1;
}

namespace {
struct Checker {
  std::string error;
  // Fails unless lo <= v <= hi (and v finite).
  void range(const std::string& field, double v, double lo, double hi, const char* unit = "") {
    if (!error.empty()) return;
    if (std::isfinite(v) && v >= lo && v <= hi) return;
    std::ostringstream m;
    m << field << ": expected a number in [" << lo << ", " << hi << "]" << unit << ", got " << v;
    error = m.str();
  }
  void require(bool ok, const std::string& msg) {
    if (error.empty() && !ok) error = msg;
  }
  void point(const std::string& field, const Vec3& p) {
    require(p.allFinite(), field + ": expected finite coordinates (mm)");
  }
};
}  // namespace

Result<void> validate(const BehaviourSpec& s) {
  Checker c;
  c.range("duration_s", s.duration_s, 0, 1e6, " s");
  c.range("fps", s.fps, 1e-3, 1e5, " frames/s");
  if (s.partner_mm) c.point("partner_mm", *s.partner_mm);
  c.range("limits.horizontal_deg", s.limits.horizontal_deg, 1, 90);
  c.range("limits.up_deg", s.limits.up_deg, 1, 90);
  c.range("limits.down_deg", s.limits.down_deg, 1, 90);
  c.range("main_sequence.duration_slope_ms_per_deg", s.main_sequence.duration_slope_ms_per_deg, 0.5, 10);
  c.range("main_sequence.duration_intercept_ms", s.main_sequence.duration_intercept_ms, 5, 100);
  c.range("main_sequence.peak_velocity_max_deg_s", s.main_sequence.peak_velocity_max_deg_s, 50, 2000);
  c.range("main_sequence.peak_velocity_scale_deg", s.main_sequence.peak_velocity_scale_deg, 0.5, 50);
  c.range("saccade_skew", s.saccade_skew, 0.05, 0.95);
  const BlinkParams& b = s.blink;
  c.range("blink.rate_per_min", b.rate_per_min, 0, 120, " blinks/min");
  c.range("blink.interval_log_sigma", b.interval_log_sigma, 0, 2);
  c.range("blink.closing_ms_primary", b.closing_ms_primary, 20, 500, " ms");
  c.range("blink.closing_ms_up30", b.closing_ms_up30, 20, 500, " ms");
  c.range("blink.closing_ms_down30", b.closing_ms_down30, 20, 500, " ms");
  c.range("blink.closing_jitter", b.closing_jitter, 0, 0.5);
  c.range("blink.hold_ms", b.hold_ms, 0, 1000, " ms");
  c.range("blink.opening_ratio", b.opening_ratio, 0.5, 10);
  c.range("blink.opening_ratio_jitter", b.opening_ratio_jitter, 0, 0.45 * b.opening_ratio);
  c.range("blink.dip_min_deg", b.dip_min_deg, 0, 10, " deg");
  c.range("blink.dip_max_deg", b.dip_max_deg, b.dip_min_deg, 10, " deg");
  c.range("blink.dip_nasal_ratio", b.dip_nasal_ratio, 0, 2);
  c.range("lid.latency_ms", s.lid.latency_ms, 0, 30, " ms");
  c.range("lid.down_gain", s.lid.down_gain, 0, 1.5);
  c.range("lid.up_gain", s.lid.up_gain, 0, 1.5);
  c.range("lid.down_velocity_limit_deg_s", s.lid.down_velocity_limit_deg_s, 10, 5000, " deg/s");
  c.range("lid.up_velocity_limit_deg_s", s.lid.up_velocity_limit_deg_s, 10, 5000, " deg/s");
  c.range("lid.settle_time_constant_ms", s.lid.settle_time_constant_ms, 1, 10000, " ms");
  c.range("fixational.drift_rms_deg", s.fixational.drift_rms_deg, 0, 2, " deg");
  c.range("fixational.grid_hz", s.fixational.grid_hz, 10, 2000, " Hz");
  c.range("fixational.microsaccade_rate_hz", s.fixational.microsaccade_rate_hz, 0, 10, " Hz");
  c.range("fixational.microsaccade_min_deg", s.fixational.microsaccade_min_deg, 0, 2, " deg");
  c.range("fixational.microsaccade_max_deg", s.fixational.microsaccade_max_deg, s.fixational.microsaccade_min_deg, 2,
          " deg");
  c.range("pursuit.gain", s.pursuit.gain, 0, 1.2);
  c.range("pursuit.catch_up_threshold_deg", s.pursuit.catch_up_threshold_deg, 0.1, 30, " deg");
  c.range("pursuit.refractory_ms", s.pursuit.refractory_ms, 0, 2000, " ms");
  c.range("gaze_evoked.threshold_deg", s.gaze_evoked.threshold_deg, 0, 90, " deg");
  c.range("gaze_evoked.base_probability", s.gaze_evoked.base_probability, 0, 1);
  c.range("gaze_evoked.slope_per_deg", s.gaze_evoked.slope_per_deg, 0, 1);
  c.range("gaze_evoked.max_probability", s.gaze_evoked.max_probability, 0, 1);
  c.range("lid_drift.rms_deg", s.lid_drift.rms_deg, 0, 5, " deg");
  c.range("lid_drift.time_constant_s", s.lid_drift.time_constant_s, 0.05, 600, " s");
  const PupilParams& pu = s.pupil;
  // Luminance: from starlight (1e-6 cd/m^2) to a sunlit scene (1e6 cd/m^2).
  c.range("pupil.light_cd_m2", pu.light_cd_m2, 1e-6, 1e6, " cd/m^2");
  for (size_t i = 0; i < pu.light_steps.size(); ++i) {
    const std::string f = "pupil.light[" + std::to_string(i) + "]";
    c.range(f + ".t_s", pu.light_steps[i].t_s, 0, 1e6, " s");
    c.range(f + ".cd_m2", pu.light_steps[i].cd_m2, 1e-6, 1e6, " cd/m^2");
    if (i > 0) c.require(pu.light_steps[i].t_s >= pu.light_steps[i - 1].t_s, f + ".t_s: expected steps sorted by time");
  }
  c.range("pupil.field_deg", pu.field_deg, 0.1, 180, " deg");
  c.range("pupil.age_years", pu.age_years, 1, 100, " years");
  c.range("pupil.latency_s", pu.latency_s, 0, 1, " s");
  c.range("pupil.constriction_time_constant_s", pu.constriction_time_constant_s, 0.01, 10, " s");
  c.range("pupil.redilation_time_constant_s", pu.redilation_time_constant_s, 0.01, 30, " s");
  c.range("pupil.near_mm_per_dioptre", pu.near_mm_per_dioptre, 0, 2, " mm/D");
  c.range("pupil.hippus_rms_mm", pu.hippus_rms_mm, 0, 1, " mm");
  c.range("pupil.hippus_time_constant_s", pu.hippus_time_constant_s, 0.05, 10, " s");
  if (s.idle) {
    const IdleGazeParams& p = *s.idle;
    c.range("idle.mutual_interval_mean_s", p.mutual_interval_mean_s, 0.05, 600, " s");
    c.range("idle.away_interval_mean_s", p.away_interval_mean_s, 0.05, 600, " s");
    c.range("idle.return_probability", p.return_probability, 0.01, 1);
    c.range("idle.interval_log_sigma", p.interval_log_sigma, 0, 2);
    c.range("idle.max_offset_deg", p.max_offset_deg, 0.5, 60, " deg");
    double sum = 0;
    for (size_t i = 0; i < 8; ++i) {
      c.range("idle.direction_weights[" + std::to_string(i) + "]", p.direction_weights[i], 0, 1);
      sum += p.direction_weights[i];
    }
    c.require(std::abs(sum - 1.0) < 1e-3, "idle.direction_weights: expected 8 weights that sum to 1, got sum " +
                                              std::to_string(sum));
  }
  for (size_t i = 0; i < s.blink_times_s.size(); ++i) {
    c.range("blink_times_s[" + std::to_string(i) + "]", s.blink_times_s[i], 0, 1e6, " s");
    if (i > 0)
      c.require(s.blink_times_s[i] >= s.blink_times_s[i - 1],
                "blink_times_s[" + std::to_string(i) + "]: expected times in increasing order");
  }
  for (size_t i = 0; i < s.timeline.size(); ++i) {
    const TargetEvent& e = s.timeline[i];
    const std::string f = "timeline[" + std::to_string(i) + "]";
    c.range(f + ".t_s", e.t_s, 0, 1e6, " s");
    if (i > 0) c.require(e.t_s >= s.timeline[i - 1].t_s, f + ".t_s: expected events sorted by time");
    if (e.point_mm) c.point(f + ".point_mm", *e.point_mm);
    switch (e.kind) {
      case TargetKind::fixate:
        c.require(e.point_mm.has_value(), f + ": a fixate event needs point_mm");
        break;
      case TargetKind::pursue:
        c.require(!e.path.empty(), f + ".path: a pursue event needs at least one key");
        for (size_t k = 0; k < e.path.size(); ++k) {
          const std::string pk = f + ".path[" + std::to_string(k) + "]";
          c.range(pk + ".t_s", e.path[k].t_s, 0, 1e6, " s (relative to the event)");
          if (k > 0) c.require(e.path[k].t_s > e.path[k - 1].t_s, pk + ".t_s: expected key times to increase");
          c.point(pk + ".point_mm", e.path[k].point_mm);
        }
        break;
      case TargetKind::idle: break;
    }
  }
  for (size_t i = 0; i < s.expressions.size() && c.error.empty(); ++i) {
    const std::string f = "expression[" + std::to_string(i) + "]";
    c.range(f + ".t_s", s.expressions[i].t_s, 0, 1e6, " s");
    if (c.error.empty())
      if (Result<void> ok = validate_expression_event(s.expressions[i], f); !ok) c.error = ok.error().message;
  }
  if (!c.error.empty()) return Error{c.error};
  return {};
}

}  // namespace palpebra
