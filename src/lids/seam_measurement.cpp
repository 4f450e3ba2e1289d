// How the lids meet: margin gap, overhang below the seam, standoff off the
// globe (seam_measurement.hpp).
#include "palpebra/lids/seam_measurement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace palpebra {

namespace {

// The heights (y) and elevations (φ) where a row of vertices crosses local x =
// xq: the lowest and the highest crossing. False when the row does not span xq.
struct Crossing {
  float y_min, y_max, phi_min, phi_max;
  float r_at_y_max;  // distance from the centre of the highest crossing
};
bool crossing(const std::vector<Vec3>& row, float xq, Crossing& c) {
  bool found = false;
  c = {std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
       std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(), 0.f};
  for (size_t i = 0; i + 1 < row.size(); ++i) {
    const Vec3 &a = row[i], &b = row[i + 1];
    const float da = a.x() - xq, db = b.x() - xq;
    if (!((da <= 0 && db >= 0) || (da >= 0 && db <= 0))) continue;
    const float t = da == db ? 0.f : da / (da - db);
    const Vec3 p = (1 - t) * a + t * b;
    const float phi = std::atan2(p.y(), p.z());
    if (p.y() > c.y_max) c.r_at_y_max = p.norm();
    c.y_min = std::min(c.y_min, p.y()), c.y_max = std::max(c.y_max, p.y());
    c.phi_min = std::min(c.phi_min, phi), c.phi_max = std::max(c.phi_max, phi);
    found = true;
  }
  return found;
}

std::vector<Vec3> local_row(const EyeFrame& F, const Mesh& m, const std::vector<uint32_t>& row) {
  std::vector<Vec3> out;
  out.reserve(row.size());
  for (uint32_t v : row) out.push_back(F.to_local(m.positions[v]));
  return out;
}

}  // namespace

Result<std::array<SeamProbe, 2>> make_seam_probes(const Head& head) {
  Result<std::array<LidRegions, 2>> regions = build_lid_regions(head);
  if (!regions) return regions.error();
  std::array<SeamProbe, 2> out;
  for (int e = 0; e < 2; ++e) {
    const LidRegions& R = (*regions)[size_t(e)];
    const EyeRig& rig = head.rig.eyes[size_t(e)];
    SeamProbe& P = out[size_t(e)];
    P.frame = R.frame;
    const float xm = R.frame.to_local(head.mesh.positions[rig.visible_margin(true).front()]).x();
    const float xl = R.frame.to_local(head.mesh.positions[rig.visible_margin(true).back()]).x();
    const EyeballSurface globe = eyeball_surface(rig.eyeball, rig.eyeball.primary_direction.normalized());
    for (size_t i = 0; i < R.vertices.size(); ++i) {
      const uint32_t v = R.vertices[i];
      const float u = (R.frame.to_local(head.mesh.positions[v]).x() - xm) / (xl - xm);
      if (!(u > 0 && u < 1) || !std::isfinite(R.distance_mm[i])) continue;
      const bool upper = R.upper[i] != 0;
      // In front of the eye's centre (elevation atan2(y, z) is continuous there).
      if (!(R.frame.to_local(head.mesh.positions[v]).z() > 0)) continue;
      if (upper && R.band[i] < 1) P.upper_skin.push_back(v);
      if (R.band[i] <= 0) {
        P.lid.push_back(v);
        // Skin the head puts inside the globe at rest stands off from the surface.
        P.lid_rest_clearance_mm.push_back(
            std::max(0.f, globe.signed_distance(head.mesh.positions[v] - rig.eyeball.centre)));
      }
    }
  }
  return out;
}

SeamMeasurement measure_seam(const SeamProbe& P, const Mesh& posed, const EyeRig& eye, const EyeAngles& applied) {
  SeamMeasurement m;
  const EyeFrame& F = P.frame;
  const std::vector<Vec3> up = local_row(F, posed, eye.visible_margin(true));
  const std::vector<Vec3> lo = local_row(F, posed, eye.visible_margin(false));
  const float xm = up.front().x(), xl = up.back().x();
  // Margin gap at the samples between the canthi.
  m.gap_min_mm = std::numeric_limits<double>::infinity();
  m.gap_max_mm = -std::numeric_limits<double>::infinity();
  for (int k = 0; k < kSeamSamples; ++k) {
    const float x = xm + (xl - xm) * float(k + 1) / float(kSeamSamples + 1);
    Crossing cu, cl;
    if (!crossing(up, x, cu) || !crossing(lo, x, cl)) continue;
    const double gap = double(cu.y_min) - double(cl.y_max);
    m.gap_min_mm = std::min(m.gap_min_mm, gap);
    m.gap_max_mm = std::max(m.gap_max_mm, gap);
    ++m.gap_samples;
  }
  if (m.gap_samples == 0) m.gap_min_mm = m.gap_max_mm = 0;
  // Overhang: upper-lid skin in front of the lower lid's edge (at least as far
  // from the centre) below that edge's elevation.
  for (uint32_t v : P.upper_skin) {
    const Vec3 l = F.to_local(posed.positions[v]);
    if ((l.x() - xm) * (l.x() - xl) >= 0) continue;  // beyond a canthus now
    Crossing cu, cl;
    if (!crossing(up, l.x(), cu) || !crossing(lo, l.x(), cl)) continue;
    if (l.norm() < cl.r_at_y_max) continue;  // behind the lower lid's visible edge: hidden
    const float seam = cl.phi_max;  // the lower lid's edge: where the seam is when closed
    const float phi = std::atan2(l.y(), l.z());
    if (phi < seam) m.overhang_mm = std::max(m.overhang_mm, double(l.norm() * (seam - phi)));
  }
  // Standoff: clearance over the turned globe beyond the rest clearance.
  const EyeballSurface globe = eyeball_surface(eye.eyeball, eye_gaze_direction(eye.eyeball, applied));
  for (size_t i = 0; i < P.lid.size(); ++i) {
    const float c = globe.signed_distance(posed.positions[P.lid[i]] - eye.eyeball.centre);
    m.standoff_mm = std::max(m.standoff_mm, double(c - P.lid_rest_clearance_mm[i]));
  }
  return m;
}

}  // namespace palpebra
