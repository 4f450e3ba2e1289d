// Living pupils (behaviour/pupil.hpp): steady diameter against luminance, the
// light reflex's latency and its fast constriction / slow redilation, hippus,
// the near response, and the engine's per-frame pupil diameters.
#include "palpebra/behaviour/pupil.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "behaviour_test_util.hpp"

using namespace palpebra;
using behaviour_test::forward_eyes;
using behaviour_test::quiet_spec;

namespace {

PupilParams no_hippus() {
  PupilParams p;
  p.hippus_rms_mm = 0;
  return p;
}

// The first time (s) after t0 at which the trace crosses `level`, sampled every dt.
double time_to_reach(PupilModel& m, double t0, double dt, double level, bool falling, double t_max) {
  for (double t = t0; t <= t_max; t += dt) {
    const double d = m.step(t, 0.0);
    if (falling ? d <= level : d >= level) return t - t0;
  }
  return 1e9;
}

}  // namespace

// Moon & Spencer 1944 (in Watson & Yellott 2012's units): D = 4.9 - 3 tanh(0.4
// log10 L): 4.9 mm at 1 cd/m^2 (tanh 0), tending to 7.9 mm in the dark and 1.9 mm
// in bright light, 4.9 -+ 3 tanh(0.8) = 2.908 / 6.892 mm at 100 / 0.01 cd/m^2.
TEST(Pupil, MoonSpencerFormulaValues) {
  EXPECT_NEAR(moon_spencer_pupil_mm(1.0), 4.9, 1e-12);
  EXPECT_NEAR(moon_spencer_pupil_mm(100.0), 4.9 - 3 * std::tanh(0.8), 1e-9);
  EXPECT_NEAR(moon_spencer_pupil_mm(0.01), 4.9 + 3 * std::tanh(0.8), 1e-9);
  EXPECT_NEAR(moon_spencer_pupil_mm(1e-9), 7.9, 0.01);
  EXPECT_NEAR(moon_spencer_pupil_mm(1e9), 1.9, 0.01);
}

// De Groot & Gebhard 1952: D = 7.175 exp(-0.00092 (7.597 + log10 L)^3): 4.793 mm
// at 1 cd/m^2, 7.175 mm at L = 10^-7.597 (the cube vanishes).
TEST(Pupil, DeGrootGebhardFormulaValues) {
  EXPECT_NEAR(de_groot_gebhard_pupil_mm(1.0), 7.175 * std::exp(-0.00092 * 7.597 * 7.597 * 7.597), 1e-9);
  EXPECT_NEAR(de_groot_gebhard_pupil_mm(1.0), 4.793, 1e-3);
  EXPECT_NEAR(de_groot_gebhard_pupil_mm(std::pow(10.0, -7.597)), 7.175, 1e-9);
}

// Watson & Yellott 2012 unified formula, built on Stanley & Davies 1995:
// D_SD = 7.75 - 5.75 (F/846)^0.41 / ((F/846)^0.41 + 2) with F = L a (a in
// deg^2): at F = 846 cd/m^2 deg^2 D_SD = 7.75 - 5.75/3; age changes the
// diameter by (y - 28.58)(0.02132 - 0.009562 D_SD), so at the reference age
// it is Stanley & Davies, and older eyes have smaller pupils in the dark.
TEST(Pupil, UnifiedFormulaValuesAndAgeTerm) {
  EXPECT_NEAR(stanley_davies_pupil_mm(846.0, 1.0), 7.75 - 5.75 / 3.0, 1e-9);
  EXPECT_NEAR(stanley_davies_pupil_mm(1.0, 846.0), 7.75 - 5.75 / 3.0, 1e-9);
  const double field = 2.0 * std::sqrt(846.0 / M_PI);  // a field of 846 deg^2
  EXPECT_NEAR(unified_pupil_mm(1.0, field, 28.58), 7.75 - 5.75 / 3.0, 1e-9);
  const double d = 7.75 - 5.75 / 3.0;
  EXPECT_NEAR(unified_pupil_mm(1.0, field, 68.58), d + 40 * (0.02132 - 0.009562 * d), 1e-9);
  EXPECT_LT(unified_pupil_mm(0.01, 60, 70), unified_pupil_mm(0.01, 60, 20));
}

// The model's steady state (unified formula, 60 deg field, reference age)
// agrees with the two older fits to other data over 0.01 - 10,000 cd/m^2, as
// Watson & Yellott's Figure of the formulas shows: within 0.35 mm of Moon &
// Spencer and 1.1 mm of De Groot & Gebhard, and stays in 2 - 8 mm; it falls
// monotonically with luminance.
TEST(Pupil, SteadyStateMatchesTheLiterature) {
  const PupilModel m(no_hippus(), 1);
  double prev = 1e9;
  for (double L : {0.01, 0.1, 1.0, 10.0, 100.0, 1000.0, 10000.0}) {
    const double d = m.steady_mm(L);
    EXPECT_NEAR(d, moon_spencer_pupil_mm(L), 0.35) << L;
    EXPECT_NEAR(d, de_groot_gebhard_pupil_mm(L), 1.1) << L;
    EXPECT_GE(d, 2.0);
    EXPECT_LE(d, 8.0);
    EXPECT_LT(d, prev) << L;
    prev = d;
  }
}

