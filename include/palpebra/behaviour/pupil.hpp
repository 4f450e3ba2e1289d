// palpebra/behaviour/pupil.hpp: pupil diameter (mm) over time from the light
// level, the near response and pupillary unrest (hippus).
//
// Steady state. The diameter a pupil settles at for an adapting luminance L
// (cd/m^2) seen over a field of diameter field_deg at age y (years), both eyes
// open: Watson & Yellott 2012 (J. Vision 12(10):12) "unified formula", built on
// Stanley & Davies 1995:
//   F      = L * a * M            a = field area (deg^2) = pi (field_deg / 2)^2,
//                                 M = 1 for both eyes (0.1 for one; not used)
//   D_SD   = 7.75 - 5.75 (F/846)^0.41 / ((F/846)^0.41 + 2)
//   D_U    = D_SD + (y - 28.58) (0.02132 - 0.009562 D_SD)
// The two older fits physiology.md lists are here too, for comparison:
//   Moon & Spencer 1944 (in Watson & Yellott's units): D = 4.9 - 3 tanh(0.4 log10 L)
//   De Groot & Gebhard 1952: D = 7.175 exp(-0.00092 (7.597 + log10 L)^3)
//
// Light reflex. The pupil answers a change of light after a latency
// (latency_s, 0.25 s: Ellis 1981, "The pupillary light reflex in normal
// subjects", Br J Ophthalmol 65, and Pamplona, Oliveira & Baranoski 2009, ACM
// TOG 28(4), give a latency of a few hundred ms), then approaches the new
// steady diameter as a first-order lag whose time constant depends on the
// direction: constriction is fast (constriction_time_constant_s 0.3 s: 95 %
// done 3 tau after the latency, 1.15 s after the step, "within about a second") and redilation slow
// (redilation_time_constant_s 1.5 s: over seconds), as both sources describe:
//   target(t) = clamp(D_U(L(t - latency)) - near(t), min_mm, max_mm)
//   dD/dt     = (target - D) / tau,  tau = tau_c if target < D else tau_d
// integrated exactly between frames and at every delayed light change, so the
// trace does not depend on the frame rate.
//
// Near response (the near triad: convergence, accommodation, miosis). For a
// fixation at distance d the accommodative demand is A = 1 / d (dioptres, d in
// metres); the pupil narrows by near_mm_per_dioptre * A (0.4 mm/D: of the order
// of the 0.3 - 0.5 mm per dioptre of accommodation that Marg & Morgan 1949 and
// Kasthurirangan & Glasser 2005 report), capped at 10 D, through the same lag.
//
// Hippus. Pupillary unrest: slow fluctuation, mostly below 1-2 Hz, a few tenths
// of a mm (physiology.md; Duchowski et al.). Modelled as Gaussian noise through
// two first-order low-pass stages of time constant hippus_time_constant_s
// (0.5 s: corner 0.32 Hz, about 1 % of the power above 1 Hz) on a 20 Hz grid,
// linearly interpolated, scaled to RMS hippus_rms_mm (0.1 mm, so peaks of
// about +-0.3 mm), added to the lagged diameter; deterministic for a seed
// (random.hpp). Both pupils get the same value (the consensual light reflex:
// in a healthy person they are equal).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "palpebra/behaviour/random.hpp"

namespace palpebra {

// From t_s on, the light is cd_m2 (until the next step).
struct LightStep {
  double t_s = 0;
  double cd_m2 = 100;
};

struct PupilParams {
  double light_cd_m2 = 100;            // adapting luminance before the first step (an ordinary lit room)
  std::vector<LightStep> light_steps;  // sorted by t_s
  double field_deg = 60;               // diameter of the adapting field (Watson & Yellott's a)
  double age_years = 28.58;            // Watson & Yellott's reference age: no age term
  double latency_s = 0.25;
  double constriction_time_constant_s = 0.3;
  double redilation_time_constant_s = 1.5;
  double near_mm_per_dioptre = 0.4;
  double hippus_rms_mm = 0.1;          // 0: no hippus
  double hippus_time_constant_s = 0.5;
  double min_mm = 2, max_mm = 8;       // the physiological range (Watson & Yellott 2012)
};

// Steady diameters (mm) for luminance L (cd/m^2 > 0).
double moon_spencer_pupil_mm(double cd_m2);
double de_groot_gebhard_pupil_mm(double cd_m2);
double stanley_davies_pupil_mm(double cd_m2, double field_area_deg2);
double unified_pupil_mm(double cd_m2, double field_deg, double age_years);

// Accommodative demand (dioptres) of a binocular fixation with the given
// convergence (deg, the angle between the two lines of sight) and
// interpupillary distance (mm): 2 tan(c / 2) / ipd_m; 0 for c <= 0.
double near_dioptres(double convergence_deg, double ipd_mm);

class PupilModel {
 public:
  // Settled at t = 0 on light_cd_m2 (the light before every step, also one at
  // t = 0, which the pupil sees after the latency), with no near demand.
  PupilModel(const PupilParams& params, uint64_t seed);

  // The diameter (mm) at t_s (non-decreasing between calls) for a near demand
  // in dioptres; within [min_mm, max_mm].
  double step(double t_s, double near_dioptres);

  // The light (cd/m^2) in effect at t_s, and the steady diameter it gives.
  double light_at(double t_s) const;
  double steady_mm(double cd_m2) const;

 private:
  double hippus_at(double t_s);

  PupilParams p_;
  double t_ = 0, d_ = 4;
  Pcg32 rng_;
  double rho_ = 0, innov_ = 0;
  std::array<double, 2> stage_{};    // the two low-pass stages
  double prev_ = 0, next_ = 0;       // hippus at grid points k_ - 1 and k_
  long long k_ = 1;
};

}  // namespace palpebra
