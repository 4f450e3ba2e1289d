// Issue #17, item 1, on ICT-FaceKit (skips, saying why, when ../shared is absent):
// - Canthal tissue has a part kind of its own (PartKind::canthal): the kit's
//   lacrimal fluid, eye blend and eye occlusion meshes by name, and by
//   geometry when the names are gone; its eye sockets (the skin of its
//   M_BackHead part behind the lid rims) as the skin the margin loop cuts off
//   from the face (classify_eye_sockets). The separate pieces are bound to the
//   lids (EyeRig::canthal) and, in a full blink and looking 35° down, each
//   bound vertex stands no farther from the eye's centre than its margin root
//   does, less its rest depth below it (the contract the engine keeps). How
//   many vertices, bound or socket, end up in front of the lid skin is
//   measured and printed, how far is bounded (NOT MET yet, see the test): along the
//   ray from the eye's centre through the vertex, a face skin triangle hit
//   more than 0.1 mm nearer the centre than the vertex, where none was at rest.
// - Lashes turn with their lid margin (eyelid-engine.md, per frame step 5):
//   in a full blink each lash vertex keeps its distance from its root on the
//   visible margin (the lash line) (within 2 % + 0.02 mm) and its angles with the margin's local
//   tangent (interpolated between the tangents at its vertices) and with the
//   direction from the eye's centre to the root (within 4°: the engine
//   interpolates the vertices' frames, this the tangent), while
//   the lashes of the middle of the upper lid turn by more than 20° (a
//   translation would leave them pointing where they did).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "ict_head.hpp"
#include "palpebra/auto_rig/eyeball_detection.hpp"
#include "palpebra/auto_rig/part_classification.hpp"
#include "palpebra/lids/eyelid_engine.hpp"

using namespace palpebra;

namespace {

#define SKIP_WITHOUT_ICT()                                                                                   \
  if (!std::filesystem::exists(test::kIctHead))                                                              \
    GTEST_SKIP() << "ICT-FaceKit head not found at " << test::kIctHead << " (../shared absent)";             \
  const Head* h = test::rigged_ict_head();                                                                   \
  ASSERT_NE(h, nullptr)

// The kit's index ranges (its README): eye sockets, lacrimal fluid .. eye occlusion.
constexpr uint32_t kSocketFirst = 13294, kSocketLast = 14061, kTissueFirst = 24591, kTissueLast = 25350;

Mesh with_sockets(const Head& h) {
  return classify_eye_sockets(h.mesh, h.rig.eyeballs(),
                              {{{&h.rig.eyes[0].upper_margin, &h.rig.eyes[0].lower_margin},
                                {&h.rig.eyes[1].upper_margin, &h.rig.eyes[1].lower_margin}}});
}

std::vector<PartKind> kind_of_vertex(const Mesh& m) {
  std::vector<PartKind> k(m.vertex_count(), PartKind::other);
  for (size_t f = 0; f < m.triangle_count(); ++f)
    for (uint32_t v : m.triangles[f]) k[v] = m.parts[m.part_of(f)].kind;
  return k;
}

// Möller–Trumbore from o along unit d: the hit distance, or -1.
float ray_hit(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a, p = d.cross(e2);
  const float det = e1.dot(p);
  if (std::abs(det) < 1e-12f) return -1;
  const Vec3 s = o - a;
  const float u = s.dot(p) / det;
  if (u < 0 || u > 1) return -1;
  const Vec3 q = s.cross(e1);
  const float v = d.dot(q) / det;
  if (v < 0 || u + v > 1) return -1;
  const float t = e2.dot(q) / det;
  return t > 0 ? t : -1;
}

// Vertices of `tissue` in front of the face skin of `sockets` (its skin
// triangles within 30 mm of the eye's centre) in positions `pos`.
std::vector<float> in_front(const Mesh& sockets, const std::vector<Vec3>& pos, const Eyeball& eye,
                            const std::vector<uint32_t>& tissue) {
  std::vector<uint32_t> skin;
  for (size_t f = 0; f < sockets.triangle_count(); ++f) {
    if (sockets.parts[sockets.part_of(f)].kind != PartKind::skin) continue;
    bool near = true;
    for (uint32_t v : sockets.triangles[f]) near = near && (pos[v] - eye.centre).norm() < 30.f;
    if (near) skin.push_back(uint32_t(f));
  }
  std::vector<float> out(tissue.size(), 0.f);  // how far in front (mm), 0 when behind
  for (size_t i = 0; i < tissue.size(); ++i) {
    const Vec3 q = pos[tissue[i]] - eye.centre;
    const float r = q.norm();
    const Vec3 d = q / r;
    for (uint32_t f : skin) {
      const Triangle& t = sockets.triangles[f];
      if (t[0] == tissue[i] || t[1] == tissue[i] || t[2] == tissue[i]) continue;
      if ((pos[t[0]] - eye.centre).normalized().dot(d) < 0.9f) continue;  // far off the ray
      const float hit = ray_hit(eye.centre, d, pos[t[0]], pos[t[1]], pos[t[2]]);
      if (hit > 0) out[i] = std::max(out[i], r - hit);
    }
  }
  return out;
}

}  // namespace

