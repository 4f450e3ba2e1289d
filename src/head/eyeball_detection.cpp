// Eyeball detection: near-whole spherical components, grouped into globes.
// See palpebra/head/eyeball_detection.hpp for the rules and their thresholds.
#include "palpebra/head/eyeball_detection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "palpebra/geometry/sphere_fit.hpp"
#include "palpebra/geometry/topology.hpp"

namespace palpebra {

namespace {

constexpr float kMinRadiusMm = 8.0f;
constexpr float kMaxRadiusMm = 18.0f;
constexpr float kShellRms = 0.05f;         // RMS residual / radius for a geometric shell
constexpr float kEyePartRms = 0.10f;       // the same, for components of eye part kinds
constexpr float kMaxMeanDirection = 0.5f;  // |mean unit direction| of a whole shell
constexpr float kMergeMm = 3.0f;           // nested shells' centres lie this close
constexpr float kNestedMarginMm = 2.0f;    // eye-part pieces lie within radius + this
constexpr size_t kMinVertices = 20;

bool is_eye_kind(PartKind k) {
  return k == PartKind::sclera || k == PartKind::iris || k == PartKind::cornea || k == PartKind::pupil;
}

struct Piece {
  std::vector<uint32_t> vertices;
  SphereFit fit;
  bool eye_kind = false;  // most of its triangles are in eye parts
  bool shell = false;
  int group = -1;
};

// A near-whole sphere: radius in range, RMS residual below kShellRms of it,
// and wrapping around its centre (short mean unit direction), or a front cap
// (a sphere cut at or behind its equator, front_cap_reach).
bool is_geometric_shell(const std::vector<Vec3>& points, const SphereFit& f) {
  if (!f.ok || !std::isfinite(f.radius) || f.radius < kMinRadiusMm || f.radius > kMaxRadiusMm) return false;
  if (!(f.rms_residual < kShellRms * f.radius)) return false;
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : points) {
    const Vec3 d = p - f.centre;
    const float len = d.norm();
    if (len > 0) mean += d / len;
  }
  mean /= static_cast<float>(points.size());
  return mean.norm() < kMaxMeanDirection || front_cap_reach(points, f.centre) >= kFrontCapReach;
}

// A piece in the front of a globe that is round about its own axis through the
// globe's centre, as an iris disc or cone, a pupil disc or a corneal cap are:
// every vertex between 0.3 and 1 radius + kNestedMarginMm from the centre and
// within kMaxCapAngle of the axis (the mean direction to the vertices, which
// must not wrap around the centre), and the outline round: in each of
// kCapSectors sectors of azimuth about the axis the largest angle from it is
// at least kCapRoundness of the largest in any sector. Tear films, occlusion
// shells and lashes follow the elongated lid opening and fail this.
constexpr int kCapSectors = 12;
constexpr float kMaxCapAngle = 0.785f;  // 45°
constexpr float kCapRoundness = 0.8f;
bool is_round_front_piece(const std::vector<Vec3>& points, const SphereFit& globe) {
  Vec3 axis = Vec3::Zero();
  for (const Vec3& p : points) {
    const Vec3 q = p - globe.centre;
    if (q.norm() > 0) axis += q.normalized();
  }
  if (points.size() < 4 || axis.norm() < kMaxMeanDirection * float(points.size())) return false;
  axis.normalize();
  Vec3 x = axis.cross(Vec3::UnitY());
  if (x.norm() < 1e-3f) x = axis.cross(Vec3::UnitX());
  x.normalize();
  const Vec3 y = axis.cross(x);
  std::array<float, kCapSectors> widest{};
  widest.fill(-1.f);
  for (const Vec3& p : points) {
    const Vec3 q = p - globe.centre;
    const float d = q.norm();
    if (d < 0.3f * globe.radius || d > globe.radius + kNestedMarginMm) return false;
    const float angle = std::acos(std::clamp(q.dot(axis) / d, -1.f, 1.f));
    if (angle > kMaxCapAngle) return false;
    if (angle < 0.01f) continue;  // on the axis: no azimuth
    const double phi = std::atan2(double(q.dot(y)), double(q.dot(x)));
    const int s = std::clamp(int((phi + kPi) / (2 * kPi) * kCapSectors), 0, kCapSectors - 1);
    widest[size_t(s)] = std::max(widest[size_t(s)], angle);
  }
  const auto [lo, hi] = std::minmax_element(widest.begin(), widest.end());
  return *lo > 0 && *lo >= kCapRoundness * *hi;
}

struct Group {
  std::vector<int> pieces;
  int primary = -1;  // the largest shell
  size_t vertex_count = 0;
};

// Eyeballs welded to the skin: a component that is not itself a shell but holds
// a whole near-spherical shell that is joined to the rest only through shared
// vertices or bridging triangles (an edge-connected piece, edge_connected_pieces),
// while the rest reaches far beyond the globe (farther than twice its radius
// from its centre: skin, not a nested eye part).
Result<void> check_not_welded(const Mesh& mesh, const Components& comps, const std::vector<Piece>& pieces) {
  const TrianglePieces tp = edge_connected_pieces(mesh);
  std::vector<std::vector<uint32_t>> tp_vertices(tp.count);
  std::vector<uint32_t> tp_component(tp.count, 0);
  for (size_t f = 0; f < mesh.triangle_count(); ++f) {
    const Triangle& t = mesh.triangles[f];
    tp_component[tp.piece[f]] = comps.component[t[0]];
    for (uint32_t v : t) tp_vertices[tp.piece[f]].push_back(v);
  }
  std::vector<int> pieces_in_component(comps.count, 0);
  for (uint32_t e = 0; e < tp.count; ++e) ++pieces_in_component[tp_component[e]];
  struct Welded {
    Vec3 centre;
    float radius;
    bool left;
  };
  std::vector<Welded> welded;
  std::vector<Vec3> points;
  for (uint32_t e = 0; e < tp.count; ++e) {
    const uint32_t c = tp_component[e];
    if (pieces_in_component[c] < 2 || pieces[c].shell) continue;
    std::vector<uint32_t>& vs = tp_vertices[e];
    std::sort(vs.begin(), vs.end());
    vs.erase(std::unique(vs.begin(), vs.end()), vs.end());
    if (vs.size() < kMinVertices || vs.size() >= pieces[c].vertices.size()) continue;
    points.clear();
    for (uint32_t v : vs) points.push_back(mesh.positions[v]);
    const SphereFit f = fit_sphere(points);
    if (!is_geometric_shell(points, f)) continue;
    Vec3 centroid = Vec3::Zero();
    bool reaches_far = false;
    for (uint32_t v : pieces[c].vertices) {
      centroid += mesh.positions[v];
      reaches_far = reaches_far || (mesh.positions[v] - f.centre).norm() > 2.f * f.radius;
    }
    if (!reaches_far) continue;
    centroid /= float(pieces[c].vertices.size());
    welded.push_back({f.centre, f.radius, f.centre.x() > centroid.x()});
  }
  if (welded.empty()) return {};
  std::sort(welded.begin(), welded.end(), [](const Welded& a, const Welded& b) { return a.left > b.left; });
  std::ostringstream m;
  m.setf(std::ios::fixed);
  m.precision(2);
  for (size_t i = 0; i < welded.size(); ++i) {
    const Welded& w = welded[i];
    m << (i ? "; " : "") << "the " << (w.left ? "left" : "right") << " eye is not separate from the skin: its globe (a "
      << "near-spherical shell, centre (" << w.centre.x() << ", " << w.centre.y() << ", " << w.centre.z()
      << ") mm, radius " << w.radius << " mm) shares vertices with it";
  }
  m << "; expected each eyeball to be a separate part";
  return Error{m.str()};
}

// One piece per connected component: its used vertices, whether most of its
// triangles are in eye parts, its sphere fit and whether it is a globe shell.
std::vector<Piece> component_pieces(const Mesh& mesh, const Components& comps) {
  std::vector<Piece> pieces(comps.count);
  std::vector<char> used(mesh.vertex_count(), 0);
  for (const Triangle& t : mesh.triangles)
    for (uint32_t v : t)
      if (v < used.size()) used[v] = 1;
  for (uint32_t v = 0; v < mesh.vertex_count(); ++v)
    if (used[v]) pieces[comps.component[v]].vertices.push_back(v);
  // Part kinds per component: count triangles in eye parts.
  std::vector<int> eye_tris(comps.count, 0), all_tris(comps.count, 0);
  for (size_t f = 0; f < mesh.triangle_count(); ++f) {
    const uint32_t v0 = mesh.triangles[f][0];
    if (v0 >= mesh.vertex_count()) continue;
    const uint32_t c = comps.component[v0];
    const uint16_t p = mesh.part_of(f);
    ++all_tris[c];
    if (p < mesh.parts.size() && is_eye_kind(mesh.parts[p].kind)) ++eye_tris[c];
  }
  std::vector<Vec3> points;
  for (uint32_t c = 0; c < comps.count; ++c) {
    Piece& piece = pieces[c];
    if (piece.vertices.size() < kMinVertices) continue;
    piece.eye_kind = all_tris[c] > 0 && 2 * eye_tris[c] > all_tris[c];
    points.clear();
    for (uint32_t v : piece.vertices) points.push_back(mesh.positions[v]);
    piece.fit = fit_sphere(points);
    const SphereFit& f = piece.fit;
    if (!f.ok || !std::isfinite(f.radius) || f.radius < kMinRadiusMm || f.radius > kMaxRadiusMm) continue;
    const bool by_kind = piece.eye_kind && f.rms_residual < kEyePartRms * f.radius;
    piece.shell = is_geometric_shell(points, f) || by_kind;
  }
  return pieces;
}

// Shells whose centres lie within kMergeMm, grouped (single linkage, in index
// order); each group's primary is its largest shell.
std::vector<Group> group_shells(std::vector<Piece>& pieces) {
  std::vector<Group> groups;
  for (int c = 0; c < static_cast<int>(pieces.size()); ++c) {
    if (!pieces[c].shell) continue;
    int target = -1;
    for (int g = 0; g < static_cast<int>(groups.size()) && target < 0; ++g)
      for (int other : groups[g].pieces)
        if ((pieces[other].fit.centre - pieces[c].fit.centre).norm() < kMergeMm) {
          target = g;
          break;
        }
    if (target < 0) {
      groups.emplace_back();
      target = static_cast<int>(groups.size() - 1);
    }
    groups[target].pieces.push_back(c);
    pieces[c].group = target;
  }
  for (Group& g : groups) {
    for (int c : g.pieces)
      if (g.primary < 0 || pieces[c].fit.radius > pieces[g.primary].fit.radius) g.primary = c;
  }
  return groups;
}

// Eye-part pieces nested in a globe (pupil discs, corneal caps) join it.
void join_nested_eye_parts(const Mesh& mesh, std::vector<Piece>& pieces, std::vector<Group>& groups) {
  for (int c = 0; c < static_cast<int>(pieces.size()); ++c) {
    Piece& piece = pieces[c];
    if (piece.shell || !piece.eye_kind || piece.vertices.empty()) continue;
    for (int g = 0; g < static_cast<int>(groups.size()); ++g) {
      const SphereFit& f = pieces[groups[g].primary].fit;
      const bool inside = std::all_of(piece.vertices.begin(), piece.vertices.end(), [&](uint32_t v) {
        return (mesh.positions[v] - f.centre).norm() < f.radius + kNestedMarginMm;
      });
      if (inside) {
        groups[g].pieces.push_back(c);
        piece.group = g;
        break;
      }
    }
  }
}

// Unnamed pieces round about an axis in the front of a globe (an iris disc,
// a pupil disc, a corneal cap) join it too.
void join_round_front_pieces(const Mesh& mesh, std::vector<Piece>& pieces, std::vector<Group>& groups) {
  std::vector<Vec3> points;
  for (int c = 0; c < static_cast<int>(pieces.size()); ++c) {
    Piece& piece = pieces[c];
    if (piece.shell || piece.group >= 0 || piece.vertices.size() < 4) continue;
    points.clear();
    for (uint32_t v : piece.vertices) points.push_back(mesh.positions[v]);
    for (int g = 0; g < static_cast<int>(groups.size()); ++g)
      if (is_round_front_piece(points, pieces[groups[g].primary].fit)) {
        groups[g].pieces.push_back(c);
        piece.group = g;
        break;
      }
  }
}

// The two groups with the most vertices (stable in group order), or why there
// are not two.
Result<std::array<int, 2>> two_largest_groups(std::vector<Group>& groups, const std::vector<Piece>& pieces) {
  for (Group& g : groups)
    for (int c : g.pieces) g.vertex_count += pieces[c].vertices.size();
  if (groups.empty()) return Error{"no eyeball found: expected two separate, near-spherical parts"};
  if (groups.size() == 1) return Error{"found one eye: expected two separate, near-spherical parts"};
  std::vector<int> order(groups.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return groups[a].vertex_count > groups[b].vertex_count; });
  return std::array<int, 2>{order[0], order[1]};
}

