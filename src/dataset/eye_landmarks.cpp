// One eye's labels: landmarks, visibility, gaze (eye_landmarks.hpp).
#include "palpebra/dataset/eye_landmarks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "palpebra/eyes/eye_pose.hpp"

namespace palpebra::dataset {
namespace {

Vec3d d3(const Vec3& v) { return v.cast<double>(); }

Landmark make_landmark(const Vec3d& p, const PinholeCamera& cam) {
  Landmark l;
  l.head_mm = p;
  l.camera_mm = cam.to_camera(p);
  l.px = cam.project(p);
  l.visible = l.camera_mm.z() > 0 && cam.in_image(l.px);
  return l;
}

// The eye's vertices of one kind (nearer this eye's centre than the other's).
std::vector<uint32_t> kind_vertices(const Mesh& mesh, PartKind kind, const Vec3& centre, const Vec3& other) {
  std::vector<uint32_t> out;
  for (uint32_t v : mesh.vertices_of_kind(kind))
    if ((mesh.positions[v] - centre).norm() <= (mesh.positions[v] - other).norm()) out.push_back(v);
  return out;
}

// Where the ray from the centre at angle theta from the axis meets the surface,
// as (rho, along) about the axis: the surface radius along that direction.
double surface_rho(const Eyeball& eye, const Vec3& gaze_dir, const Vec3& axis, const Vec3& across, double theta) {
  const Vec3 dir = (float(std::cos(theta)) * axis + float(std::sin(theta)) * across).normalized();
  return eyeball_surface_radius(eye, gaze_dir, dir) * std::sin(theta);
}

}  // namespace

std::vector<Vec3d> resample_polyline(const std::vector<Vec3d>& pts, int count) {
  std::vector<Vec3d> out;
  if (pts.empty() || count < 1) return out;
  std::vector<double> cum(pts.size(), 0.0);
  for (size_t i = 1; i < pts.size(); ++i) cum[i] = cum[i - 1] + (pts[i] - pts[i - 1]).norm();
  const double total = cum.back();
  size_t seg = 0;
  for (int k = 0; k < count; ++k) {
    const double s = count == 1 ? 0 : total * k / (count - 1);
    while (seg + 2 < pts.size() && cum[seg + 1] < s) ++seg;
    if (pts.size() == 1 || total <= 0) { out.push_back(pts.front()); continue; }
    const double len = cum[seg + 1] - cum[seg];
    const double f = len > 0 ? std::clamp((s - cum[seg]) / len, 0.0, 1.0) : 0.0;
    out.push_back(pts[seg] + f * (pts[seg + 1] - pts[seg]));
  }
  return out;
}

double signed_distance_to_polygon(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  if (poly.size() < 3) return -std::numeric_limits<double>::infinity();
  bool inside = false;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d& a = poly[j];
    const Eigen::Vector2d& b = poly[i];
    if ((b.y() > p.y()) != (a.y() > p.y()) && p.x() < (a.x() - b.x()) * (p.y() - b.y()) / (a.y() - b.y()) + b.x())
      inside = !inside;
    const Eigen::Vector2d ab = a - b;
    const double l2 = ab.squaredNorm();
    const double t = l2 > 0 ? std::clamp((p - b).dot(ab) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (b + t * ab)).norm());
  }
  return inside ? best : -best;
}

EyeLabelContext make_eye_label_context(const Mesh& rest, const HeadRig& rig) {
  EyeLabelContext c;
  for (int e = 0; e < 2; ++e) {
    const Vec3& centre = rig.eyes[e].eyeball.centre;
    const Vec3& other = rig.eyes[1 - e].eyeball.centre;
    c.iris_vertices[e] = kind_vertices(rest, PartKind::iris, centre, other);
    const EyeRig& eye = rig.eyes[e];
    if (eye.visible_margin(true).empty()) continue;
    const Vec3 medial = rest.positions[eye.visible_margin(true).front()];
    for (uint32_t v : kind_vertices(rest, PartKind::canthal, centre, other))
      if ((rest.positions[v] - medial).norm() < 4.0f) c.caruncle_vertices[e].push_back(v);
  }
  return c;
}

