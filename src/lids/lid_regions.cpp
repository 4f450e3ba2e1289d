// Lid regions and falloff bands from the rig's margins, by geodesic distance
// along the skin (fast marching on the skin's triangles, then smoothed across
// its cut locus).
#include "palpebra/lids/lid_regions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <span>
#include <sstream>

#include "palpebra/geometry/geodesic_distance.hpp"
#include "palpebra/geometry/topology.hpp"

namespace palpebra {

EyeFrame eye_frame_of(const Eyeball& eye) {
  EyeFrame f;
  f.origin = eye.centre;
  f.z = eye.primary_direction.normalized();
  f.x = eye.up.cross(f.z).normalized();
  f.y = f.z.cross(f.x);
  return f;
}

float canthal_taper(float u) {
  constexpr float w = 0.25f;  // fraction of the fissure over which the lid fades to the canthus
  auto ss = [](float t) {
    t = std::clamp(t, 0.f, 1.f);
    return t * t * (3 - 2 * t);
  };
  return ss(u / w) * ss((1 - u) / w);
}

float band_falloff(float s) {
  if (s <= 0) return 1;
  if (s >= 1) return 0;
  return 1 - s * s * (3 - 2 * s);
}

namespace {

bool is_skin_kind(PartKind k) {
  return k == PartKind::skin || k == PartKind::lid_margin || k == PartKind::canthal || k == PartKind::other;
}

// Margin vertices sorted by canthal coordinate, for MarginLerp lookups.
struct MarginCurve {
  std::vector<uint32_t> v;
  std::vector<float> u;
  MarginLerp at(float uq) const {
    if (v.size() == 1 || uq <= u.front()) return {v.front(), v.front(), 0};
    if (uq >= u.back()) return {v.back(), v.back(), 0};
    const size_t i = size_t(std::upper_bound(u.begin(), u.end(), uq) - u.begin()) - 1;
    const float du = u[i + 1] - u[i];
    return {v[i], v[i + 1], du > 0 ? (uq - u[i]) / du : 0.f};
  }
};

// Smooths a distance field where geodesics from different parts of a margin
// meet (its cut locus, e.g. above the ends of the lid fold): the distance is
// continuous there but its gradient is not, and a falloff of it would crease
// the skin along that line. A few Jacobi steps of one-ring averaging (half the
// old value, half the neighbours' mean), with the sources held at 0 and
// unreached vertices left out, round the kink over a few edge lengths and
// leave a linear field where the mesh is regular. (With the fast-marching
// distances and the eased arc arm, this cut the folding edges of the SkinFolds
// test from 124 to 39 per pose in a full blink.)
void smooth_distance(const VertexAdjacency& adj, std::span<const uint32_t> sources, std::vector<float>& d) {
  constexpr int kSteps = 12;
  std::vector<uint8_t> fixed(d.size(), 0);
  for (uint32_t s : sources)
    if (s < d.size()) fixed[s] = 1;
  std::vector<uint32_t> active;
  for (uint32_t v = 0; v < d.size(); ++v)
    if (std::isfinite(d[v]) && !fixed[v]) active.push_back(v);
  std::vector<float> next(active.size());
  for (int step = 0; step < kSteps; ++step) {
    for (size_t i = 0; i < active.size(); ++i) {
      const uint32_t v = active[i];
      double sum = 0;
      int n = 0;
      for (uint32_t w : adj.of(v))
        if (std::isfinite(d[w])) sum += d[w], ++n;
      next[i] = n ? float(0.5 * d[v] + 0.5 * sum / n) : d[v];
    }
    for (size_t i = 0; i < active.size(); ++i) d[active[i]] = next[i];
  }
}

}  // namespace

Result<std::array<LidRegions, 2>> build_lid_regions(const Head& head, const LidRegionOptions& opt) {
  const Mesh& mesh = head.mesh;
  const size_t nv = mesh.positions.size();
  // Skin-capable vertices: not an eyeball's, not lashes', used by skin-like triangles.
  std::vector<uint8_t> eyeball(nv, 0), attached(nv, 0);
  for (const EyeRig& e : head.rig.eyes) {
    for (uint32_t v : e.eyeball.vertices)
      if (v < nv) eyeball[v] = 1;
    for (const auto& a : e.attached)
      if (a[0] < nv) attached[a[0]] = 1;
  }
  Mesh skin;
  skin.positions = mesh.positions;
  std::vector<uint8_t> is_skin(nv, 0);
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const uint16_t p = mesh.part_of(f);
    const PartKind k = p < mesh.parts.size() ? mesh.parts[p].kind : PartKind::skin;
    const Triangle& t = mesh.triangles[f];
    if (!is_skin_kind(k) || eyeball[t[0]] || eyeball[t[1]] || eyeball[t[2]] || attached[t[0]] || attached[t[1]] ||
        attached[t[2]])
      continue;
    skin.triangles.push_back(t);
    for (uint32_t v : t) is_skin[v] = 1;
  }
  const VertexAdjacency adj = vertex_adjacency(skin);