// The mean of the group's iris, cornea and pupil triangles' corners, or else of
// its pieces other than the primary shell; false when it has neither.
bool front_of_group(const Mesh& mesh, const Components& comps, const std::vector<Piece>& pieces, const Group& g,
                    int group, Vec3& front) {
  Vec3 sum = Vec3::Zero();
  size_t n = 0;
  for (size_t fi = 0; fi < mesh.triangle_count(); ++fi) {
    const uint16_t p = mesh.part_of(fi);
    const PartKind kind = p < mesh.parts.size() ? mesh.parts[p].kind : PartKind::other;
    if (kind != PartKind::iris && kind != PartKind::cornea && kind != PartKind::pupil) continue;
    const uint32_t v0 = mesh.triangles[fi][0];
    if (pieces[comps.component[v0]].group != group) continue;
    for (uint32_t v : mesh.triangles[fi]) sum += mesh.positions[v];
    n += 3;
  }
  if (n == 0)
    for (int c : g.pieces)
      if (c != g.primary)
        for (uint32_t v : pieces[c].vertices) {
          sum += mesh.positions[v];
          ++n;
        }
  if (n == 0) return false;
  front = sum / static_cast<float>(n);
  return true;
}

// The centre and radius of a shell that does not reach far behind its centre
// (a front cap cut less than kCapBackFitReach from the axis): a fit to its
// vertices more than kCapBandAngle from the line of sight, the band about the
// equator clear of the cornea's bulge, when that band is well spread (it
// reaches kFrontCapReach); else the whole shell's fit.
constexpr float kCapBackFitReach = 2.094f;  // 120°: the posterior fit needs this much arc behind the centre
constexpr float kCapBandAngle = 0.873f;     // 50°: beyond the limbus (29° for an 11.5 mm cornea on a 12 mm globe)
SphereFit cap_band_fit(const std::vector<Vec3>& shell, const SphereFit& whole, const Vec3& dir) {
  std::vector<Vec3> band;
  for (const Vec3& p : shell) {
    const Vec3 q = p - whole.centre;
    const float d = q.norm();
    if (d > 0 && std::acos(std::clamp(q.dot(dir) / d, -1.f, 1.f)) > kCapBandAngle) band.push_back(p);
  }
  if (band.size() < kMinVertices) return whole;
  const SphereFit f = fit_sphere(band);
  if (!f.ok || !(f.radius >= kMinRadiusMm && f.radius <= kMaxRadiusMm) || (f.centre - whole.centre).norm() > 0.25f * whole.radius)
    return whole;
  return f;
}

