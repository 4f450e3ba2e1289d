// Pupil diameter: Watson & Yellott's unified steady state, a delayed
// first-order light reflex (fast constriction, slow redilation), the near
// response and hippus (equations in pupil.hpp). Transcendentals through
// portable_math so a seed gives the same bits everywhere.
#include "palpebra/behaviour/pupil.hpp"

#include <algorithm>
#include <cmath>

#include "palpebra/behaviour/portable_math.hpp"

namespace palpebra {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kLn10 = 2.30258509299404568402;
constexpr double kHippusGridHz = 20.0;
constexpr double kMaxNearDioptres = 10.0;

double log10_of(double x) { return portable::log(x) / kLn10; }
double tanh_of(double x) {
  if (x > 20) return 1.0;
  if (x < -20) return -1.0;
  const double e = portable::exp(2.0 * x);
  return (e - 1.0) / (e + 1.0);
}
double pow_of(double x, double y) { return portable::exp(y * portable::log(x)); }
}  // namespace

double moon_spencer_pupil_mm(double L) { return 4.9 - 3.0 * tanh_of(0.4 * log10_of(L)); }

double de_groot_gebhard_pupil_mm(double L) {
  const double u = 7.597 + log10_of(L);
  return 7.175 * portable::exp(-0.00092 * u * u * u);
}

double stanley_davies_pupil_mm(double L, double area_deg2) {
  const double f = pow_of(L * area_deg2 / 846.0, 0.41);
  return 7.75 - 5.75 * f / (f + 2.0);
}

double unified_pupil_mm(double L, double field_deg, double age_years) {
  const double area = kPi * 0.25 * field_deg * field_deg;
  const double d_sd = stanley_davies_pupil_mm(L, area);  // both eyes: M = 1
  return d_sd + (age_years - 28.58) * (0.02132 - 0.009562 * d_sd);
}

double near_dioptres(double convergence_deg, double ipd_mm) {
  if (!(convergence_deg > 0) || !(ipd_mm > 0)) return 0.0;
  const double h = 0.5 * convergence_deg * kPi / 180.0;
  const double dpt = 2.0 * (portable::sin(h) / portable::cos(h)) / (ipd_mm * 1e-3);
  return std::min(dpt, kMaxNearDioptres);
}

PupilModel::PupilModel(const PupilParams& p, uint64_t seed) : p_(p), rng_(seed, 0x70757069ull /* "pupi" */) {
  d_ = std::clamp(steady_mm(p_.light_cd_m2), p_.min_mm, p_.max_mm);
  // Two cascaded AR(1) stages x1' = rho x1 + s1 sqrt(1 - rho^2) N, x2' = rho x2 + (1 - rho) x1'.
  // Stationary var(x2) = var(x1) (1 + rho^2) / (1 + rho)^2, so s1 is scaled to give RMS hippus_rms_mm.
  const double tau = std::max(p_.hippus_time_constant_s, 1e-3);
  rho_ = portable::exp(-1.0 / (kHippusGridHz * tau));
  const double s1 = p_.hippus_rms_mm * (1.0 + rho_) / std::sqrt(1.0 + rho_ * rho_);
  innov_ = s1 * std::sqrt(1.0 - rho_ * rho_);
  stage_[0] = s1 * rng_.normal();
  stage_[1] = stage_[0];
  // Burn in 10 time constants so x2 starts from its stationary distribution.
  const int burn = static_cast<int>(10.0 * tau * kHippusGridHz) + 1;
  for (int i = 0; i < burn; ++i) {
    stage_[0] = rho_ * stage_[0] + innov_ * rng_.normal();
    stage_[1] = rho_ * stage_[1] + (1.0 - rho_) * stage_[0];
  }
  prev_ = stage_[1];
  stage_[0] = rho_ * stage_[0] + innov_ * rng_.normal();
  stage_[1] = rho_ * stage_[1] + (1.0 - rho_) * stage_[0];
  next_ = stage_[1];
}

double PupilModel::light_at(double t) const {
  double l = p_.light_cd_m2;
  for (const LightStep& s : p_.light_steps) {
    if (s.t_s > t) break;
    l = s.cd_m2;
  }
  return l;
}

double PupilModel::steady_mm(double cd_m2) const { return unified_pupil_mm(cd_m2, p_.field_deg, p_.age_years); }

double PupilModel::hippus_at(double t) {
  const double dt = 1.0 / kHippusGridHz;
  while (static_cast<double>(k_) * dt < t) {
    prev_ = next_;
    stage_[0] = rho_ * stage_[0] + innov_ * rng_.normal();
    stage_[1] = rho_ * stage_[1] + (1.0 - rho_) * stage_[0];
    next_ = stage_[1];
    ++k_;
  }
  const double w = 1.0 - (static_cast<double>(k_) * dt - t) * kHippusGridHz;
  return prev_ + w * (next_ - prev_);
}

double PupilModel::step(double t, double near_dpt) {
  const double near = p_.near_mm_per_dioptre * std::clamp(near_dpt, 0.0, kMaxNearDioptres);
  // Exact first-order approach on each piece of (t_, t] where the delayed light is constant.
  double a = t_;
  while (a < t) {
    double b = t;
    for (const LightStep& s : p_.light_steps) {
      const double c = s.t_s + p_.latency_s;  // where the pupil starts to see this step
      if (c > a && c < b) b = c;
    }
    // The light seen during (a, b): no delayed change lies inside, so its midpoint's.
    const double seen = light_at(0.5 * (a + b) - p_.latency_s);
    const double target = std::clamp(steady_mm(seen) - near, p_.min_mm, p_.max_mm);
    const double tau = target < d_ ? p_.constriction_time_constant_s : p_.redilation_time_constant_s;
    d_ = target + (d_ - target) * portable::exp(-(b - a) / tau);
    a = b;
  }
  t_ = std::max(t_, t);
  const double h = p_.hippus_rms_mm > 0 ? hippus_at(t) : 0.0;
  return std::clamp(d_ + h, p_.min_mm, p_.max_mm);
}

}  // namespace palpebra
