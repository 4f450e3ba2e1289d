// Solving contraction tables from lid-displacement targets (thesis eqs. 3.8, 3.9).
//
// The thesis converts each measured displacement d_i to a contraction with the
// muscle's inverse, k_i = |d_i| / (|v|·a) (thesis eq. 3.8). That inverse is the
// linear case of what is done here: for each row the lid's measured vertical
// displacement (measure_eye on the posed head, the eye turned to the row's
// pitch) is driven to the target by secant steps, falling back to bisection
// once a bracket is known. For the linear muscle methods the starting point is
// the thesis's inverse on the vertical component, which already lands on the
// target (the iteration only confirms it); the palpebra method (arcs, globe
// contact) needs a few steps. The upper and
// lower lids are solved alternately until both rows agree (their muscles share
// only the canthi, so this converges in one or two rounds).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "lid_engine_data.hpp"
#include "palpebra/eyes/eye_pose.hpp"
#include "palpebra/lids/lid_measurements.hpp"

namespace palpebra {

namespace {

constexpr double kSolveTolMm = 0.002;  // well inside the ±0.05 mm contract

struct Solver {
  const Head& head;
  const detail::EngineData& data;
  int eye;
  Mesh& work;
  const std::vector<uint32_t> no_clearance{};

  EyeMeasurement measure(double pitch, double ku, double kl) {
    const detail::EyeDrive d = detail::eye_drive(head.rig.eyes[eye].eyeball, EyeAngles{0, pitch}, ku, kl);
    data.pose_eye(head, eye, d, work);
    return measure_eye(head.mesh, work, head.rig.eyes[eye], d.angles, no_clearance);
  }

  // The thesis's inverse (thesis eqs. 3.4, 3.8: k = d / (a·|v|)) for the linear
  // muscle methods, on the vertical component the target is given in: the
  // margin midpoint moves by k·(a·v) per unit k, so k = d_y / (a·v)_y. Returns
  // `fallback` for the palpebra method (its k is an angle, not linear) or when
  // the midpoint does not move vertically.
  double thesis_inverse(bool upper, double target_mm, double fallback) const {
    const detail::EyeLids& L = data.eyes[eye];
    if (L.unit_upper.empty()) return fallback;
    const auto& unit = upper ? L.unit_upper : L.unit_lower;
    const MarginPoint mp = visible_margin_midpoint(head.mesh, head.rig.eyes[eye], upper);
    const auto& vs = L.regions.vertices;
    auto unit_of = [&](uint32_t v) -> Vec3 {
      auto it = std::lower_bound(vs.begin(), vs.end(), v);
      return (it != vs.end() && *it == v) ? unit[size_t(it - vs.begin())] : Vec3::Zero();
    };
    const Vec3 per_k = (1 - mp.t) * unit_of(mp.a) + mp.t * unit_of(mp.b);
    const double dy = double(per_k.dot(L.regions.frame.y));
    return std::abs(dy) > 1e-6 ? target_mm / dy : fallback;
  }