  std::array<std::vector<float>, 2> du, dl, eu, el;
  std::array<MarginCurve, 2> up_curve, lo_curve, up_edge, lo_edge;
  std::array<std::array<float, 2>, 2> edge_x{};  // the visible canthi's x (eye frame), per eye
  std::array<LidRegions, 2> out;
  for (int e = 0; e < 2; ++e) {
    const EyeRig& rig = head.rig.eyes[e];
    const char* side = side_name(Side(e));
    auto fail = [&](const std::string& what) { return Error{std::string("rig, ") + side + " eye: " + what}; };
    if (rig.upper_margin.size() < 3 || rig.lower_margin.size() < 3)
      return fail("upper_margin and lower_margin need at least 3 vertices each");
    for (const auto* m : {&rig.upper_margin, &rig.lower_margin})
      for (uint32_t v : *m)
        if (v >= nv) return fail("margin vertex " + std::to_string(v) + " is out of range");
    if (rig.upper_margin.front() != rig.lower_margin.front() || rig.upper_margin.back() != rig.lower_margin.back())
      return fail("upper and lower margins must start at the same medial canthus and end at the same lateral canthus");
    for (const auto* m : {&rig.upper_margin, &rig.lower_margin})
      for (uint32_t v : *m)
        if (!is_skin[v]) return fail("margin vertex " + std::to_string(v) + " is not on a skin triangle");
    LidRegions& R = out[e];
    R.frame = eye_frame_of(rig.eyeball);
    const Vec3 med = R.frame.to_local(mesh.positions[rig.medial_canthus()]);
    const Vec3 lat = R.frame.to_local(mesh.positions[rig.lateral_canthus()]);
    if (std::abs(lat.x() - med.x()) < 1.0f) return fail("the canthi are less than 1 mm apart along the eye's horizontal axis");
    R.medial_sign = med.x() < lat.x() ? -1.f : 1.f;
    du[e] = geodesic_distance(skin, rig.upper_margin, opt.reach_mm);
    dl[e] = geodesic_distance(skin, rig.lower_margin, opt.reach_mm);
    smooth_distance(adj, rig.upper_margin, du[e]);
    smooth_distance(adj, rig.lower_margin, dl[e]);
    auto ucoord = [&, mx = med.x(), lx = lat.x()](const Vec3& p) {
      return std::clamp((R.frame.to_local(p).x() - mx) / (lx - mx), 0.f, 1.f);
    };
    // The visible edge's rows are looked up by their own canthal coordinate
    // (between the visible canthi, which may lie beyond the boundary loop's).
    const float emx = R.frame.to_local(mesh.positions[rig.visible_margin(true).front()]).x();
    const float elx = R.frame.to_local(mesh.positions[rig.visible_margin(true).back()]).x();
    if (rig.has_visible_margin() && std::abs(elx - emx) < 1.0f)
      return fail("the visible edge's canthi are less than 1 mm apart along the eye's horizontal axis");
    edge_x[e] = {emx, elx};
    auto ecoord = [&, emx, elx](const Vec3& p) {
      return std::clamp((R.frame.to_local(p).x() - emx) / (elx - emx), 0.f, 1.f);
    };
    if (rig.has_visible_margin()) {
      for (const auto* m : {&rig.visible_upper, &rig.visible_lower})
        for (uint32_t v : *m)
          if (v >= nv || !is_skin[v]) return fail("visible edge vertex " + std::to_string(v) + " is not on a skin triangle");
      eu[e] = geodesic_distance(skin, rig.visible_upper, opt.reach_mm);
      el[e] = geodesic_distance(skin, rig.visible_lower, opt.reach_mm);
      smooth_distance(adj, rig.visible_upper, eu[e]);
      smooth_distance(adj, rig.visible_lower, el[e]);
    }
    for (int which = 0; which < 4; ++which) {
      const auto& m = which == 0 ? rig.upper_margin : which == 1 ? rig.lower_margin : rig.visible_margin(which == 2);
      MarginCurve& c = which == 0 ? up_curve[e] : which == 1 ? lo_curve[e] : which == 2 ? up_edge[e] : lo_edge[e];
      std::vector<size_t> order(m.size());
      std::iota(order.begin(), order.end(), size_t(0));
      std::vector<float> uu(m.size());
      for (size_t i = 0; i < m.size(); ++i) uu[i] = which < 2 ? ucoord(mesh.positions[m[i]]) : ecoord(mesh.positions[m[i]]);
      std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return uu[a] < uu[b]; });
      for (size_t i : order) {
        c.v.push_back(m[i]);
        c.u.push_back(uu[i]);
      }
    }
    // Region height: the crease row when the rig has one, else the default.
    R.upper_region_mm = opt.upper_region_mm;
    if (!rig.upper_crease.empty()) {
      std::vector<float> dc;
      for (uint32_t v : rig.upper_crease)
        if (v < nv && std::isfinite(du[e][v])) dc.push_back(du[e][v]);
      if (!dc.empty()) {
        std::nth_element(dc.begin(), dc.begin() + dc.size() / 2, dc.end());
        R.upper_region_mm = std::clamp(dc[dc.size() / 2], 3.f, 14.f);
      }
    }
    R.lower_region_mm = opt.lower_region_mm;
    R.upper_band_mm = opt.upper_band_mm;
    R.lower_band_mm = opt.lower_band_mm;
  }

  const float inf = std::numeric_limits<float>::infinity();
  for (uint32_t v = 0; v < nv; ++v) {
    if (!is_skin[v]) continue;
    const float d0 = std::min(du[0][v], dl[0][v]), d1 = std::min(du[1][v], dl[1][v]);
    int owner = -1;
    if (std::isfinite(d0) || std::isfinite(d1)) owner = d0 <= d1 ? 0 : 1;
    if (owner < 0) {
      // Unreachable along the skin: keep it only if it could touch a globe.
      for (int e = 0; e < 2; ++e) {
        const Eyeball& eb = head.rig.eyes[e].eyeball;
        const Vec3 q = mesh.positions[v] - eb.centre;
        const float r = q.norm();
        if (r > 0 && r - eyeball_surface_radius(eb, eb.primary_direction.normalized(), q / r) < opt.contact_reach_mm) owner = e;
      }
      if (owner < 0) continue;
    }
    const Eyeball& eb = head.rig.eyes[owner].eyeball;
    const Vec3 q = mesh.positions[v] - eb.centre;
    const float r = q.norm();
    const float clearance = r > 0 ? r - eyeball_surface_radius(eb, eb.primary_direction.normalized(), q / r) : -eb.radius_mm;
    const float dmin = std::min(du[owner][v], dl[owner][v]);
    if (!(dmin <= opt.reach_mm) && !(clearance < opt.contact_reach_mm)) continue;
    LidRegions& R = out[owner];
    const bool up = du[owner][v] <= dl[owner][v];
    const float d = up ? du[owner][v] : dl[owner][v];
    const float H = up ? R.upper_region_mm : R.lower_region_mm;
    const float B = up ? R.upper_band_mm : R.lower_band_mm;
    R.vertices.push_back(v);
    R.upper.push_back(up ? 1 : 0);
    R.distance_mm.push_back(std::isfinite(d) ? d : inf);
    {
      const float a = du[owner][v], b = dl[owner][v];
      float share = up ? 1.f : 0.f;
      if (std::isfinite(a) && std::isfinite(b) && a + b > 0) {
        const float t = std::clamp((b / (a + b) - 0.25f) / 0.5f, 0.f, 1.f);
        share = t * t * (3 - 2 * t);
      }
      R.upper_share.push_back(share);
    }
    R.band.push_back(std::isfinite(d) ? (d - H) / B : 2.f);
    const EyeRig& rig = head.rig.eyes[owner];
    const Vec3 med = R.frame.to_local(mesh.positions[rig.medial_canthus()]);
    const Vec3 lat = R.frame.to_local(mesh.positions[rig.lateral_canthus()]);
    const float u = std::clamp((R.frame.to_local(mesh.positions[v]).x() - med.x()) / (lat.x() - med.x()), 0.f, 1.f);
    R.canthal.push_back(u);
    R.rest_clearance_mm.push_back(clearance);
    R.on_upper.push_back(up_curve[owner].at(u));
    R.on_lower.push_back(lo_curve[owner].at(u));
    R.edge_distance_mm.push_back(eu[owner].empty() ? R.distance_mm.back()
                                                   : (up ? eu[owner][v] : el[owner][v]));
    const float ue = std::clamp((R.frame.to_local(mesh.positions[v]).x() - edge_x[owner][0]) /
                                    (edge_x[owner][1] - edge_x[owner][0]),
                                0.f, 1.f);
    R.edge_upper.push_back(up_edge[owner].at(ue));
    R.edge_lower.push_back(lo_edge[owner].at(ue));
    if (eu[owner].empty()) {
      R.edge_share.push_back(R.upper_share.back());
    } else {
      const float a = eu[owner][v], b = el[owner][v];
      float share = a <= b ? 1.f : 0.f;
      if (std::isfinite(a) && std::isfinite(b) && a + b > 0) {
        const float t = std::clamp((b / (a + b) - 0.25f) / 0.5f, 0.f, 1.f);
        share = t * t * (3 - 2 * t);
      }
      R.edge_share.push_back(share);
    }
  }
  for (int e = 0; e < 2; ++e)
    if (out[e].vertices.empty())
      return Error{std::string("rig, ") + side_name(Side(e)) + " eye: no skin vertices around the lid margins"};
  return out;
}

}  // namespace palpebra