// A settled pupil keeps its steady diameter: 100 cd/m^2 gives about 2.9 mm.
TEST(Pupil, SettledPupilHoldsItsSteadyDiameter) {
  PupilModel m(no_hippus(), 1);
  for (double t = 0; t < 3; t += 0.1) EXPECT_NEAR(m.step(t, 0), m.steady_mm(100), 1e-12) << t;
  EXPECT_NEAR(m.steady_mm(100), 2.9, 0.05);
}

// Light step 1 -> 1000 cd/m^2 at t = 1 s: no change before the latency
// (0.25 s; Ellis 1981, Pamplona et al. 2009); then constriction with time
// constant 0.3 s (63 % of the way 0.3 s after the latency; 95 % 3 tau after
// it, 1.15 s after the step: "constriction within about a second"); stepping back to 1 cd/m^2 redilates with 1.5 s (63 % at
// 1.5 s after the latency), so redilation is much slower than constriction.
TEST(Pupil, LightStepLatencyThenFastConstrictionAndSlowRedilation) {
  PupilParams p = no_hippus();
  p.light_cd_m2 = 1;
  p.light_steps = {{1.0, 1000.0}, {6.0, 1.0}};
  PupilModel m(p, 1);
  const double dark = m.steady_mm(1), bright = m.steady_mm(1000);
  ASSERT_GT(dark - bright, 2.0);
  const double dt = 0.001;
  for (int k = 0; k <= 1250; ++k) ASSERT_DOUBLE_EQ(m.step(k * dt, 0), dark) << "before the latency, t " << k * dt;
  const double level_c = bright + (dark - bright) * std::exp(-1.0);
  const double tc = time_to_reach(m, 1.25 + dt, dt, level_c, true, 5.9) + dt;
  EXPECT_NEAR(tc, 0.3, 0.003) << "constriction time constant";
  PupilModel m2(p, 1);
  for (int k = 0; k < 2200; ++k) m2.step(k * dt, 0);
  EXPECT_LT(m2.step(2.2, 0) - bright, 0.05 * (dark - bright)) << "95 % constricted 1.2 s after the step";
  EXPECT_GT(m2.step(2.2, 0) - bright, 0.03 * (dark - bright)) << "but not much sooner (3 tau = 0.9 s after the latency)";

  // Redilation from the (settled) bright pupil after the step back at 6 s.
  PupilModel m3(p, 1);
  for (int k = 0; k <= 6250; ++k) m3.step(k * dt, 0);
  const double start = m3.step(6.25, 0);
  EXPECT_NEAR(start, bright, 1e-6) << "no redilation before the latency";
  const double level_d = dark - (dark - start) * std::exp(-1.0);
  const double td = time_to_reach(m3, 6.25 + dt, dt, level_d, false, 20) + dt;
  EXPECT_NEAR(td, 1.5, 0.003) << "redilation time constant";
  EXPECT_GT(td, 3 * tc);
}

// The trace does not depend on the frame rate: the lag is integrated exactly
// between frames and at the delayed light change (24 fps and 1 kHz agree).
TEST(Pupil, LightReflexIndependentOfFrameRate) {
  PupilParams p = no_hippus();
  p.light_cd_m2 = 0.5;
  p.light_steps = {{0.51, 2000.0}};
  PupilModel a(p, 1), b(p, 1);
  for (int k = 0; k <= 72; ++k) {
    const double t = k / 24.0;
    for (int j = 1; j <= 1000 / 24; ++j) b.step(t - 1.0 / 24 + j / 1000.0, 0);
    EXPECT_NEAR(a.step(t, 0), b.step(t, 0), 1e-12) << t;
  }
}