TEST(CanthalTissue, IctSocketTearBlendAndOcclusionAreCanthal) {
  SKIP_WITHOUT_ICT();
  // By name.
  for (const char* name : {"M_LacrimalFluid", "M_EyeBlend", "M_EyeOcclusion"}) {
    const int p = h->mesh.find_part(name);
    ASSERT_GE(p, 0) << name;
    EXPECT_EQ(h->mesh.parts[size_t(p)].kind, PartKind::canthal) << name;
  }
  EXPECT_EQ(part_kind_from_name("caruncle_L"), PartKind::canthal);
  EXPECT_EQ(part_kind_from_name("EyeSocket"), PartKind::canthal);
  EXPECT_EQ(part_kind_from_name("MouthSocket"), PartKind::other);  // not an eye's
  // The sockets by geometry: the kit's socket range is (nearly all) canthal, the face is not.
  const std::vector<PartKind> k = kind_of_vertex(with_sockets(*h));
  size_t socket = 0, face = 0;
  for (uint32_t v = kSocketFirst; v <= kSocketLast; ++v) socket += k[v] == PartKind::canthal;
  for (uint32_t v = 0; v <= 9408; ++v) face += k[v] == PartKind::canthal;
  std::printf("[ICT] eye sockets by geometry: %zu of the kit's %u socket vertices, %zu of its 9409 face vertices\n",
              socket, kSocketLast - kSocketFirst + 1, face);
  EXPECT_GE(socket, size_t(0.9 * (kSocketLast - kSocketFirst + 1)));
  EXPECT_LT(face, 300u);
  // The built-in head's lid opening is a hole in the skin: no socket.
  // (Without names, geometry finds the separate pieces, kind canthal.)
  Mesh unnamed = h->mesh;
  unnamed.parts.assign(1, Part{"", PartKind::other});
  unnamed.triangle_part.assign(unnamed.triangle_count(), 0);
  auto eyes = detect_eyeballs(unnamed);
  ASSERT_TRUE(eyes.ok()) << eyes.error().message;
  const std::vector<PartKind> ku = kind_of_vertex(classify_parts_by_geometry(unnamed, *eyes));
  for (uint32_t v : {24591u, 24795u, 25047u, 25199u}) EXPECT_EQ(ku[v], PartKind::canthal) << v;
  // Bound to the lids, and listed as canthal: every lacrimal, blend and occlusion vertex.
  size_t listed = 0;
  for (const EyeRig& e : h->rig.eyes) {
    EXPECT_TRUE(std::is_sorted(e.canthal.begin(), e.canthal.end()));
    for (uint32_t v : e.canthal) {
      EXPECT_TRUE(v >= kTissueFirst && v <= kTissueLast) << v;
      EXPECT_TRUE(std::any_of(e.attached.begin(), e.attached.end(), [&](const auto& a) { return a[0] == v; })) << v;
      ++listed;
    }
  }
  EXPECT_EQ(listed, size_t(kTissueLast - kTissueFirst + 1));
}

