// The coarse head grid, the eye window cut out of it, and the zipper around it.
#include "skin_grid.hpp"

#include <algorithm>
#include <cmath>

#include "head_surface.hpp"
#include "mesh_stitching.hpp"
#include "palpebra/geometry/topology.hpp"

namespace palpebra::detail {

namespace {

const Vec3 kHeadCentre(0.f, -10.f, -70.f);

// Angles from 0 to pi whose spacing (degrees) follows `spacing`, stretched so the
// last lands on pi exactly.
std::vector<double> spaced_angles(double (*spacing)(double deg)) {
  std::vector<double> a{0.0};
  while (a.back() < 180.0) a.push_back(a.back() + spacing(a.back()));
  const double scale = 180.0 / a.back();
  for (double& x : a) x = deg_to_rad(x * scale);
  return a;
}

double smooth01(double e0, double e1, double x) {
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}
// Rows: fine from the forehead to below the chin.
double theta_spacing(double deg) {
  return 4.0 - 1.8 * smooth01(25, 45, deg) * (1 - smooth01(135, 155, deg));
}
// Columns: fine over the face and the ears (2.3°), coarse behind them (6°).
double phi_spacing(double deg) { return 2.3 + 3.7 * smooth01(88, 125, deg); }

Vec3 direction(double theta, double phi) {
  return Vec3(float(std::sin(theta) * std::sin(phi)), float(std::cos(theta)), float(std::sin(theta) * std::cos(phi)));
}

bool inside_polygon(const std::vector<Vec2>& poly, const Vec2& p) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      in = !in;
  }
  return in;
}

}  // namespace