float max_angle_from(const std::vector<Vec3>& points, const Vec3& centre, const Vec3& dir) {
  float widest = 0;
  for (const Vec3& p : points) {
    const Vec3 q = p - centre;
    const float d = q.norm();
    if (d > 0) widest = std::max(widest, std::acos(std::clamp(q.dot(dir) / d, -1.f, 1.f)));
  }
  return widest;
}

// Centre of rotation: the centre of the posterior sclera, fitted to the
// largest shell's vertices behind the plane through the centre normal to the
// line of sight (twice, the second time about the first result), so that a
// corneal bulge or a front that is not spherical does not pull the centre
// forward (ICT-FaceKit: 1.2 mm behind the whole-shell fit). Updates the
// eye's centre, radius and line of sight `dir`. A front cap (a shell cut less
// than 120° from the axis) has too thin a band behind its centre for that fit:
// its sphere is fitted to the band about its equator beyond 50° from the line
// of sight instead (cap_band_fit).
void fit_posterior_centre(const Mesh& mesh, const Piece& primary, const Vec3& front, Eyeball& e, Vec3& dir) {
  const SphereFit& f = primary.fit;
  std::vector<Vec3> points;
  for (uint32_t v : primary.vertices) points.push_back(mesh.positions[v]);
  if (max_angle_from(points, e.centre, dir) < kCapBackFitReach) {
    const SphereFit band = cap_band_fit(points, f, dir);
    e.centre = band.centre;
    e.radius_mm = band.radius;
    const Vec3 d2 = front - band.centre;
    if (d2.norm() > 1e-3f * band.radius) dir = d2.normalized();
    return;
  }
  for (int pass = 0; pass < 2; ++pass) {
    points.clear();
    for (uint32_t v : primary.vertices)
      if ((mesh.positions[v] - e.centre).dot(dir) < 0) points.push_back(mesh.positions[v]);
    if (points.size() < kMinVertices) break;
    const SphereFit back = fit_sphere(points);
    if (!back.ok || !(back.radius >= kMinRadiusMm && back.radius <= kMaxRadiusMm) ||
        (back.centre - f.centre).norm() > 0.25f * f.radius)
      break;
    const Vec3 d2 = front - back.centre;
    if (d2.norm() <= 1e-3f * back.radius) break;
    e.centre = back.centre;
    e.radius_mm = back.radius;
    dir = d2.normalized();
  }
}