EyeLabels label_eye(const Mesh& posed, const HeadRig& rig, const EyeLabelContext& context, Side side,
                    const EyeAngles& angles, double iris_radius_mm, double pupil_radius_mm,
                    const PinholeCamera& cam) {
  const int e = int(side);
  const EyeRig& eye = rig.eyes[size_t(e)];
  const Eyeball& ball = eye.eyeball;
  EyeLabels out;
  out.side = side;
  out.iris_radius_mm = iris_radius_mm;
  out.pupil_radius_mm = pupil_radius_mm;

  // The eye's turned frame (the renderer's: Renderer::set_eye_gaze).
  const Quat q = eye_rotation(ball, angles);
  const Vec3 gaze_dir = eye_gaze_direction(ball, angles).normalized();
  const Vec3 axis = (q * ball.optical_axis.normalized()).normalized();
  const Vec3 up_raw = (q * ball.up.normalized()).normalized();
  const Vec3 across_x = up_raw.cross(axis).normalized();  // the eye's own horizontal
  const Vec3 across_y = axis.cross(across_x).normalized();
  const Vec3d c = d3(ball.centre), ax = d3(axis), ux = d3(across_x), uy = d3(across_y);

  // Margins, 16 points each, and the fissure polygon from the whole rows.
  std::vector<Eigen::Vector2d> fissure;
  for (int lid = 0; lid < 2; ++lid) {
    const std::vector<uint32_t>& row = eye.visible_margin(lid == 0);
    std::vector<Vec3d> pts;
    pts.reserve(row.size());
    for (uint32_t v : row) pts.push_back(d3(posed.positions[v]));
    const std::vector<Vec3d> samples = resample_polyline(pts, kMarginPoints);
    auto& dst = lid == 0 ? out.upper : out.lower;
    for (int k = 0; k < kMarginPoints && k < int(samples.size()); ++k) dst[size_t(k)] = make_landmark(samples[size_t(k)], cam);
    if (lid == 0) {
      for (const Vec3d& p : pts) fissure.push_back(cam.project(p));
    } else {
      for (auto it = pts.rbegin(); it != pts.rend(); ++it) fissure.push_back(cam.project(*it));
    }
    if (lid == 0 && !pts.empty()) {
      out.medial_canthus = make_landmark(pts.front(), cam);
      out.lateral_canthus = make_landmark(pts.back(), cam);
    }
  }
  for (size_t i = 0, j = fissure.empty() ? 0 : fissure.size() - 1; i < fissure.size(); j = i++)
    out.fissure_area_px += 0.5 * (fissure[j].x() * fissure[i].y() - fissure[i].x() * fissure[j].y());
  out.fissure_area_px = std::abs(out.fissure_area_px);

  auto in_fissure = [&](const Eigen::Vector2d& px) { return signed_distance_to_polygon(fissure, px) >= 0.25; };
  auto faces = [&](const Vec3d& p, const Vec3d& normal) { return normal.dot(cam.position - p) > 0; };

  // The limbus: the circle of radius r where it meets the globe's surface
  // (bisection on the angle from the axis: rho grows with it on the front).
  const double r = iris_radius_mm;
  double lo = 0, hi = 0.5 * kPi;
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    (surface_rho(ball, gaze_dir, axis, across_x, mid) < r ? lo : hi) = mid;
  }
  const double theta = 0.5 * (lo + hi);
  const double limbus_along =
      eyeball_surface_radius(ball, gaze_dir, (float(std::cos(theta)) * axis + float(std::sin(theta)) * across_x).normalized()) *
      std::cos(theta);
  for (int k = 0; k < kContourPoints; ++k) {
    const double a = 2 * kPi * k / kContourPoints;
    const Vec3d radial = std::cos(a) * uy + std::sin(a) * ux;  // from the eye's up, toward its +x
    const Vec3d p = c + limbus_along * ax + r * radial;
    Landmark l = make_landmark(p, cam);
    l.visible = l.visible && faces(p, (p - c).normalized()) && in_fissure(l.px);
    out.iris[size_t(k)] = l;
  }

  // The pupil on the iris: the mean depth of the iris vertices near its edge
  // (the iris is a shallow cone), else just behind the limbus plane.
  double along_sum = 0;
  int along_n = 0;
  for (uint32_t v : context.iris_vertices[size_t(e)]) {
    const Vec3d rel = d3(posed.positions[v]) - c;
    const double along = rel.dot(ax);
    const double rho = (rel - along * ax).norm();
    if (along > 0 && std::abs(rho - pupil_radius_mm) < 0.6) along_sum += along, ++along_n;
  }
  const double pupil_along = along_n > 0 ? along_sum / along_n : limbus_along - 0.2;
  const Vec3d pc = c + pupil_along * ax;
  out.pupil_centre = make_landmark(pc, cam);
  out.pupil_centre.visible = out.pupil_centre.visible && faces(pc, ax) && in_fissure(out.pupil_centre.px);
  for (int k = 0; k < kContourPoints; ++k) {
    const double a = 2 * kPi * k / kContourPoints;
    const Vec3d p = pc + pupil_radius_mm * (std::cos(a) * uy + std::sin(a) * ux);
    Landmark l = make_landmark(p, cam);
    l.visible = l.visible && faces(p, ax) && in_fissure(l.px);
    out.pupil[size_t(k)] = l;
  }

  // Caruncle.
  const std::vector<uint32_t>& car = context.caruncle_vertices[size_t(e)];
  if (!car.empty()) {
    Vec3d sum = Vec3d::Zero();
    for (uint32_t v : car) sum += d3(posed.positions[v]);
    out.caruncle = make_landmark(sum / double(car.size()), cam);
    out.caruncle_from_mesh = true;
  } else {
    auto at_tenth = [&](bool upper) {
      std::vector<Vec3d> pts;
      for (uint32_t v : eye.visible_margin(upper)) pts.push_back(d3(posed.positions[v]));
      return pts.empty() ? c : resample_polyline(pts, 11)[1];
    };
    out.caruncle = make_landmark((out.medial_canthus.head_mm + at_tenth(true) + at_tenth(false)) / 3.0, cam);
  }

  // Centres and gaze.
  out.eyeball_centre = make_landmark(c, cam);
  const EyeballSurface surf = eyeball_surface(ball, gaze_dir);
  out.cornea_centre = make_landmark(c + double(surf.cornea_offset_mm) * ax, cam);
  GazeLabel& g = out.gaze;
  g.head = d3(gaze_dir).normalized();
  g.camera = (cam.R * g.head).normalized();
  g.yaw_head_deg = rad_to_deg(std::atan2(g.head.x(), g.head.z()));
  g.pitch_head_deg = rad_to_deg(std::asin(std::clamp(g.head.y(), -1.0, 1.0)));
  g.pitch_camera_deg = rad_to_deg(std::asin(std::clamp(-g.camera.y(), -1.0, 1.0)));
  g.yaw_camera_deg = rad_to_deg(std::atan2(-g.camera.x(), -g.camera.z()));
  return out;
}

}  // namespace palpebra::dataset