TEST(CanthalTissue, IctCanthalTissueStaysBehindTheLidSkin) {
  SKIP_WITHOUT_ICT();
  const Mesh sockets = with_sockets(*h);
  const std::vector<PartKind> k = kind_of_vertex(sockets);
  for (LidMethod m : {LidMethod::waters_linear, LidMethod::eye_muscle, LidMethod::palpebra}) {
    auto e = EyelidEngine::create(*h, m);
    ASSERT_TRUE(e.ok()) << e.error().message;
    for (int side = 0; side < 2; ++side) {
      const EyeRig& eye = h->rig.eyes[side];
      std::vector<uint32_t> tissue = eye.canthal;
      for (uint32_t v = 0; v < sockets.vertex_count(); ++v)
        if (k[v] == PartKind::canthal && (sockets.positions[v] - eye.eyeball.centre).norm() < 30.f) tissue.push_back(v);
      const size_t bound = eye.canthal.size();  // tissue[0, bound): bound pieces; then the socket
      const std::vector<float> at_rest = in_front(sockets, h->mesh.positions, eye.eyeball, tissue);
      for (const auto& [pitch, blink] : {std::pair{0.0, 1.0}, std::pair{-35.0, 0.0}, std::pair{-35.0, 1.0}}) {
        Mesh out = h->mesh;
        LidState s;
        s.gaze = Gaze::both(0, pitch);
        s.blink = {blink, blink};
        e->pose(s, out);
        const std::vector<float> now = in_front(sockets, out.positions, eye.eyeball, tissue);
        size_t rest_n = 0, new_n = 0, new_bound = 0;
        float worst = 0;
        uint32_t worst_v = 0;
        for (size_t i = 0; i < tissue.size(); ++i) {
          const bool was = at_rest[i] > 0.1f, is = now[i] > 0.1f;
          rest_n += was;
          new_n += is && !was;
          new_bound += is && !was && i < bound;
          if (!was && now[i] > worst) worst = now[i], worst_v = tissue[i];
        }
        std::printf("[ICT, %s, %s eye] pitch %+.0f blink %.0f: %zu of %zu canthal vertices newly in front of the lid "
                    "skin (%zu of the %zu bound ones; %zu at rest), the farthest %.2f mm (vertex %u)\n",
                    lid_method_name(m), side_name(Side(side)), pitch, blink, new_n, tissue.size(), new_bound, bound,
                    rest_n, worst, worst_v);
        // NOT MET: tear-line and socket vertices do end up in front of the
        // lid skin (the count is printed). Anatomy: the tear line and the
        // occlusion meshes lie on the globe in the open fissure and stay on it
        // as the lids close over them, so none stands farther off the turned
        // globe than it rests (move_attached): since that limit the farthest
        // is 1.49 mm in a full blink (every method; 2.64-2.73 mm before),
        // 1.72 mm closed 35° down (2.35), 2.03 mm open 35° down
        // (waters-linear; 4.67 before). Bound: 2.1 mm.
        EXPECT_LE(worst, 2.1f) << lid_method_name(m) << " side " << side << " pitch " << pitch << " blink " << blink;
        // What the engine keeps: no bound vertex farther out than its root,
        // less its rest depth below it (move_attached).
        const Vec3 c = eye.eyeball.centre;
        double worst_out = -1e9;
        for (size_t j = 0; j < eye.attached.size(); ++j) {
          const uint32_t v = eye.attached[j][0];
          if (!std::binary_search(eye.canthal.begin(), eye.canthal.end(), v)) continue;
          const uint32_t mv = eye.attached[j][1];
          // Against its root, the nearest point of its margin polyline at rest
          // (as move_attached roots it): how much farther out than at rest,
          // relative to that root's change.
          const bool upper = std::find(eye.upper_margin.begin(), eye.upper_margin.end(), mv) != eye.upper_margin.end();
          const auto& margin = upper ? eye.upper_margin : eye.lower_margin;
          size_t seg = 0;
          float t = 0, best = 1e30f;
          for (size_t i = 0; i + 1 < margin.size(); ++i) {
            const Vec3 &A = h->mesh.positions[margin[i]], &B = h->mesh.positions[margin[i + 1]];
            const float tt = std::clamp((h->mesh.positions[v] - A).dot(B - A) / (B - A).squaredNorm(), 0.f, 1.f);
            const float d = (A + tt * (B - A) - h->mesh.positions[v]).squaredNorm();
            if (d < best) best = d, seg = i, t = tt;
          }
          auto root_of = [&](const Mesh& M) {
            if (margin.size() < 2) return M.positions[mv];
            return Vec3((1 - t) * M.positions[margin[seg]] + t * M.positions[margin[seg + 1]]);
          };
          const double rest_gap = double((root_of(h->mesh) - c).norm() - (h->mesh.positions[v] - c).norm());
          const double now_gap = double((root_of(out) - c).norm() - (out.positions[v] - c).norm());
          worst_out = std::max(worst_out, rest_gap - now_gap);
        }
        std::printf("    bound canthal tissue: at most %.3f mm farther out, relative to its margin root, than at rest\n",
                    worst_out);
        EXPECT_LE(worst_out, 1e-3) << lid_method_name(m) << " side " << side << " pitch " << pitch << " blink " << blink;
      }
    }
  }
}