// The eyeball of group `group`: its vertices, its centre and radius (the
// posterior sclera's), its line of sight (toward the iris / cornea / pupil)
// and its up.
Eyeball globe_of(const Mesh& mesh, const Components& comps, const std::vector<Piece>& pieces,
                 const std::vector<Group>& groups, int group) {
  const Group& g = groups[size_t(group)];
  const SphereFit& f = pieces[g.primary].fit;
  Eyeball e;
  e.centre = f.centre;
  e.radius_mm = f.radius;
  for (int c : g.pieces) e.vertices.insert(e.vertices.end(), pieces[c].vertices.begin(), pieces[c].vertices.end());
  std::sort(e.vertices.begin(), e.vertices.end());
  Vec3 dir = Vec3::UnitZ();
  if (Vec3 front; front_of_group(mesh, comps, pieces, g, group, front)) {
    const Vec3 d = front - e.centre;
    if (d.norm() > 1e-3f * e.radius_mm) dir = d.normalized();
    fit_posterior_centre(mesh, pieces[g.primary], front, e, dir);
  }
  e.primary_direction = dir;
  Vec3 up = Vec3::UnitY() - Vec3::UnitY().dot(dir) * dir;
  if (up.norm() < 1e-4f) up = Vec3::UnitZ() - Vec3::UnitZ().dot(dir) * dir;
  e.up = up.normalized();
  return e;
}

}  // namespace

