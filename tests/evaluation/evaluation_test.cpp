// The evaluation library's measurements: per-vertex error over a fixed region,
// the person-scaled gaze (thesis eq. 3.10 inverted), the scan fit recovering a
// shape the method itself made (gaze and blink), the penetration grid (the
// palpebra method never enters the globe; static lids do when the cornea turns
// under them), blink phase durations and the main sequence measured back.
#include <gtest/gtest.h>

#include <cmath>

#include "palpebra/behaviour/main_sequence.hpp"
#include "palpebra/evaluation/lid_sweep.hpp"
#include "palpebra/evaluation/penetration_grid.hpp"
#include "palpebra/evaluation/saccade_measurement.hpp"
#include "palpebra/evaluation/scan_fit.hpp"
#include "palpebra/evaluation/vertex_error.hpp"
#include "palpebra/builtin_head/builtin_head.hpp"

using namespace palpebra;

namespace {
const Head& head() {
  static const Head h = make_builtin_head();
  return h;
}

EyelidEngine engine_of(LidMethod m) {
  Calibration cal;
  if (m != LidMethod::eyeball_only) cal = *calibrate(head(), m, thesis_targets());
  return *EyelidEngine::create(head(), m, cal);
}

// The method's own pose of one eye: a "scan" it should fit exactly.
Mesh own_shape(const EyelidEngine& e, Side eye, double pitch, double blink) {
  Mesh out = head().mesh;
  LidState s;
  s.gaze[eye] = EyeAngles{0, pitch};
  s.blink[static_cast<int>(eye)] = blink;
  e.pose(s, out);
  return out;
}

std::vector<uint32_t> eyeball_vertices() {
  std::vector<uint32_t> v;
  for (const EyeRig& e : head().rig.eyes) v.insert(v.end(), e.eyeball.vertices.begin(), e.eyeball.vertices.end());
  return v;
}
}  // namespace

TEST(VertexError, RmsAndMaxOverTheRegionOnly) {
  Mesh a, b;
  a.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(3, 0, 0)};
  b = a;
  b.positions[1].y() = 3;  // moved 3 mm
  b.positions[2].z() = 4;  // moved 4 mm
  b.positions[3].x() += 10;  // outside the region below
  const VertexError e = vertex_error(a, b, {0, 1, 2});
  EXPECT_EQ(e.count, 3u);
  EXPECT_NEAR(e.rms_mm, std::sqrt((9.0 + 16.0) / 3.0), 1e-6);
  EXPECT_NEAR(e.max_mm, 4.0, 1e-6);
  EXPECT_EQ(e.max_vertex, 2u);
  EXPECT_EQ(vertex_error(a, b, {}).count, 0u);
  // Region = vertices moved > 0.1 mm, minus excluded ones.
  EXPECT_EQ(moved_vertices(a, b, 0.1), (std::vector<uint32_t>{1, 2, 3}));
  EXPECT_EQ(moved_vertices(a, b, 0.1, {3}), (std::vector<uint32_t>{1, 2}));
  EXPECT_EQ(moved_vertices(a, b, 3.5), (std::vector<uint32_t>{2, 3}));
  const auto d = vertex_distances(a, b, {0, 1, 2, 3});
  EXPECT_NEAR(error_in_range({0, 1, 2, 3}, d, 1, 2).rms_mm, std::sqrt(12.5), 1e-6);
  EXPECT_EQ(error_in_range({0, 1, 2, 3}, d, 1, 2).count, 2u);
}

TEST(PersonScaledGaze, InvertsTable42UpperColumnWithEq310Extrapolation) {
  // Person: +1.8 mm at +15°, −2.9 mm at −15°, 0 at 0 (Table 4.2).
  EXPECT_NEAR(*person_scaled_gaze(thesis_targets(), 0.9), 7.5, 1e-9);
  EXPECT_NEAR(*person_scaled_gaze(thesis_targets(), 3.6), 30.0, 1e-9);
  EXPECT_NEAR(*person_scaled_gaze(thesis_targets(), -5.8), -30.0, 1e-9);
  EXPECT_NEAR(*person_scaled_gaze(thesis_targets(), -1.45), -7.5, 1e-9);
  CalibrationTargets flat{"flat", {{0, 0, 0}, {10, 0, 0}}};
  EXPECT_FALSE(person_scaled_gaze(flat, 1.0).ok());
}

TEST(ScanFit, MethodFitsAGazeShapeItMadeItself) {
  // palpebra's own lids at 20° up (thesis calibration) as the "scan": the fit
  // matches both midpoints and reproduces the shape (calibration at θ = 20° is the
  // same contraction).
  const EyelidEngine e = engine_of(LidMethod::palpebra);
  const Mesh scan = own_shape(e, Side::left, 20, 0);
  const auto region = moved_vertices(head().mesh, scan, 0.1, eyeball_vertices());
  ASSERT_GT(region.size(), 50u);
  ScanFitOptions o;
  o.gaze_min_deg = 5;
  o.gaze_max_deg = 35;
  Result<ScanFit> f = fit_scan_gaze(head(), LidMethod::palpebra, Side::left, scan, region, o);
  ASSERT_TRUE(f.ok()) << f.error().message;
  EXPECT_NEAR(f->method_lids.upper_mm, f->scan.upper_mm, 0.05);
  EXPECT_NEAR(f->method_lids.lower_mm, f->scan.lower_mm, 0.05);
  EXPECT_LT(f->error.rms_mm, 0.05);
  EXPECT_GE(f->gaze_deg, 5);
  EXPECT_LE(f->gaze_deg, 35);
  // The eyeball-only baseline's error is the shape itself.
  const ScanFit base = scan_baseline(head(), Side::left, scan, region);
  EXPECT_NEAR(base.error.rms_mm, vertex_error(head().mesh, scan, region).rms_mm, 1e-12);
  EXPECT_GT(base.error.rms_mm, 10 * f->error.rms_mm);
}

