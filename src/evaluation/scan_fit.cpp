// Fitting a lid method to a scanned lid shape: calibration on the margin
// midpoints (thesis eqs. 3.8-3.10), gaze by minimum per-vertex error, blink
// closure by bisection. See scan_fit.hpp for the procedure.
#include "palpebra/evaluation/scan_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "palpebra/lids/lid_method_traits.hpp"

namespace palpebra {

MarginDisplacement margin_displacement(const Mesh& rest, const Mesh& shape, const EyeRig& eye) {
  const MarginPoint up = visible_margin_midpoint(rest, eye, true);
  const MarginPoint lo = visible_margin_midpoint(rest, eye, false);
  return {double(up.at(shape.positions).y()) - double(up.at(rest.positions).y()),
          double(lo.at(shape.positions).y()) - double(lo.at(rest.positions).y())};
}

Result<double> person_scaled_gaze(const CalibrationTargets& t, double upper_mm) {
  std::vector<CalibrationRow> rows = t.rows;
  if (rows.size() < 2) return Error{"targets '" + t.name + "': need at least two rows to scale the gaze"};
  // Segment whose upper range holds upper_mm; the end segments extrapolate.
  auto solve = [&](size_t i) -> Result<double> {
    const CalibrationRow &a = rows[i], &b = rows[i + 1];
    const double du = b.upper_mm - a.upper_mm;
    if (std::abs(du) < 1e-9) return Error{"targets '" + t.name + "': the upper-lid column is flat"};
    return a.pitch_deg + (upper_mm - a.upper_mm) / du * (b.pitch_deg - a.pitch_deg);
  };
  for (size_t i = 0; i + 1 < rows.size(); ++i) {
    const double lo = std::min(rows[i].upper_mm, rows[i + 1].upper_mm), hi = std::max(rows[i].upper_mm, rows[i + 1].upper_mm);
    if (upper_mm >= lo && upper_mm <= hi) return solve(i);
  }
  const bool rising = rows.back().upper_mm > rows.front().upper_mm;
  const bool above = upper_mm > std::max(rows.back().upper_mm, rows.front().upper_mm);
  return solve(above == rising ? rows.size() - 2 : 0);
}

namespace {

// Poses `engine` with `eye` at (0, pitch) and closure `blink`, the other eye at rest.
void pose_one_eye(const EyelidEngine& engine, Side eye, double pitch, double blink, Mesh& out) {
  LidState s;
  s.gaze[eye] = EyeAngles{0, pitch};
  s.blink[static_cast<int>(eye)] = blink;
  out.positions = engine.head().mesh.positions;
  if (out.normals.size() == out.positions.size()) out.normals = engine.head().mesh.normals;
  engine.pose(s, out);
}

struct GazeSample {
  double rms = 0;
  VertexError error;
  std::vector<double> distances;
  MarginDisplacement lids;
  Calibration calibration;
};

}  // namespace

Result<ScanFit> fit_scan_gaze(const Head& head, LidMethod method, Side eye, const Mesh& scan,
                              const std::vector<uint32_t>& region, const ScanFitOptions& o) {
  if (!lid_method_traits(method).moves_lids())
    return Error{std::string("fit_scan_gaze: ") + lid_method_name(method) + " moves no lids; use scan_baseline"};
  if (scan.positions.size() != head.mesh.positions.size())
    return Error{"fit_scan_gaze: the scan has " + std::to_string(scan.positions.size()) + " vertices, the head " +
                 std::to_string(head.mesh.positions.size())};
  if (!(o.gaze_min_deg < o.gaze_max_deg) || !(o.grid_step_deg > 0))
    return Error{"fit_scan_gaze: expected gaze_min_deg < gaze_max_deg and grid_step_deg > 0"};
  const EyeRig& rig = head.rig[eye];
  ScanFit fit;
  fit.method = method;
  fit.eye = eye;
  fit.scan = margin_displacement(head.mesh, scan, rig);
  Mesh work = head.mesh;

  auto sample = [&](double theta) -> Result<GazeSample> {
    CalibrationTargets t;
    std::ostringstream name;
    name << "scan fit at " << theta << " deg";
    t.name = name.str();
    std::vector<CalibrationRow> rows{{0, 0, 0}, {theta, fit.scan.upper_mm, fit.scan.lower_mm}};
    if (theta < 0) std::swap(rows[0], rows[1]);
    t.rows = rows;
    Result<Calibration> cal = calibrate(head, method, t);
    if (!cal) return cal.error();
    Result<EyelidEngine> engine = EyelidEngine::create(head, method, *cal);
    if (!engine) return engine.error();
    pose_one_eye(*engine, eye, theta, 0, work);
    GazeSample s;
    s.error = vertex_error(work, scan, region);
    s.distances = vertex_distances(work, scan, region);
    s.rms = s.error.rms_mm;
    s.lids = margin_displacement(head.mesh, work, rig);
    s.calibration = std::move(*cal);
    return s;
  };

  // Grid.
  std::vector<double> grid;
  for (double th = o.gaze_min_deg; th <= o.gaze_max_deg + 1e-9; th += o.grid_step_deg) grid.push_back(th);
  std::vector<GazeSample> samples;
  size_t best = 0;
  double lo_rms = 1e300, hi_rms = -1e300;
  for (size_t i = 0; i < grid.size(); ++i) {
    Result<GazeSample> s = sample(grid[i]);
    if (!s) return s.error();
    fit.rms_curve.push_back({grid[i], s->rms});
    lo_rms = std::min(lo_rms, s->rms);
    hi_rms = std::max(hi_rms, s->rms);
    samples.push_back(std::move(*s));
    if (samples[i].rms < samples[best].rms) best = i;
  }
  fit.rms_spread_mm = hi_rms - lo_rms;
  Result<double> ps = person_scaled_gaze(o.person, fit.scan.upper_mm);
  if (!ps) return ps.error();
  const double person_theta = std::clamp(*ps, o.gaze_min_deg, o.gaze_max_deg);
  fit.person_scaled_gaze_deg = person_theta;
  Result<GazeSample> at_person = sample(person_theta);
  if (!at_person) return at_person.error();
  fit.rms_curve.push_back({person_theta, at_person->rms});
  fit.rms_at_person_scaled_gaze_mm = at_person->rms;
  GazeSample chosen;
  double theta = 0;
  if (fit.rms_spread_mm < o.flat_rms_mm) {
    // Flat: the scan does not determine θ for this method; use the person's scaling.
    theta = person_theta;
    chosen = std::move(*at_person);
    fit.gaze_from_error = false;
  } else {
    // Golden-section search in the grid cells either side of the best grid point.
    double a = grid[best > 0 ? best - 1 : 0], b = grid[std::min(best + 1, grid.size() - 1)];
    const double g = 0.5 * (std::sqrt(5.0) - 1);
    double c = b - g * (b - a), d = a + g * (b - a);
    Result<GazeSample> sc = sample(c), sd = sample(d);
    if (!sc) return sc.error();
    if (!sd) return sd.error();
    fit.rms_curve.push_back({c, sc->rms});
    fit.rms_curve.push_back({d, sd->rms});
    while (b - a > o.tolerance_deg) {
      if (sc->rms < sd->rms) {
        b = d, d = c, sd = std::move(sc);
        c = b - g * (b - a);
        sc = sample(c);
        if (!sc) return sc.error();
        fit.rms_curve.push_back({c, sc->rms});
      } else {
        a = c, c = d, sc = std::move(sd);
        d = a + g * (b - a);
        sd = sample(d);
        if (!sd) return sd.error();
        fit.rms_curve.push_back({d, sd->rms});
      }
    }
    double least = std::min(sc->rms, sd->rms);
    for (const auto& c2 : fit.rms_curve) least = std::min(least, c2[1]);
    // The plateau: every evaluated θ within flat_rms_mm of the least RMS; take
    // the one nearest the person-scaled angle.
    theta = sc->rms <= sd->rms ? c : d;
    for (const auto& c2 : fit.rms_curve)
      if (c2[1] <= least + o.flat_rms_mm && std::abs(c2[0] - person_theta) < std::abs(theta - person_theta))
        theta = c2[0];
    Result<GazeSample> s = sample(theta);
    if (!s) return s.error();
    chosen = std::move(*s);
    fit.gaze_from_error = true;
  }
  std::sort(fit.rms_curve.begin(), fit.rms_curve.end());
  fit.gaze_deg = theta;
  fit.error = chosen.error;
  fit.distances_mm = std::move(chosen.distances);
  fit.method_lids = chosen.lids;
  fit.calibration = std::move(chosen.calibration);
  return fit;
}

ScanFit fit_scan_blink(const EyelidEngine& engine, Side eye, const Mesh& scan, const std::vector<uint32_t>& region) {
  const Head& head = engine.head();
  const EyeRig& rig = head.rig[eye];
  ScanFit fit;
  fit.method = engine.method();
  fit.eye = eye;
  fit.scan = margin_displacement(head.mesh, scan, rig);
  Mesh work = head.mesh;
  auto upper_at = [&](double w) {
    pose_one_eye(engine, eye, 0, w, work);
    return margin_displacement(head.mesh, work, rig).upper_mm;
  };
  // The upper margin falls monotonically with closure: bisect on w.
  double lo = 0, hi = 1;
  if (upper_at(1) >= fit.scan.upper_mm) {
    lo = hi = 1;  // the scan closes further than full closure reaches
  } else if (upper_at(0) <= fit.scan.upper_mm) {
    lo = hi = 0;
  } else {
    for (int it = 0; it < 40 && hi - lo > 1e-5; ++it) {
      const double m = 0.5 * (lo + hi);
      (upper_at(m) > fit.scan.upper_mm ? lo : hi) = m;
    }
  }
  fit.blink = 0.5 * (lo + hi);
  // Reference: the closure of least RMS error.
  auto rms_at = [&](double w) {
    pose_one_eye(engine, eye, 0, w, work);
    return vertex_error(work, scan, region).rms_mm;
  };
  {
    const double g = 0.5 * (std::sqrt(5.0) - 1);
    double a = 0, b = 1, c = b - g * (b - a), d = a + g * (b - a), fc = rms_at(c), fd = rms_at(d);
    while (b - a > 1e-3) {
      if (fc < fd) b = d, d = c, fd = fc, c = b - g * (b - a), fc = rms_at(c);
      else a = c, c = d, fc = fd, d = a + g * (b - a), fd = rms_at(d);
    }
    fit.blink_min_rms = fc < fd ? c : d;
    fit.rms_at_blink_min_rms_mm = std::min(fc, fd);
    const double f1 = rms_at(1.0);
    if (f1 < fit.rms_at_blink_min_rms_mm) fit.blink_min_rms = 1.0, fit.rms_at_blink_min_rms_mm = f1;
  }
  pose_one_eye(engine, eye, 0, fit.blink, work);
  fit.method_lids = margin_displacement(head.mesh, work, rig);
  fit.error = vertex_error(work, scan, region);
  fit.distances_mm = vertex_distances(work, scan, region);
  fit.gaze_from_error = false;
  return fit;
}

namespace {
// Golden-section search for the least of f on [a, b] (to `tol`), the ends
// included; every evaluation is appended to `curve`.
template <class F>
double least_on(F f, double a, double b, double tol, std::vector<std::array<double, 2>>& curve) {
  auto eval = [&](double x) {
    const double v = f(x);
    curve.push_back({x, v});
    return v;
  };
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  double c = b - g * (b - a), d = a + g * (b - a), fc = eval(c), fd = eval(d);
  while (b - a > tol) {
    if (fc < fd) b = d, d = c, fd = fc, c = b - g * (b - a), fc = eval(c);
    else a = c, c = d, fc = fd, d = a + g * (b - a), fd = eval(d);
  }
  double best = fc < fd ? c : d;
  double least = std::min(fc, fd);
  for (const auto& p : curve)
    if (p[1] < least) least = p[1], best = p[0];
  return best;
}

void finish_fit(ScanFit& fit, const Mesh& work, const Mesh& scan, const std::vector<uint32_t>& region, const Head& head,
                const EyeRig& rig) {
  fit.method_lids = margin_displacement(head.mesh, work, rig);
  fit.error = vertex_error(work, scan, region);
  fit.distances_mm = vertex_distances(work, scan, region);
  std::sort(fit.rms_curve.begin(), fit.rms_curve.end());
}
}  // namespace

ScanFit fit_scan_yaw(const EyelidEngine& engine, Side eye, const Mesh& scan, const std::vector<uint32_t>& region,
                     double yaw_min_deg, double yaw_max_deg) {
  const Head& head = engine.head();
  const EyeRig& rig = head.rig[eye];
  ScanFit fit;
  fit.method = engine.method();
  fit.eye = eye;
  fit.scan = margin_displacement(head.mesh, scan, rig);
  Mesh work = head.mesh;
  auto pose_at = [&](double yaw) {
    LidState s;
    s.gaze[eye] = EyeAngles{yaw, 0};
    work.positions = head.mesh.positions;
    if (work.normals.size() == work.positions.size()) work.normals = head.mesh.normals;
    engine.pose(s, work);
  };
  auto rms_at = [&](double yaw) {
    pose_at(yaw);
    return vertex_error(work, scan, region).rms_mm;
  };
  constexpr double kStep = 2.5, kTol = 0.05;
  size_t best = 0;
  std::vector<double> grid;
  double lo = 1e300, hi = -1e300;
  for (double y = yaw_min_deg; y <= yaw_max_deg + 1e-9; y += kStep) grid.push_back(y);
  for (size_t i = 0; i < grid.size(); ++i) {
    fit.rms_curve.push_back({grid[i], rms_at(grid[i])});
    lo = std::min(lo, fit.rms_curve.back()[1]);
    hi = std::max(hi, fit.rms_curve.back()[1]);
    if (fit.rms_curve[i][1] < fit.rms_curve[best][1]) best = i;
  }
  fit.rms_spread_mm = hi - lo;
  constexpr double kFlatMm = 0.002;
  double yaw = grid[best];
  fit.gaze_from_error = fit.rms_spread_mm >= kFlatMm;
  if (fit.gaze_from_error)
    yaw = least_on(rms_at, grid[best > 0 ? best - 1 : 0], grid[std::min(best + 1, grid.size() - 1)], kTol, fit.rms_curve);
  fit.gaze_deg = yaw;
  pose_at(yaw);
  finish_fit(fit, work, scan, region, head, rig);
  return fit;
}

ScanFit fit_scan_action_unit(const EyelidEngine& engine, Side eye, ActionUnit au, const Mesh& scan,
                             const std::vector<uint32_t>& region) {
  const Head& head = engine.head();
  const EyeRig& rig = head.rig[eye];
  ScanFit fit;
  fit.method = engine.method();
  fit.eye = eye;
  fit.scan = margin_displacement(head.mesh, scan, rig);
  Mesh work = head.mesh;
  auto pose_at = [&](double v) {
    LidState s;
    s.expression.at(au, eye) = v;
    work.positions = head.mesh.positions;
    if (work.normals.size() == work.positions.size()) work.normals = head.mesh.normals;
    engine.pose(s, work);
  };
  auto rms_at = [&](double v) {
    pose_at(v);
    return vertex_error(work, scan, region).rms_mm;
  };
  fit.rms_curve.push_back({0.0, rms_at(0.0)});
  fit.rms_curve.push_back({1.0, rms_at(1.0)});
  fit.intensity = least_on(rms_at, 0.0, 1.0, 1e-3, fit.rms_curve);
  pose_at(fit.intensity);
  finish_fit(fit, work, scan, region, head, rig);
  return fit;
}

ScanFit scan_baseline(const Head& head, Side eye, const Mesh& scan, const std::vector<uint32_t>& region) {
  ScanFit fit;
  fit.method = LidMethod::eyeball_only;
  fit.eye = eye;
  fit.scan = margin_displacement(head.mesh, scan, head.rig[eye]);
  fit.error = vertex_error(head.mesh, scan, region);
  fit.distances_mm = vertex_distances(head.mesh, scan, region);
  return fit;
}

}  // namespace palpebra