float front_cap_reach(const std::vector<Vec3>& points, const Vec3& centre) {
  constexpr int kSectors = 12;
  Vec3 axis = Vec3::Zero();
  for (const Vec3& p : points) {
    const Vec3 q = p - centre;
    if (q.norm() > 0) axis += q.normalized();
  }
  if (points.size() < 4 || axis.norm() <= 1e-6f * float(points.size())) return 0;
  axis.normalize();
  Vec3 x = axis.cross(Vec3::UnitY());
  if (x.norm() < 1e-3f) x = axis.cross(Vec3::UnitX());
  x.normalize();
  const Vec3 y = axis.cross(x);
  std::array<float, kSectors> widest{};
  for (const Vec3& p : points) {
    const Vec3 q = p - centre;
    const float d = q.norm();
    if (d <= 0) continue;
    const float angle = std::acos(std::clamp(q.dot(axis) / d, -1.f, 1.f));
    if (angle < 0.01f) continue;  // on the axis: no azimuth
    const double phi = std::atan2(double(q.dot(y)), double(q.dot(x)));
    const int s = std::clamp(int((phi + kPi) / (2 * kPi) * kSectors), 0, kSectors - 1);
    widest[size_t(s)] = std::max(widest[size_t(s)], angle);
  }
  return *std::min_element(widest.begin(), widest.end());
}

Result<std::array<Eyeball, 2>> detect_eyeballs(const Mesh& mesh) {
  if (const Result<void> ok = validate_mesh(mesh); !ok)
    return Error{"cannot detect eyeballs: invalid mesh: " + ok.error().message + ", expected a valid mesh"};
  const Components comps = connected_components(mesh);
  std::vector<Piece> pieces = component_pieces(mesh, comps);
  if (Result<void> w = check_not_welded(mesh, comps, pieces); !w) return w.error();
  std::vector<Group> groups = group_shells(pieces);
  join_nested_eye_parts(mesh, pieces, groups);
  join_round_front_pieces(mesh, pieces, groups);
  const Result<std::array<int, 2>> largest = two_largest_groups(groups, pieces);
  if (!largest) return largest.error();
  std::array<Eyeball, 2> eyes;
  for (int k = 0; k < 2; ++k) eyes[size_t(k)] = globe_of(mesh, comps, pieces, groups, (*largest)[size_t(k)]);
  if (eyes[0].centre.x() < eyes[1].centre.x()) std::swap(eyes[0], eyes[1]);
  eyes[0].side = Side::left;
  eyes[1].side = Side::right;
  return eyes;
}

}  // namespace palpebra
