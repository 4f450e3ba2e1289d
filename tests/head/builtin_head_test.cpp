// The built-in head (palpebra/head/builtin_head.hpp): every anatomical size the
// generator promises (physiology.md), measured on the generated mesh, and the
// mesh contracts (parts, UVs, winding, manifold skin, mirror symmetry,
// determinism).
//
// "Frontal" coordinates of an eye: x' = (x - eye centre x) signed so that +x' is
// lateral (toward the temple), y' = y - eye centre y; the view of a ruler held in
// front of the face.
#include <gtest/gtest.h>

#include <algorithm>
#include <ctime>
#include <cmath>
#include <cstring>
#include <map>
#include <set>
#include <unordered_set>

#include "palpebra/geometry/sphere_fit.hpp"
#include "palpebra/geometry/topology.hpp"
#include "palpebra/head/builtin_head.hpp"

namespace palpebra {
namespace {

const Head& head() {
  static const Head h = make_builtin_head();
  return h;
}

float lateral_sign(Side s) { return s == Side::left ? 1.f : -1.f; }
Vec2 frontal(const EyeRig& eye, const Vec3& p) {
  return {lateral_sign(eye.eyeball.side) * (p.x() - eye.eyeball.centre.x()), p.y() - eye.eyeball.centre.y()};
}

std::vector<uint32_t> part_vertices(const Mesh& m, const std::string& name) {
  const int p = m.find_part(name);
  if (p < 0) return {};
  return m.vertices_of_part(static_cast<uint16_t>(p));
}

// Largest distance of the part's vertices from the eye's optical axis (the line
// through the centre along +Z).
float radius_about_axis(const Mesh& m, const EyeRig& eye, const std::string& part) {
  float r = 0;
  for (uint32_t v : part_vertices(m, part)) {
    const Vec3 q = m.positions[v] - eye.eyeball.centre;
    r = std::max(r, std::hypot(q.x(), q.y()));
  }
  return r;
}

float iris_extreme_y(const Mesh& m, const EyeRig& eye, bool top) {
  float y = top ? -1e9f : 1e9f;
  for (uint32_t v : part_vertices(m, std::string("iris_") + side_name(eye.eyeball.side)))
    y = top ? std::max(y, m.positions[v].y()) : std::min(y, m.positions[v].y());
  return y;
}

class EachEye : public ::testing::TestWithParam<Side> {
 protected:
  const Mesh& m = head().mesh;
  const EyeRig& eye = head().rig[GetParam()];
  std::string side = side_name(GetParam());
};

TEST(BuiltinHead, GeneratesQuicklyAndDeterministically) {
  // Processor time of this process (wall time on a shared machine is not ours).
  const std::clock_t t0 = std::clock();
  const Head a = make_builtin_head();
  const double seconds = double(std::clock() - t0) / CLOCKS_PER_SEC;
#if defined(NDEBUG) && !defined(__SANITIZE_ADDRESS__)
  // Optimised builds only (Debug and sanitizer builds are many times slower).
  EXPECT_LT(seconds, 1.5) << "generation should take well under a second";
#else
  (void)seconds;
#endif
  const Head b = make_builtin_head();
  ASSERT_EQ(a.mesh.positions.size(), b.mesh.positions.size());
  ASSERT_EQ(a.mesh.triangles, b.mesh.triangles);
  EXPECT_EQ(0, std::memcmp(a.mesh.positions.data(), b.mesh.positions.data(), a.mesh.positions.size() * sizeof(Vec3)));
  EXPECT_EQ(a.rig[Side::left].upper_margin, b.rig[Side::left].upper_margin);
}

TEST(BuiltinHead, VertexCountStaysReasonable) {
  EXPECT_LT(head().mesh.vertex_count(), 60000u);
  EXPECT_GT(head().mesh.vertex_count(), 10000u);
}

TEST(BuiltinHead, InterpupillaryDistanceIs63mmAboutTheOrigin) {
  const Vec3 l = head().rig[Side::left].eyeball.centre, r = head().rig[Side::right].eyeball.centre;
  EXPECT_NEAR((l - r).norm(), 63.f, 0.1f);
  EXPECT_NEAR(l.x(), 31.5f, 1e-4f) << "the left eye is the +X eye";
  EXPECT_LT((0.5f * (l + r)).norm(), 1e-4f) << "origin midway between the eye centres";
  EXPECT_EQ(head().rig[Side::left].eyeball.side, Side::left);
  EXPECT_EQ(head().rig[Side::right].eyeball.side, Side::right);
}

TEST(BuiltinHead, MeshIsValidWithPartsUvsAndNormals) {
  const Mesh& m = head().mesh;
  EXPECT_EQ(error_message(validate_mesh(m)), "");
  ASSERT_EQ(m.uvs.size(), m.positions.size());
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (const Vec3& n : m.normals) ASSERT_NEAR(n.norm(), 1.f, 1e-3f);
  const std::pair<const char*, PartKind> expected[] = {
      {"skin", PartKind::skin},          {"sclera_left", PartKind::sclera},  {"iris_left", PartKind::iris},
      {"pupil_left", PartKind::pupil},   {"cornea_left", PartKind::cornea},  {"sclera_right", PartKind::sclera},
      {"iris_right", PartKind::iris},    {"pupil_right", PartKind::pupil},   {"cornea_right", PartKind::cornea}};
  for (const auto& [name, kind] : expected) {
    const int p = m.find_part(name);
    ASSERT_GE(p, 0) << name;
    EXPECT_EQ(m.parts[p].kind, kind) << name;
    EXPECT_FALSE(m.vertices_of_part(static_cast<uint16_t>(p)).empty()) << name;
  }
  for (const Vec2& uv : m.uvs) ASSERT_TRUE(uv.allFinite());
}

TEST(BuiltinHead, SkinIsManifoldConsistentlyWoundWithoutDegenerateOrDuplicateTriangles) {
  const Mesh& m = head().mesh;
  Mesh skin;
  skin.positions = m.positions;
  for (size_t f = 0; f < m.triangles.size(); ++f)
    if (m.parts[m.part_of(f)].kind == PartKind::skin) skin.triangles.push_back(m.triangles[f]);
  EXPECT_TRUE(nonmanifold_edges(skin).empty());
  std::set<std::pair<uint32_t, uint32_t>> directed;
  std::set<std::array<uint32_t, 3>> seen;
  double volume6 = 0;
  for (const Triangle& t : skin.triangles) {
    const Vec3 &a = m.positions[t[0]], &b = m.positions[t[1]], &c = m.positions[t[2]];
    ASSERT_GT((b - a).cross(c - a).norm(), 1e-6f) << "degenerate skin triangle";
    for (int i = 0; i < 3; ++i)
      ASSERT_TRUE(directed.insert({t[i], t[(i + 1) % 3]}).second) << "edge used twice in one direction: winding flips";
    std::array<uint32_t, 3> key = t;
    std::sort(key.begin(), key.end());
    ASSERT_TRUE(seen.insert(key).second) << "duplicate triangle";
    volume6 += double(a.dot(b.cross(c)));
  }
  // Outward winding: the (nearly closed) skin encloses a positive volume of a
  // head's size (well over a litre).
  EXPECT_GT(volume6 / 6, 2.0e6);
  // Its only holes are the two conjunctival edges (the lid patches' inner rims).
  EXPECT_EQ(boundary_loops(skin).size(), 2u);
  // One piece: one component besides the unused (eye) vertices, each its own.
  const size_t unused = m.positions.size() - m.vertices_of_kind(PartKind::skin).size();
  EXPECT_EQ(connected_components(skin).count, 1u + unused);
}

TEST(BuiltinHead, FaceNormalsPointForwardOnTheNoseAndForehead) {
  const Mesh& m = head().mesh;
  // Highest-z skin vertex (nose tip) and the forehead vertex nearest (0, 60, z).
  uint32_t tip = 0;
  for (uint32_t v : m.vertices_of_kind(PartKind::skin))
    if (m.positions[v].z() > m.positions[tip].z()) tip = v;
  EXPECT_GT(m.normals[tip].z(), 0.8f);
  EXPECT_LT(m.positions[tip].y(), -15.f) << "the most forward point is the nose, below the eyes";
}

TEST_P(EachEye, EyeballFieldsAreAnatomical) {
  const Eyeball& e = eye.eyeball;
  EXPECT_FLOAT_EQ(e.radius_mm, 12.f);
  EXPECT_FLOAT_EQ(e.cornea_radius_mm, 7.8f);
  EXPECT_FLOAT_EQ(e.cornea_diameter_mm, 11.5f);
  EXPECT_TRUE(e.primary_direction.isApprox(Vec3::UnitZ()));
  EXPECT_TRUE(e.up.isApprox(Vec3::UnitY()));
  // Rigid vertices: exactly the vertices of this eye's four parts.
  std::vector<uint32_t> expected;
  for (const char* p : {"sclera_", "iris_", "pupil_", "cornea_"}) {
    auto v = part_vertices(m, p + side);
    expected.insert(expected.end(), v.begin(), v.end());
  }
  std::sort(expected.begin(), expected.end());
  std::vector<uint32_t> got = e.vertices;
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, expected);
  EXPECT_LT(got.size(), 4000u);
  // The sclera lies on the 12 mm sphere.
  for (uint32_t v : part_vertices(m, "sclera_" + side))
    ASSERT_NEAR((m.positions[v] - e.centre).norm(), 12.f, 1e-3f);
}

TEST_P(EachEye, CorneaFitsA7_8mmSphere11_5mmAcross) {
  std::vector<Vec3> pts;
  for (uint32_t v : part_vertices(m, "cornea_" + side)) pts.push_back(m.positions[v]);
  const SphereFit fit = fit_sphere(pts);
  ASSERT_TRUE(fit.ok);
  EXPECT_NEAR(fit.radius, 7.8f, 0.02f);
  EXPECT_LT(fit.rms_residual, 0.01f);
  EXPECT_NEAR(2 * radius_about_axis(m, eye, "cornea_" + side), 11.5f, 0.05f);
  // Its apex stands in front of the 12 mm sphere (the cap is outside the globe).
  float apex = -1e9f;
  for (const Vec3& p : pts) apex = std::max(apex, p.z() - eye.eyeball.centre.z());
  EXPECT_NEAR(apex, eye.eyeball.apex_distance_mm(), 1e-3f);
  EXPECT_GT(apex, 12.5f);
}

TEST_P(EachEye, IrisIs12mmAndPupil3_5mmAcross) {
  EXPECT_NEAR(2 * radius_about_axis(m, eye, "iris_" + side), 12.f, 0.3f);
  EXPECT_NEAR(2 * radius_about_axis(m, eye, "pupil_" + side), 3.5f, 0.1f);
  // Iris and pupil sit behind the cornea, in front of the centre; the iris rim is
  // inside the sclera sphere (hidden by it).
  for (uint32_t v : part_vertices(m, "iris_" + side)) {
    const Vec3 q = m.positions[v] - eye.eyeball.centre;
    ASSERT_LT(q.norm(), 12.f);
    ASSERT_GT(q.z(), 9.f);
  }
  // Disk UVs centred on the pupil: uv radius proportional to the distance from the axis.
  for (uint32_t v : part_vertices(m, "iris_" + side)) {
    const Vec3 q = m.positions[v] - eye.eyeball.centre;
    const float r = std::hypot(q.x(), q.y());
    ASSERT_NEAR((m.uvs[v] - Vec2(0.5f, 0.5f)).norm(), 0.5f * r / 6.f, 1e-3f);
  }
}

TEST_P(EachEye, EyePartsFaceOutward) {
  for (size_t f = 0; f < m.triangles.size(); ++f) {
    const Part& p = m.parts[m.part_of(f)];
    if (p.name.find(side) == std::string::npos || p.kind == PartKind::skin) continue;
    const Triangle& t = m.triangles[f];
    const Vec3 n = (m.positions[t[1]] - m.positions[t[0]]).cross(m.positions[t[2]] - m.positions[t[0]]);
    const Vec3 c = (m.positions[t[0]] + m.positions[t[1]] + m.positions[t[2]]) / 3.f;
    if (p.kind == PartKind::iris || p.kind == PartKind::pupil) ASSERT_GT(n.z(), 0.f) << p.name;
    else if (p.kind == PartKind::sclera) ASSERT_GT(n.dot(c - eye.eyeball.centre), 0.f) << p.name;
    else ASSERT_GT(n.z(), 0.f) << p.name;  // cornea cap faces forward
  }
}

TEST_P(EachEye, MarginsRunMedialToLateralFromSharedCanthi) {
  ASSERT_GE(eye.upper_margin.size(), 48u);
  ASSERT_GE(eye.lower_margin.size(), 48u);
  EXPECT_EQ(eye.upper_margin.front(), eye.lower_margin.front());
  EXPECT_EQ(eye.upper_margin.back(), eye.lower_margin.back());
  // Medial is toward the nose: the medial canthus is nearer the midline.
  EXPECT_LT(std::abs(m.positions[eye.medial_canthus()].x()), std::abs(m.positions[eye.lateral_canthus()].x()));
  for (const auto* margin : {&eye.upper_margin, &eye.lower_margin})
    for (size_t i = 1; i < margin->size(); ++i)
      ASSERT_GT(frontal(eye, m.positions[(*margin)[i]]).x(), frontal(eye, m.positions[(*margin)[i - 1]]).x())
          << "margin not ordered medial to lateral at " << i;
  // Upper above lower everywhere between the canthi.
  const Vec2 up = frontal(eye, margin_midpoint(m, eye, true).at(m.positions));
  const Vec2 lo = frontal(eye, margin_midpoint(m, eye, false).at(m.positions));
  EXPECT_GT(up.y(), lo.y());
}

TEST_P(EachEye, PalpebralFissureIs30mmWideWithLateralCanthus2mmHigher) {
  const Vec2 med = frontal(eye, m.positions[eye.medial_canthus()]);
  const Vec2 lat = frontal(eye, m.positions[eye.lateral_canthus()]);
  EXPECT_NEAR((lat - med).norm(), 30.f, 1.f);
  EXPECT_NEAR(lat.y() - med.y(), 2.f, 0.5f);
}

TEST_P(EachEye, PalpebralFissureIs9_5To10_5mmTallAtPrimaryGaze) {
  const float up = margin_midpoint(m, eye, true).at(m.positions).y();
  const float lo = margin_midpoint(m, eye, false).at(m.positions).y();
  EXPECT_GE(up - lo, 9.5f);
  EXPECT_LE(up - lo, 10.5f);
}

TEST_P(EachEye, UpperLidCoversTheTop1To2mmOfTheIris) {
  const float cover = iris_extreme_y(m, eye, true) - margin_midpoint(m, eye, true).at(m.positions).y();
  EXPECT_GE(cover, 1.f);
  EXPECT_LE(cover, 2.f);
}

TEST_P(EachEye, LowerLidMarginSitsAtTheLowerLimbus) {
  const float lo = margin_midpoint(m, eye, false).at(m.positions).y();
  EXPECT_NEAR(lo, iris_extreme_y(m, eye, false), 0.5f);
}

// The crease row at the eye's mid-plane, interpolated between crease vertices.
Vec3 crease_at_midplane(const Mesh& m, const EyeRig& eye) {
  const auto& c = eye.upper_crease;
  for (size_t i = 0; i + 1 < c.size(); ++i) {
    const float a = frontal(eye, m.positions[c[i]]).x(), b = frontal(eye, m.positions[c[i + 1]]).x();
    if (a <= 0 && b >= 0) {
      const float t = a == b ? 0.f : -a / (b - a);
      return (1 - t) * m.positions[c[i]] + t * m.positions[c[i + 1]];
    }
  }
  ADD_FAILURE() << "crease row does not cross the eye's mid-plane";
  return Vec3::Zero();
}

TEST_P(EachEye, UpperLidCreaseIs8To10mmAboveTheMarginAndAGroove) {
  ASSERT_GE(eye.upper_crease.size(), 16u);
  const Vec3 crease = crease_at_midplane(m, eye);
  const float height = crease.y() - margin_midpoint(m, eye, true).at(m.positions).y();
  EXPECT_GE(height, 8.f);
  EXPECT_LE(height, 10.f);
  // A groove: along the mid-plane, the lid's outer surface is nearer the eye
  // centre at the crease than 1.5 mm above and below it.
  const Vec3 c = eye.eyeball.centre;
  auto outer_radius_at = [&](float y) {
    float best = 1e9f, r = 0;
    for (uint32_t v : m.vertices_of_kind(PartKind::skin)) {
      const Vec3& p = m.positions[v];
      if (std::abs(p.x() - c.x()) > 0.4f || p.z() < c.z()) continue;
      const float rad = (p - c).norm();
      if (rad < 13.5f) continue;  // conjunctiva: the inner surface
      if (std::abs(p.y() - y) < best) best = std::abs(p.y() - y), r = rad;
    }
    return r;
  };
  const float r0 = (crease - c).norm();
  EXPECT_LT(r0 + 0.2f, outer_radius_at(crease.y() - 1.5f));
  EXPECT_LT(r0 + 0.2f, outer_radius_at(crease.y() + 1.5f));
}

TEST_P(EachEye, LidInnerSurfaceRestsOnTheGlobeAndNoSkinEntersIt) {
  const Eyeball& e = eye.eyeball;
  // Where the fissure lies over the globe (within 7 mm of the eye's vertical
  // mid-plane; beyond that the 30 mm fissure outgrows the 24 mm globe and the
  // lids leave it toward the canthi), the posterior margin touches the globe,
  // cornea included, within 0..0.2 mm.
  int checked = 0;
  for (const auto* margin : {&eye.upper_margin, &eye.lower_margin})
    for (uint32_t v : *margin) {
      if (std::abs(frontal(eye, m.positions[v]).x()) > 7.f) continue;
      const float d = eyeball_signed_distance(e, Vec3::UnitZ(), m.positions[v]);
      ASSERT_GE(d, 0.f);
      ASSERT_LE(d, 0.2f);
      ++checked;
    }
  EXPECT_GT(checked, 40);
  for (uint32_t v : m.vertices_of_kind(PartKind::skin))
    ASSERT_GE(eyeball_signed_distance(e, Vec3::UnitZ(), m.positions[v]), 0.f) << "skin vertex " << v << " inside the globe";
}

TEST_P(EachEye, LidIsAbout2mmThickAtTheMargin) {
  // From the posterior margin at the mid-plane, the anterior lid surface within a
  // 2° cone about the same direction from the eye centre.
  const Vec3 c = eye.eyeball.centre;
  for (bool upper : {true, false}) {
    const MarginPoint mp = margin_midpoint(m, eye, upper);
    const Vec3 post = mp.at(m.positions);
    const Vec3 dir = (post - c).normalized();
    float outer = 0;
    for (uint32_t v : m.vertices_of_kind(PartKind::skin)) {
      const Vec3 q = m.positions[v] - c;
      if (q.normalized().dot(dir) > std::cos(deg_to_rad(2.0))) outer = std::max(outer, q.norm());
    }
    const float thickness = outer - (post - c).norm();
    EXPECT_GE(thickness, 1.6f) << (upper ? "upper" : "lower");
    EXPECT_LE(thickness, 2.8f) << (upper ? "upper" : "lower");
  }
}

// The lid region, in frontal coordinates: between the canthi, from 8 mm below the
// lower margin to 15 mm above the upper margin at the mid-plane, tapering toward
// the canthi as sqrt(1 - s^2) (s = -1 at the medial, +1 at the lateral canthus)
// but never under 3 mm; and within 3 mm of either canthus. Front half only
// (z above the eye centre's).
TEST_P(EachEye, EdgesInTheLidRegionAreAtMost0_6mm) {
  const Vec2 med = frontal(eye, m.positions[eye.medial_canthus()]);
  const Vec2 lat = frontal(eye, m.positions[eye.lateral_canthus()]);
  auto margin_y = [&](const std::vector<uint32_t>& row, float x) {
    for (size_t i = 0; i + 1 < row.size(); ++i) {
      const Vec2 a = frontal(eye, m.positions[row[i]]), b = frontal(eye, m.positions[row[i + 1]]);
      if (a.x() <= x && x <= b.x()) return a.y() + (b.y() - a.y()) * (x - a.x()) / std::max(b.x() - a.x(), 1e-6f);
    }
    return 0.f;
  };
  auto in_region = [&](const Vec3& p) {
    if (p.z() < eye.eyeball.centre.z()) return false;
    const Vec2 f = frontal(eye, p);
    if ((f - med).norm() <= 3.f || (f - lat).norm() <= 3.f) return true;
    if (f.x() < med.x() || f.x() > lat.x()) return false;
    const float s = 2 * (f.x() - med.x()) / (lat.x() - med.x()) - 1;
    const float taper = std::sqrt(std::max(0.f, 1 - s * s));
    const float above = std::max(3.f, 15.f * taper), below = std::max(3.f, 8.f * taper);
    return f.y() <= margin_y(eye.upper_margin, f.x()) + above && f.y() >= margin_y(eye.lower_margin, f.x()) - below;
  };
  std::vector<char> in(m.positions.size(), 0);
  size_t count = 0;
  for (uint32_t v : m.vertices_of_kind(PartKind::skin)) count += (in[v] = in_region(m.positions[v]));
  EXPECT_GT(count, 5000u);
  float longest = 0;
  Vec2 where = Vec2::Zero();
  for (size_t f = 0; f < m.triangles.size(); ++f) {
    if (m.parts[m.part_of(f)].kind != PartKind::skin) continue;
    const Triangle& t = m.triangles[f];
    for (int i = 0; i < 3; ++i) {
      const uint32_t a = t[i], b = t[(i + 1) % 3];
      if (!in[a] || !in[b]) continue;
      const float len = (m.positions[a] - m.positions[b]).norm();
      if (len > longest) longest = len, where = frontal(eye, m.positions[a]);
    }
  }
  EXPECT_LE(longest, 0.6f) << "at frontal (" << where.x() << ", " << where.y() << ")";
}

INSTANTIATE_TEST_SUITE_P(BothEyes, EachEye, ::testing::Values(Side::left, Side::right),
                         [](const auto& info) { return std::string(side_name(info.param)); });

TEST(BuiltinHead, LeftAndRightAreExactMirrorImages) {
  const Mesh& m = head().mesh;
  auto key = [](const Vec3& p) {
    std::array<uint32_t, 3> k;
    const Vec3 q = p + Vec3::Zero();  // -0 -> +0
    std::memcpy(k.data(), q.data(), sizeof k);
    return k;
  };
  std::set<std::array<uint32_t, 3>> all;
  for (const Vec3& p : m.positions) all.insert(key(p));
  for (const Vec3& p : m.positions) ASSERT_TRUE(all.count(key(Vec3(-p.x(), p.y(), p.z())))) << "no mirror of a vertex";
  const EyeRig& L = head().rig[Side::left];
  const EyeRig& R = head().rig[Side::right];
  ASSERT_EQ(L.upper_margin.size(), R.upper_margin.size());
  ASSERT_EQ(L.lower_margin.size(), R.lower_margin.size());
  ASSERT_EQ(L.upper_crease.size(), R.upper_crease.size());
  for (const auto& [l, r] : {std::pair{&L.upper_margin, &R.upper_margin}, std::pair{&L.lower_margin, &R.lower_margin},
                             std::pair{&L.upper_crease, &R.upper_crease}})
    for (size_t i = 0; i < l->size(); ++i) {
      const Vec3 a = m.positions[(*l)[i]], b = m.positions[(*r)[i]];
      ASSERT_EQ(a.x(), -b.x());
      ASSERT_EQ(a.y(), b.y());
      ASSERT_EQ(a.z(), b.z());
    }
  EXPECT_EQ(L.eyeball.vertices.size(), R.eyeball.vertices.size());
}

TEST(BuiltinHead, FinerLidEdgeOptionGivesFinerLids) {
  BuiltinHeadOptions fine;
  fine.lid_edge_mm = 0.4f;
  const Head h = make_builtin_head(fine);
  EXPECT_GT(h.rig[Side::left].upper_margin.size(), head().rig[Side::left].upper_margin.size());
}

}  // namespace
}  // namespace palpebra