  // Finds k in [lo, hi] with g(k) = 0, starting from k0.
  template <class G>
  double solve(G g, double k0, double lo, double hi, double& residual) {
    double a = std::clamp(k0, lo, hi), fa = g(a);
    if (std::abs(fa) < kSolveTolMm) {
      residual = fa;
      return a;
    }
    const double probe = 0.02 * (hi - lo);
    double b = std::clamp(a + (fa > 0 ? -probe : probe), lo, hi), fb = g(b);
    // Once g has been seen on both sides of 0, keep the closest point on each
    // side: a bracket for bisection (g may increase or decrease with k).
    bool bracket = false;
    double xn = 0, fn = 0, xp = 0, fp = 0;  // g(xn) < 0 <= g(xp)
    bool have_n = false, have_p = false;
    auto record = [&](double x, double f) {
      if (f < 0) {
        if (!have_n || std::abs(f) < std::abs(fn)) xn = x, fn = f;
        have_n = true;
      } else {
        if (!have_p || std::abs(f) < std::abs(fp)) xp = x, fp = f;
        have_p = true;
      }
      bracket = have_n && have_p;
    };
    record(a, fa);
    record(b, fb);
    for (int it = 0; it < 60; ++it) {
      if (std::abs(fb) < kSolveTolMm) break;
      double c;
      if (fb != fa) c = b - fb * (b - a) / (fb - fa);
      else c = b + (fb > 0 ? -probe : probe);
      if (bracket) {
        const double l = std::min(xn, xp), h = std::max(xn, xp);
        if (!(c > l && c < h) || it % 4 == 3) c = 0.5 * (xn + xp);  // bisection keeps it safe
      }
      c = std::clamp(c, lo, hi);
      if (c == b) {
        if (b == lo || b == hi) break;  // pinned at the muscle's range
        c = bracket ? 0.5 * (xn + xp) : b + (fb > 0 ? -probe : probe);
      }
      a = b, fa = fb;
      b = c, fb = g(b);
      record(b, fb);
    }
    residual = fb;
    return b;
  }
};

std::string row_name(const CalibrationTargets& t, size_t i) {
  std::ostringstream m;
  m << "row " << i + 1 << " (pitch " << t.rows[i].pitch_deg << " deg)";
  return m.str();
}

// The tables' range and unit for a method, before any row is solved.
MethodCalibration empty_tables(LidMethod method) {
  const LidMethodTraits& traits = lid_method_traits(method);
  MethodCalibration mc;
  mc.method = method;
  for (auto& e : mc.eyes)
    for (ContractionTable* t : {&e.upper, &e.lower}) {
      t->k_min = traits.k_min;
      t->k_max = traits.k_max;
      t->unit = traits.contraction_unit;
    }
  return mc;
}

}  // namespace

namespace detail {

Result<MethodCalibration> calibrate_method(const Head& head, const EngineData& data,
                                           const CalibrationTargets& targets) {
  const LidMethod method = data.method;
  MethodCalibration mc = empty_tables(method);
  if (!lid_method_traits(method).moves_lids()) return mc;
  const double k_min = lid_method_traits(method).k_min, k_max = lid_method_traits(method).k_max;
  const std::string unit = lid_method_traits(method).contraction_unit;
  Mesh work = head.mesh;
  for (int e = 0; e < 2; ++e) {
    Solver s{head, data, e, work};
    EyeCalibration& ec = mc.eyes[e];
    double ku_prev = 0, kl_prev = 0;
    for (size_t i = 0; i < targets.rows.size(); ++i) {
      const CalibrationRow& row = targets.rows[i];
      // A row at rest (0 mm) starts from the rest contraction, 0, which the
      // solve keeps when it meets the target there: the rest pose is then the
      // input (issue #17) instead of a solve's residual off it.
      double ku = s.thesis_inverse(true, row.upper_mm, row.upper_mm == 0 ? 0.0 : ku_prev),
             kl = s.thesis_inverse(false, row.lower_mm, row.lower_mm == 0 ? 0.0 : kl_prev);
      double ru = 0, rl = 0;
      for (int round = 0; round < 6; ++round) {
        ku = s.solve([&](double k) { return s.measure(row.pitch_deg, k, kl).upper_lid_mm - row.upper_mm; }, ku,
                     k_min, k_max, ru);
        kl = s.solve([&](double k) { return s.measure(row.pitch_deg, ku, k).lower_lid_mm - row.lower_mm; }, kl,
                     k_min, k_max, rl);
        const EyeMeasurement m = s.measure(row.pitch_deg, ku, kl);
        ru = m.upper_lid_mm - row.upper_mm;
        rl = m.lower_lid_mm - row.lower_mm;
        if (std::abs(ru) < kSolveTolMm && std::abs(rl) < kSolveTolMm) break;
      }
      for (auto [lid, r] : {std::pair<const char*, double>{"upper", ru}, {"lower", rl}})
        if (!(std::abs(r) <= 0.05)) {
          std::ostringstream m;
          m << "calibrate " << lid_method_name(method) << ", " << side_name(Side(e)) << " eye, " << lid << " lid, "
            << row_name(targets, i) << ": cannot reach the target within the muscle's range [" << k_min << ", "
            << k_max << "] " << unit << " (off by " << r << " mm)";
          return Error{m.str()};
        }
      ec.upper.pitch_deg.push_back(row.pitch_deg);
      ec.upper.contraction.push_back(ku);
      ec.upper.residual_mm.push_back(ru);
      ec.lower.pitch_deg.push_back(row.pitch_deg);
      ec.lower.contraction.push_back(kl);
      ec.lower.residual_mm.push_back(rl);
      ku_prev = ku;
      kl_prev = kl;
    }
  }
  return mc;
}

}  // namespace detail

Result<Calibration> calibrate(const Head& head, const std::vector<LidMethod>& methods,
                              const CalibrationTargets& targets) {
  auto checked = targets_from_rows(targets.name, targets.rows);
  if (!checked) return checked.error();
  Calibration cal;
  cal.targets_name = targets.name;
  cal.targets = targets.rows;
  for (LidMethod method : methods) {
    if (cal.find(method)) continue;
    if (!lid_method_traits(method).moves_lids()) {
      cal.methods.push_back(empty_tables(method));
      continue;
    }
    auto built = detail::EngineData::build(head, method);
    if (!built) return Error{std::string("calibrate ") + lid_method_name(method) + ": " + built.error().message};
    Result<MethodCalibration> mc = detail::calibrate_method(head, *built, targets);
    if (!mc) return mc.error();
    cal.methods.push_back(std::move(*mc));
  }
  return cal;
}

Result<Calibration> calibrate(const Head& head, LidMethod method, const CalibrationTargets& targets) {
  return calibrate(head, std::vector<LidMethod>{method}, targets);
}

}  // namespace palpebra
