// Lid opening detection: the skin boundary loop around each eye, split at the canthi.
#include "palpebra/auto_rig/lid_opening_detection.hpp"

#include <algorithm>
#include <array>
#include <vector>
#include <cmath>
#include <limits>
#include <sstream>

#include "palpebra/geometry/topology.hpp"

namespace palpebra {

namespace {

std::vector<uint16_t> skin_parts(const Mesh& mesh) {
  std::vector<uint16_t> parts;
  for (size_t p = 0; p < mesh.parts.size(); ++p)
    if (mesh.parts[p].kind == PartKind::skin) parts.push_back(static_cast<uint16_t>(p));
  return parts;
}

// Sub-meshes of skin triangles (same vertex indices) in which to look for the
// lid opening: all skin parts together, then each skin part alone (a scan may
// close the opening with a socket mesh that belongs to another skin material,
// as the ICT-FaceKit head's M_BackHead does).
std::vector<Mesh> skin_candidates(const Mesh& mesh, const Eyeball& a, const Eyeball& b) {
  const std::vector<uint16_t> parts = skin_parts(mesh);
  std::vector<char> eyeball(mesh.positions.size(), 0);
  for (uint32_t v : a.vertices) eyeball[v] = 1;
  for (uint32_t v : b.vertices) eyeball[v] = 1;
  auto make = [&](auto&& keep) {
    Mesh skin;
    skin.positions = mesh.positions;
    for (size_t f = 0; f < mesh.triangles.size(); ++f)
      if (keep(f)) skin.triangles.push_back(mesh.triangles[f]);
    return skin;
  };
  std::vector<Mesh> out;
  if (parts.empty()) {
    out.push_back(make([&](size_t f) {
      const Triangle& t = mesh.triangles[f];
      return !(eyeball[t[0]] || eyeball[t[1]] || eyeball[t[2]]);
    }));
    return out;
  }
  out.push_back(make([&](size_t f) { return std::find(parts.begin(), parts.end(), mesh.part_of(f)) != parts.end(); }));
  if (parts.size() > 1)
    for (uint16_t p : parts) out.push_back(make([&](size_t f) { return mesh.part_of(f) == p; }));
  return out;
}

constexpr float kOffGlobeMm = 0.3f;  // a ring this much farther from the globe than the boundary has left it

float median(std::vector<float> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
  return v[v.size() / 2];
}

// Heads whose lids carry an inner (conjunctival) surface lying on the globe end
// their skin under the lids, at the fornix, so the boundary loop is not the lid
// margin. The margin is then the last ring, walking outward from the boundary,
// that still rests on the globe: the posterior margin, where the surface turns
// away from the globe to form the margin face. Ring k is the outer boundary of
// the triangles within k edges of the boundary loop. A scan whose boundary is
// the margin itself (ICT-FaceKit) stops at ring 0.
// The rings outward from a boundary loop, in order (ring k, k >= 1, is the
// outer boundary of the triangles within k edges of the loop), up to kMaxRings
// or until a ring breaks up (fewer than half the loop's vertices).
std::vector<std::vector<uint32_t>> outward_rings(const Mesh& skin, const std::vector<uint32_t>& loop, int max_rings) {
  // Graph distance (in edges) from the boundary loop.
  const VertexAdjacency adj = vertex_adjacency(skin);
  std::vector<int> layer(skin.positions.size(), -1);
  std::vector<uint32_t> frontier = loop;
  for (uint32_t v : loop) layer[v] = 0;
  for (int k = 1; k <= max_rings && !frontier.empty(); ++k) {
    std::vector<uint32_t> next;
    for (uint32_t v : frontier)
      for (uint32_t w : adj.of(v))
        if (layer[w] < 0) {
          layer[w] = k;
          next.push_back(w);
        }
    frontier = std::move(next);
  }
  std::vector<std::vector<uint32_t>> rings;
  for (int k = 1; k <= max_rings; ++k) {
    Mesh region;
    region.positions = skin.positions;
    for (const Triangle& t : skin.triangles)
      if (layer[t[0]] >= 0 && layer[t[0]] <= k && layer[t[1]] >= 0 && layer[t[1]] <= k && layer[t[2]] >= 0 &&
          layer[t[2]] <= k)
        region.triangles.push_back(t);
    std::vector<uint32_t> ring;
    for (const auto& l : boundary_loops(region)) {
      size_t at_k = 0;
      for (uint32_t v : l) at_k += layer[v] == k ? 1 : 0;
      if (at_k * 5 >= l.size() * 4) {  // the outer boundary: (nearly) all of ring k
        ring = l;
        break;
      }
    }
    if (ring.size() < loop.size() / 2) break;
    rings.push_back(std::move(ring));
  }
  return rings;
}

std::vector<uint32_t> posterior_margin_ring(const Mesh& skin, const std::vector<uint32_t>& loop, const Eyeball& eye,
                                            const Vec3& fwd) {
  constexpr int kMaxRings = 48;
  auto clearance = [&](uint32_t v) { return eyeball_signed_distance(eye, fwd, skin.positions[v]); };
  std::vector<float> c0;
  for (uint32_t v : loop) c0.push_back(clearance(v));
  const float base = median(c0);
  std::vector<uint32_t> best = loop;
  for (std::vector<uint32_t>& ring : outward_rings(skin, loop, kMaxRings)) {
    std::vector<float> c;
    for (uint32_t v : ring) c.push_back(clearance(v));
    if (median(c) > base + kOffGlobeMm) break;
    best = std::move(ring);
  }
  return best;
}

// The visible lid edge, searched over the margin loop and the rings outward
// from it (at most kMaxVisibleRings: a few millimetres of skin). With lashes
// near the eye (parts of kind lashes), it is the lash line: the ring whose
// vertices lie nearest the lashes (median over the ring of the distance to the
// nearest lash vertex). Without lashes, it is where the rim turns to face
// forward: the ring whose outline, seen along the line of sight, encloses the
// least area (the opening's silhouette). Returns the index: 0 is the margin
// loop itself.
constexpr int kMaxVisibleRings = 8;
size_t visible_edge_ring(const Mesh& mesh, const std::vector<std::vector<uint32_t>>& rings, const Eyeball& eye,
                         const Vec3& fwd, const Vec3& up) {
  const float reach = std::max(eye.radius_mm, eye.profile ? eye.profile->max_radius_mm() : 0.f) + 12.f;
  std::vector<char> lash(mesh.positions.size(), 0);
  for (size_t f = 0; f < mesh.triangles.size(); ++f) {
    const uint16_t p = mesh.part_of(f);
    if (p < mesh.parts.size() && mesh.parts[p].kind == PartKind::lashes)
      for (uint32_t v : mesh.triangles[f]) lash[v] = 1;
  }
  std::vector<Vec3> lashes;
  for (uint32_t v = 0; v < mesh.positions.size(); ++v)
    if (lash[v] && (mesh.positions[v] - eye.centre).norm() < reach) lashes.push_back(mesh.positions[v]);
  constexpr size_t kMinLashVertices = 8;
  std::vector<float> score(rings.size());
  for (size_t k = 0; k < rings.size(); ++k) {
    const std::vector<uint32_t>& ring = rings[k];
    if (lashes.size() >= kMinLashVertices) {
      std::vector<float> d;
      for (uint32_t v : ring) {
        float best = std::numeric_limits<float>::infinity();
        for (const Vec3& q : lashes) best = std::min(best, (mesh.positions[v] - q).squaredNorm());
        d.push_back(std::sqrt(best));
      }
      score[k] = median(d);
    } else {
      // The ring's outline projected on the plane across the line of sight
      // (shoelace, in the ring's own order).
      const Vec3 side = up.cross(fwd).normalized();
      double area = 0;
      for (size_t i = 0; i < ring.size(); ++i) {
        const Vec3 a = mesh.positions[ring[i]] - eye.centre, b = mesh.positions[ring[(i + 1) % ring.size()]] - eye.centre;
        area += double(a.dot(side)) * double(b.dot(up)) - double(b.dot(side)) * double(a.dot(up));
      }
      score[k] = float(std::abs(area) / 2);
    }
  }
  // The first ring of least score: an inner ring wins a tie.
  return size_t(std::min_element(score.begin(), score.end()) - score.begin());
}

// Splits a loop around the eye at its canthi (its extreme points along the
// eye's horizontal axis; medial toward the other eye) into the upper and the
// lower arc, each medial -> lateral.
std::array<std::vector<uint32_t>, 2> split_at_canthi(const Mesh& mesh, const std::vector<uint32_t>& loop, const Eyeball& eye,
                                                     const Vec3& medial_dir, const Vec3& up) {
  const size_t n = loop.size();
  size_t medial = 0, lateral = 0;
  for (size_t k = 0; k < n; ++k) {
    const float s = (mesh.positions[loop[k]] - eye.centre).dot(medial_dir);
    if (s > (mesh.positions[loop[medial]] - eye.centre).dot(medial_dir)) medial = k;
    if (s < (mesh.positions[loop[lateral]] - eye.centre).dot(medial_dir)) lateral = k;
  }
  // The two arcs from medial to lateral: forward along the loop and backward.
  std::vector<uint32_t> forward, backward;
  for (size_t k = medial;; k = (k + 1) % n) {
    forward.push_back(loop[k]);
    if (k == lateral) break;
  }
  for (size_t k = medial;; k = (k + n - 1) % n) {
    backward.push_back(loop[k]);
    if (k == lateral) break;
  }
  auto mean_up = [&](const std::vector<uint32_t>& arc) {
    float s = 0;
    for (uint32_t v : arc) s += (mesh.positions[v] - eye.centre).dot(up);
    return s / float(arc.size());
  };
  const bool forward_is_upper = mean_up(forward) > mean_up(backward);
  if (forward_is_upper) return {std::move(forward), std::move(backward)};
  return {std::move(backward), std::move(forward)};
}

}  // namespace

Result<LidOpening> detect_lid_opening(const Mesh& mesh, const Eyeball& eye, const Eyeball& other) {
  const std::vector<Mesh> candidates = skin_candidates(mesh, eye, other);
  if (candidates.front().triangles.empty()) return Error{"no skin found: expected a part named like 'skin' or 'face'"};
  const Vec3 fwd = eye.primary_direction.normalized();
  const Vec3 medial_dir = (other.centre - eye.centre).normalized();
  const Vec3 up = (eye.up - eye.up.dot(fwd) * fwd).normalized();

  // Score each loop by its mean distance from the globe; keep loops in front of
  // the centre that surround the line of sight.
  std::vector<uint32_t> best_loop;
  const Mesh* best_skin = nullptr;
  Mesh open;
  float best_score = std::numeric_limits<float>::infinity();
  int best = -1;
  auto search = [&](const Mesh& skin) {
    for (const auto& loop : boundary_loops(skin)) {
      if (loop.size() < 8) continue;
      Vec3 centroid = Vec3::Zero();
      float clearance = 0;
      for (uint32_t v : loop) {
        centroid += mesh.positions[v];
        clearance += std::abs(eyeball_signed_distance(eye, fwd, mesh.positions[v]));
      }
      centroid /= float(loop.size());
      clearance /= float(loop.size());
      const Vec3 rel = centroid - eye.centre;
      const float ahead = rel.dot(fwd);
      const float off_axis = (rel - ahead * fwd).norm();
      if (ahead <= 0 || off_axis > eye.radius_mm * 0.6f || clearance > eye.radius_mm * 0.5f) continue;
      if (clearance < best_score) {
        best_score = clearance;
        best_loop = posterior_margin_ring(skin, loop, eye, fwd);
        best_skin = &skin;
        best = 0;
      }
    }
  };
  for (const Mesh& skin : candidates) {
    search(skin);
    if (best >= 0) break;  // prefer the widest skin set that has an opening
  }
  bool closed = false;
  if (best < 0) {
    // The skin closes over the eye: a socket cupped inside the globe behind the
    // lids (a scan whose names do not split it off), or a filled opening. Set
    // aside the skin that lies inside the globe: every skin triangle whose
    // centroid is more than kDeepMm inside the globe's measured surface, or
    // inside it (by more than kInsideMm) while facing its centre (normal within
    // 60° of the inward direction; centroid within kClosedReachMm of the
    // globe's outermost radius). Of the rest keep the largest edge-connected piece (the
    // face) and look for the opening on it as on open skin: its loop nearest
    // the globe, then the posterior margin ring outward from there.
    constexpr float kClosedReachMm = 1.0f;
    constexpr float kFacingCos = 0.5f;
    constexpr float kInsideMm = 0.0f;
    constexpr float kDeepMm = 1.0f;
    const float reach = std::max(eye.radius_mm, eye.profile ? eye.profile->max_radius_mm() : 0.f) + kClosedReachMm;
    Mesh inside, rest;
    inside.positions = rest.positions = mesh.positions;
    for (const Triangle& t : candidates.front().triangles) {
      const Vec3 a = mesh.positions[t[0]], b = mesh.positions[t[1]], c = mesh.positions[t[2]];
      const Vec3 q = (a + b + c) / 3.f - eye.centre;
      const Vec3 n = (b - a).cross(c - a);
      const bool faces_globe = q.norm() < reach && n.dot(q) < -kFacingCos * n.norm() * q.norm();
      const float clearance = eyeball_signed_distance(eye, fwd, eye.centre + q);
      const bool set_aside = clearance < -kDeepMm || (faces_globe && clearance < -kInsideMm);
      (set_aside ? inside : rest).triangles.push_back(t);
    }
    open.positions = mesh.positions;
    if (!rest.triangles.empty()) {
      const TrianglePieces pieces = edge_connected_pieces(rest);
      std::vector<size_t> size(pieces.count, 0);
      for (uint32_t p : pieces.piece) ++size[p];
      const uint32_t main = uint32_t(std::max_element(size.begin(), size.end()) - size.begin());
      for (size_t f = 0; f < rest.triangles.size(); ++f)
        if (pieces.piece[f] == main) open.triangles.push_back(rest.triangles[f]);
    }
    search(open);
    closed = best >= 0;
  }
  if (best < 0 || best_loop.size() < 3) {
    std::ostringstream m;
    m << "no lid opening found around the " << side_name(eye.side)
      << " eye: expected a boundary loop of the skin in front of the eyeball, or skin closing over it (centre "
      << eye.centre.x() << ", " << eye.centre.y() << ", " << eye.centre.z() << " mm)";
    return Error{m.str()};
  }
  // A lid region whose edges are shared by more than two triangles cannot be
  // deformed as one surface: refuse it rather than rig it wrongly.
  {
    Mesh near_lids;
    near_lids.positions = mesh.positions;
    const float reach = eye.radius_mm + 10.f;
    for (const Triangle& t : candidates.front().triangles)
      if ((mesh.positions[t[0]] - eye.centre).norm() < reach) near_lids.triangles.push_back(t);
    const auto bad = nonmanifold_edges(near_lids);
    if (!bad.empty()) {
      std::ostringstream m;
      m << "non-manifold lid region around the " << side_name(eye.side) << " eye: " << bad.size()
        << " edges are shared by more than two triangles (first: vertices " << bad[0][0] << " and " << bad[0][1]
        << "); expected each lid to be one manifold surface";
      return Error{m.str()};
    }
  }
  LidOpening o;
  auto arcs = split_at_canthi(mesh, best_loop, eye, medial_dir, up);
  o.upper_margin = std::move(arcs[0]);
  o.lower_margin = std::move(arcs[1]);
  // The visible edge: the margin loop or a ring outward from it.
  {
    std::vector<std::vector<uint32_t>> rings{best_loop};
    for (auto& r : outward_rings(*best_skin, best_loop, kMaxVisibleRings)) rings.push_back(std::move(r));
    const size_t k = visible_edge_ring(mesh, rings, eye, fwd, up);
    if (k > 0) {
      auto vis = split_at_canthi(mesh, rings[k], eye, medial_dir, up);
      if (vis[0].size() >= 3 && vis[1].size() >= 3) {
        o.visible_upper = std::move(vis[0]);
        o.visible_lower = std::move(vis[1]);
        o.visible_ring = int(k);
      }
    }
  }
  o.mean_clearance_mm = best_score;
  o.closed_skin = closed;
  if (o.upper_margin.size() < 3 || o.lower_margin.size() < 3)
    return Error{std::string("the lid opening of the ") + side_name(eye.side) +
                 " eye is too small: expected at least 3 vertices on each lid margin"};
  return o;
}

}  // namespace palpebra