// Hippus (physiology.md: slow, mostly below 1-2 Hz, a few tenths of a mm):
// over 5 minutes at 20 Hz the fluctuation's RMS is 0.1 mm within 25 %, no
// excursion beyond 0.6 mm, less than 5 % of its power above 1 Hz (a DFT), and
// the same seed gives the same trace while another seed gives another.
TEST(Pupil, HippusAmplitudeFrequencyAndDeterminism) {
  PupilParams p;  // hippus on (0.1 mm RMS), constant light
  PupilModel m(p, 42), same(p, 42), other(p, 43);
  const double steady = m.steady_mm(p.light_cd_m2);
  const double fs = 20;
  const int n = 6000;
  std::vector<double> x(n);
  double ss = 0, worst = 0, diff_other = 0;
  for (int k = 0; k < n; ++k) {
    const double t = k / fs;
    const double d = m.step(t, 0);
    ASSERT_EQ(d, same.step(t, 0)) << "deterministic for a seed, t " << t;
    diff_other = std::max(diff_other, std::abs(d - other.step(t, 0)));
    x[size_t(k)] = d - steady;
    ss += x[size_t(k)] * x[size_t(k)];
    worst = std::max(worst, std::abs(x[size_t(k)]));
  }
  const double rms = std::sqrt(ss / n);
  EXPECT_NEAR(rms, 0.1, 0.025);
  EXPECT_LT(worst, 0.6);
  EXPECT_GT(diff_other, 0.05) << "another seed, another trace";
  // Power spectrum over 0 < f < fs/2 (DFT at each bin), share above 1 Hz.
  double total = 0, high = 0;
  for (int j = 1; j < n / 2; ++j) {
    double re = 0, im = 0;
    const double w = 2 * M_PI * j / n;
    for (int k = 0; k < n; ++k) {
      re += x[size_t(k)] * std::cos(w * k);
      im -= x[size_t(k)] * std::sin(w * k);
    }
    const double pw = re * re + im * im;
    total += pw;
    if (j * fs / n > 1.0) high += pw;
  }
  EXPECT_LT(high / total, 0.05) << "share of the hippus power above 1 Hz";
}

// The near triad: at the same light, fixating near narrows the pupil by
// near_mm_per_dioptre per dioptre of accommodative demand (0.4 mm/D, of the
// order Marg & Morgan 1949 and Kasthurirangan & Glasser 2005 report): 25 cm is
// 4 D, so about 1.6 mm smaller once settled. The demand from a convergence of
// 2 atan(31.5 / 250) for a 63 mm IPD is 4 D.
TEST(Pupil, NearFixationNarrowsThePupil) {
  const double c = 2 * std::atan(31.5 / 250.0) * 180 / M_PI;
  EXPECT_NEAR(near_dioptres(c, 63), 4.0, 1e-9);
  EXPECT_EQ(near_dioptres(0, 63), 0.0);
  EXPECT_EQ(near_dioptres(-2, 63), 0.0);
  PupilParams p = no_hippus();
  p.light_cd_m2 = 1;  // a dim room: room to constrict
  PupilModel far(p, 1), near(p, 1);
  double df = 0, dn = 0;
  for (double t = 0; t <= 5; t += 0.01) {
    df = far.step(t, 0);
    dn = near.step(t, 4.0);
  }
  EXPECT_NEAR(df - dn, 1.6, 0.01);
}

// The behaviour engine: every frame's pupils lie in 2 - 8 mm and are equal
// (consensual reflex); a near fixation (25 cm) gives a smaller pupil than a far
// one (2 m) under the same light; spec.pupil.light_cd_m2 sets the level
// (brighter, smaller); a light step in the spec shows after the latency.
TEST(Pupil, EngineFramesCarryPupilsThatFollowLightAndVergence) {
  auto run = [](double light, double z_mm, const std::vector<LightStep>& steps = {}) {
    BehaviourSpec s = quiet_spec(3, 60);
    s.pupil.light_cd_m2 = light;
    s.pupil.light_steps = steps;
    TargetEvent e;
    e.t_s = 0;
    e.kind = TargetKind::fixate;
    e.point_mm = Vec3(0, 0, static_cast<float>(z_mm));
    s.timeline.push_back(e);
    auto frames = simulate(s, forward_eyes());
    EXPECT_TRUE(frames.ok());
    return *frames;
  };
  const auto far = run(10, 2000), near = run(10, 250), bright = run(1000, 2000);
  for (const FrameState& f : far) {
    EXPECT_GE(f.pupil_mm[0], 2.0);
    EXPECT_LE(f.pupil_mm[0], 8.0);
    EXPECT_EQ(f.pupil_mm[0], f.pupil_mm[1]);
  }
  EXPECT_LT(near.back().pupil_mm[0], far.back().pupil_mm[0] - 1.0);
  EXPECT_LT(bright.back().pupil_mm[0], far.back().pupil_mm[0] - 0.5);
  const auto stepped = run(10, 2000, {{1.0, 1000.0}});
  EXPECT_EQ(stepped[60 + 12].pupil_mm[0], far[60 + 12].pupil_mm[0]) << "1.2 s: before the 0.25 s latency ends";
  EXPECT_LT(stepped.back().pupil_mm[0], far.back().pupil_mm[0] - 0.5);
}

// validate(): the pupil fields' ranges, each error naming the field.
TEST(Pupil, SpecValidationNamesThePupilField) {
  BehaviourSpec s;
  s.pupil.light_cd_m2 = -5;
  auto r = validate(s);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("pupil.light_cd_m2"), std::string::npos) << r.error().message;
  s = BehaviourSpec{};
  s.pupil.light_steps = {{2.0, 10.0}, {1.0, 10.0}};
  r = validate(s);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("pupil.light[1].t_s"), std::string::npos) << r.error().message;
  s = BehaviourSpec{};
  s.pupil.redilation_time_constant_s = 0;
  r = validate(s);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("pupil.redilation_time_constant_s"), std::string::npos) << r.error().message;
}