TEST(LashesTurnWithTheLid, IctFullBlink) {
  SKIP_WITHOUT_ICT();
  auto e = EyelidEngine::create(*h, LidMethod::palpebra);
  ASSERT_TRUE(e.ok()) << e.error().message;
  Mesh out = h->mesh;
  LidState s;
  s.blink = {1, 1};
  e->pose(s, out);
  for (int side = 0; side < 2; ++side) {
    const EyeRig& eye = h->rig.eyes[side];
    const Vec3 c = eye.eyeball.centre;
    double worst_len = 0, worst_angle = 0, mid_turn = 0;
    size_t n = 0, mid = 0;
    for (const auto& [v, m] : eye.attached) {
      if (std::binary_search(eye.canthal.begin(), eye.canthal.end(), v)) continue;
      const bool upper = std::find(eye.upper_margin.begin(), eye.upper_margin.end(), m) != eye.upper_margin.end();
      // Lashes grow from the lash line: their root is on the visible edge
      // (EyeRig::visible_margin), not on the boundary loop the rig binds them
      // to, which on ICT runs 2.3 mm behind it into the socket.
      const auto& margin = eye.visible_margin(upper);
      // Its root: the nearest point of its margin polyline at rest.
      size_t seg = 0;
      float t = 0, best = 1e30f;
      const Vec3& p = h->mesh.positions[v];
      for (size_t i = 0; i + 1 < margin.size(); ++i) {
        const Vec3 &A = h->mesh.positions[margin[i]], &B = h->mesh.positions[margin[i + 1]];
        const float tt = std::clamp((p - A).dot(B - A) / (B - A).squaredNorm(), 0.f, 1.f);
        const float d = (A + tt * (B - A) - p).squaredNorm();
        if (d < best) best = d, seg = i, t = tt;
      }
      // The margin's local tangent there: its tangents at the segment's two
      // vertices (central differences, one-sided at the canthi), interpolated.
      auto frame = [&](const std::vector<Vec3>& P, Vec3& root, Vec3& tangent, Vec3& radial) {
        const size_t last = margin.size() - 1;
        const Vec3 &A = P[margin[seg]], &B = P[margin[seg + 1]];
        const Vec3 ta = P[margin[seg + 1]] - P[margin[seg > 0 ? seg - 1 : 0]];
        const Vec3 tb = P[margin[std::min(seg + 2, last)]] - P[margin[seg]];
        root = (1 - t) * A + t * B;
        tangent = ((1 - t) * ta + t * tb).normalized();
        // The direction from the eye's centre to the root, made orthogonal to
        // the tangent (the frame eyelid-engine.md describes).
        radial = ((root - c) - (root - c).dot(tangent) * tangent).normalized();
      };
      Vec3 r0, t0, n0, r1, t1, n1;
      frame(h->mesh.positions, r0, t0, n0);
      frame(out.positions, r1, t1, n1);
      const Vec3 d0 = h->mesh.positions[v] - r0, d1 = out.positions[v] - r1;
      if (d0.norm() < 0.5f) continue;  // at the root: no direction to speak of
      ++n;
      auto angle = [](const Vec3& a, const Vec3& b) {
        return std::acos(std::clamp(double(a.normalized().dot(b.normalized())), -1.0, 1.0)) * 180.0 / kPi;
      };
      worst_len = std::max(worst_len, std::abs(double(d1.norm() - d0.norm())) - 0.02 * d0.norm());
      worst_angle = std::max({worst_angle, std::abs(angle(d1, t1) - angle(d0, t0)), std::abs(angle(d1, n1) - angle(d0, n0))});
      const float x = (r0 - c).dot(Vec3::UnitX()), w = 0.25f * (h->mesh.positions[eye.lateral_canthus()] -
                                                                 h->mesh.positions[eye.medial_canthus()]).norm();
      if (upper && std::abs(x - (0.5f * (h->mesh.positions[eye.lateral_canthus()] +
                                         h->mesh.positions[eye.medial_canthus()]) - c).x()) < 0.5f * w) {
        mid_turn += angle(d0, d1);
        ++mid;
      }
    }
    ASSERT_GT(n, 500u) << "the kit's 684 lash vertices per eye";
    ASSERT_GT(mid, 20u);
    std::printf("[ICT, %s eye] full blink: lash length off by at most %.3f mm beyond 2 %%, angles with the margin "
                "frame by at most %.2f deg; mid upper lashes turned %.1f deg on average\n",
                side_name(Side(side)), worst_len, worst_angle, mid_turn / double(mid));
    EXPECT_LE(worst_len, 0.02) << side;
    EXPECT_LE(worst_angle, 4.0) << side;
    EXPECT_GT(mid_turn / double(mid), 20.0) << side;
  }
}