HalfSkin make_half_skin(std::span<const Vec3> window_positions, std::span<const uint32_t> window,
                        size_t& grid_vertex_count) {
  const std::vector<double> theta = spaced_angles(theta_spacing);
  const std::vector<double> phi = spaced_angles(phi_spacing);
  const int nt = static_cast<int>(theta.size()) - 1;  // rows 0..nt (0, nt: poles)
  const int np = static_cast<int>(phi.size()) - 1;    // columns 0..np

  // Grid vertex positions; index (i, k) for 1 <= i < nt; poles apart.
  auto surface = [&](const Vec3& d) { return Vec3(kHeadCentre + outermost_skin_hit(kHeadCentre, d, 1.f, 260.f, 1.f) * d); };
  std::vector<Vec3> grid((nt - 1) * (np + 1));
  for (int i = 1; i < nt; ++i)
    for (int k = 0; k <= np; ++k) {
      Vec3 p = surface(direction(theta[i], phi[k]));
      if (k == 0 || k == np) p.x() = 0.f;
      grid[(i - 1) * (np + 1) + k] = p;
    }
  Vec3 top = surface(Vec3::UnitY()), bottom = surface(-Vec3::UnitY());
  top.x() = 0.f, top.z() = kHeadCentre.z();
  bottom.x() = 0.f, bottom.z() = kHeadCentre.z();

  // The window: grid vertices inside the loop (in (φ, θ) about the head centre)
  // or close to it are dropped, with every cell that touches them.
  std::vector<Vec2> poly;
  for (uint32_t v : window) {
    const Vec3 q = (window_positions[v] - kHeadCentre).normalized();
    poly.emplace_back(float(std::atan2(q.x(), q.z())), float(std::acos(std::clamp(q.y(), -1.f, 1.f))));
  }
  auto dropped_vertex = [&](int i, int k) {
    if (i <= 0 || i >= nt) return false;
    const Vec3& p = grid[(i - 1) * (np + 1) + k];
    if (inside_polygon(poly, Vec2(float(phi[k]), float(theta[i])))) return true;
    for (uint32_t v : window)
      if ((window_positions[v] - p).norm() < 3.2f) return true;
    return false;
  };
  std::vector<std::vector<char>> gone(nt, std::vector<char>(np, 0));
  for (int i = 0; i < nt; ++i)
    for (int k = 0; k < np; ++k)
      gone[i][k] = dropped_vertex(i, k) || dropped_vertex(i + 1, k) || dropped_vertex(i, k + 1) ||
                   dropped_vertex(i + 1, k + 1);
  // Keep the hole a simple disc: each row's removed cells contiguous, and
  // consecutive rows' runs overlapping (no pinch at a corner).
  for (bool changed = true; changed;) {
    changed = false;
    std::vector<int> lo(nt, np), hi(nt, -1);
    for (int i = 0; i < nt; ++i)
      for (int k = 0; k < np; ++k)
        if (gone[i][k]) lo[i] = std::min(lo[i], k), hi[i] = std::max(hi[i], k);
    for (int i = 0; i < nt; ++i)
      for (int k = lo[i]; k <= hi[i]; ++k)
        if (!gone[i][k]) gone[i][k] = 1, changed = true;
    for (int i = 0; i + 1 < nt; ++i) {
      if (hi[i] < 0 || hi[i + 1] < 0) continue;
      if (hi[i] < lo[i + 1]) {
        for (int k = hi[i]; k <= lo[i + 1]; ++k) gone[i][k] = gone[i + 1][k] = 1;
        changed = true;
      } else if (hi[i + 1] < lo[i]) {
        for (int k = hi[i + 1]; k <= lo[i]; ++k) gone[i][k] = gone[i + 1][k] = 1;
        changed = true;
      }
    }
  }

  // Emit the kept cells, then compact the vertices they use.
  const uint32_t kTop = static_cast<uint32_t>(grid.size()), kBottom = kTop + 1;
  auto vid = [&](int i, int k) -> uint32_t {
    if (i == 0) return kTop;
    if (i == nt) return kBottom;
    return static_cast<uint32_t>((i - 1) * (np + 1) + k);
  };
  std::vector<Triangle> tris;
  for (int i = 0; i < nt; ++i)
    for (int k = 0; k < np; ++k) {
      if (gone[i][k]) continue;
      const uint32_t v00 = vid(i, k), v01 = vid(i, k + 1), v10 = vid(i + 1, k), v11 = vid(i + 1, k + 1);
      // Rows go down and columns toward +X: (v00, v10, v11, v01) is
      // counter-clockwise seen from outside.
      if (i != nt - 1) tris.push_back({v00, v10, v11});
      if (i != 0) tris.push_back({v00, v11, v01});
    }
  std::vector<Vec3> all = grid;
  all.push_back(top);
  all.push_back(bottom);
  std::vector<int64_t> remap(all.size(), -1);
  HalfSkin half;
  for (Triangle& t : tris)
    for (uint32_t& v : t) {
      if (remap[v] < 0) {
        remap[v] = static_cast<int64_t>(half.positions.size());
        half.positions.push_back(all[v]);
      }
      v = static_cast<uint32_t>(remap[v]);
    }
  half.triangles = std::move(tris);
  grid_vertex_count = half.positions.size();

  // The window's edge: the boundary loop off the mid-sagittal plane.
  Mesh tmp;
  tmp.positions = half.positions;
  tmp.triangles = half.triangles;
  std::vector<uint32_t> edge;
  for (auto& loop : boundary_loops(tmp)) {
    bool on_midline = false;
    for (uint32_t v : loop) on_midline |= half.positions[v].x() == 0.f;
    if (!on_midline) edge = loop;
  }
  // The grid runs along the hole's edge clockwise (seen from outside); the band
  // needs it counter-clockwise. (No such loop means the window reached the
  // mid-sagittal plane; the hole is then left open, which the mesh tests catch.)
  std::reverse(edge.begin(), edge.end());

  const uint32_t base = static_cast<uint32_t>(half.positions.size());
  half.positions.insert(half.positions.end(), window_positions.begin(), window_positions.end());
  std::vector<uint32_t> inner(window.size());
  for (size_t i = 0; i < window.size(); ++i) inner[i] = base + window[i];
  if (!edge.empty()) zipper_loops(half.positions, edge, inner, half.triangles);
  return half;
}

}  // namespace palpebra::detail