TEST(ScanFit, LinearMuscleErrorDoesNotDependOnGazeSoGazeIsPersonScaled) {
  // waters-linear: lids = rest + k·field (thesis eq. 3.1), whatever the eye's
  // rotation, so the RMS curve is flat and θ comes from the person's scaling.
  const EyelidEngine e = engine_of(LidMethod::waters_linear);
  const Mesh scan = own_shape(e, Side::right, -20, 0);
  const auto region = moved_vertices(head().mesh, scan, 0.1, eyeball_vertices());
  ScanFitOptions o;
  o.gaze_min_deg = -35;
  o.gaze_max_deg = -5;
  o.grid_step_deg = 5;
  Result<ScanFit> f = fit_scan_gaze(head(), LidMethod::waters_linear, Side::right, scan, region, o);
  ASSERT_TRUE(f.ok()) << f.error().message;
  EXPECT_FALSE(f->gaze_from_error);
  EXPECT_LT(f->rms_spread_mm, o.flat_rms_mm);
  EXPECT_NEAR(f->gaze_deg, *person_scaled_gaze(thesis_targets(), f->scan.upper_mm), 1e-9);
  EXPECT_LT(f->error.rms_mm, 0.05);
}

TEST(ScanFit, BlinkClosureIsFoundFromTheUpperMargin) {
  const EyelidEngine e = engine_of(LidMethod::palpebra);
  const Mesh scan = own_shape(e, Side::left, 0, 0.6);
  const auto region = moved_vertices(head().mesh, scan, 0.1, eyeball_vertices());
  const ScanFit f = fit_scan_blink(e, Side::left, scan, region);
  EXPECT_NEAR(f.blink, 0.6, 0.01);
  EXPECT_LT(f.error.rms_mm, 0.05);
  EXPECT_NEAR(f.blink_min_rms, 0.6, 0.02);
}

TEST(PenetrationGrid, PalpebraNeverEntersTheGlobeStaticLidsDoWhenTheCorneaTurns) {
  const auto yaws = angle_steps(-40, 40, 20), pitches = angle_steps(-40, 40, 20);
  ASSERT_EQ(yaws.size(), 5u);
  const std::vector<double> blinks{0, 0.5, 1};
  const PenetrationGrid p = penetration_grid(engine_of(LidMethod::palpebra), yaws, pitches, blinks);
  ASSERT_EQ(p.depth_mm.size(), 75u);
  EXPECT_EQ(p.max_depth_mm, 0.0);
  const PenetrationGrid s = penetration_grid(engine_of(LidMethod::eyeball_only), yaws, pitches, blinks);
  EXPECT_GT(s.max_depth_mm, 0.1);  // the cornea's ≈1 mm bulge turns into lids that stay put
  EXPECT_EQ(s.max_depth_mm, s.at(size_t(std::find(blinks.begin(), blinks.end(), s.worst_blink) - blinks.begin()),
                                 size_t(std::find(pitches.begin(), pitches.end(), s.worst_pitch_deg) - pitches.begin()),
                                 size_t(std::find(yaws.begin(), yaws.end(), s.worst_yaw_deg) - yaws.begin())));
}

TEST(LidSweep, BlinkPhasesFollowTheClosureCurve) {
  // blink.hpp: closing 1 % -> 99 % takes 0.883 Tc; opening 99 % -> 1 % takes 0.817 To.
  BlinkShape b;
  b.closing_s = 0.08;
  b.hold_s = 0.01;
  b.opening_s = 0.2;
  const BlinkPhases p = blink_phases(b);
  EXPECT_NEAR(p.closing_ms(), 0.883 * 80, 0.5);
  EXPECT_NEAR(p.opening_ms(), 0.817 * 200, 1.0);
  const auto trace = blink_trace(engine_of(LidMethod::palpebra), Side::left, b, 0, 5);
  ASSERT_FALSE(trace.empty());
  EXPECT_NEAR(trace.front().upper_mm, 0, 1e-3);
  double lowest = 0;
  for (const auto& s : trace) lowest = std::min(lowest, s.aperture_mm);
  EXPECT_LT(lowest, 0.3);  // the fissure closes at full closure
}

TEST(SaccadeMeasurement, MainSequenceIsMeasuredBackFromATrace) {
  // One 10° horizontal saccade on the main sequence, sampled at 1 kHz.
  const MainSequence ms;
  const SaccadeKinematics k = saccade_kinematics(10, ms);
  std::vector<FrameState> frames;
  for (int i = 0; i < 300; ++i) {
    FrameState f;
    f.t_s = i / 1000.0;
    const double tau = (f.t_s - 0.1) / k.duration_s;
    const double yaw = 10 * k.profile.position(tau);
    f.gaze = Gaze::both(yaw, 0);
    frames.push_back(f);
  }
  const auto s = measure_saccades(frames);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_NEAR(s[0].amplitude_deg, 10, 1e-6);
  EXPECT_NEAR(s[0].duration_ms, 1000 * ms.duration_s(10), 2.0);
  EXPECT_NEAR(s[0].peak_velocity_deg_s, ms.peak_velocity_deg_s(10), 0.02 * ms.peak_velocity_deg_s(10));
  const LineFit lf = fit_line({1, 2, 3, 4}, {23.2, 25.4, 27.6, 29.8});
  EXPECT_NEAR(lf.slope, 2.2, 1e-9);
  EXPECT_NEAR(lf.intercept, 21, 1e-9);
  EXPECT_NEAR(lf.r2, 1, 1e-12);
}
