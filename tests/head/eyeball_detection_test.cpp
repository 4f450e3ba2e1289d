// Eyeball detection (palpebra/auto_rig/eyeball_detection.hpp) on synthetic heads:
// globes are whole near-spherical components, nested shells merge into one
// globe, strips in front of the globe (tear film) stay out, left is +X.
#include <gtest/gtest.h>

#include <cmath>

#include "palpebra/geometry/sphere_fit.hpp"
#include "palpebra/auto_rig/eyeball_detection.hpp"

namespace palpebra {
namespace {

// Appends a latitude-longitude sphere (or, with max_polar_deg < 180, a cap around
// +Z) as its own component. Returns its vertex indices.
std::vector<uint32_t> add_sphere(Mesh& m, Vec3 centre, float r, uint16_t part, float max_polar_deg = 180.0f,
                                 int rings = 16, int segments = 32) {
  std::vector<uint32_t> out;
  const uint32_t base = static_cast<uint32_t>(m.positions.size());
  const float max_polar = static_cast<float>(deg_to_rad(max_polar_deg));
  const bool whole = max_polar_deg >= 180.0f;
  m.positions.push_back(centre + Vec3(0, 0, r));  // pole at +Z
  for (int i = 1; i <= rings - (whole ? 1 : 0); ++i) {
    const float th = max_polar * static_cast<float>(i) / static_cast<float>(rings);
    for (int j = 0; j < segments; ++j) {
      const float ph = 2.0f * static_cast<float>(kPi) * static_cast<float>(j) / static_cast<float>(segments);
      m.positions.push_back(centre + r * Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
    }
  }
  const int full_rings = rings - (whole ? 1 : 0);
  auto ring = [&](int i, int j) { return base + 1 + static_cast<uint32_t>((i - 1) * segments + (j % segments)); };
  for (int j = 0; j < segments; ++j) m.triangles.push_back({base, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i < full_rings; ++i)
    for (int j = 0; j < segments; ++j) {
      m.triangles.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      m.triangles.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  if (whole) {
    m.positions.push_back(centre - Vec3(0, 0, r));
    const uint32_t south = static_cast<uint32_t>(m.positions.size() - 1);
    for (int j = 0; j < segments; ++j) m.triangles.push_back({ring(full_rings, j + 1), ring(full_rings, j), south});
  }
  m.triangle_part.resize(m.triangles.size(), part);
  for (uint32_t v = base; v < m.positions.size(); ++v) out.push_back(v);
  return out;
}

// A flat skin patch in front of the face (not an eye).
void add_skin(Mesh& m, uint16_t part) {
  const uint32_t b = static_cast<uint32_t>(m.positions.size());
  for (int j = 0; j < 6; ++j)
    for (int i = 0; i < 6; ++i) m.positions.emplace_back(-60.0f + 24.0f * i, -60.0f + 24.0f * j, 100.0f);
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) {
      uint32_t a = b + j * 6 + i;
      m.triangles.push_back({a, a + 1, a + 7});
      m.triangles.push_back({a, a + 7, a + 6});
    }
  m.triangle_part.resize(m.triangles.size(), part);
}

const Vec3 kLeft(31.5f, 35.0f, 80.0f), kRight(-31.5f, 35.0f, 80.0f);

TEST(EyeballDetection, TwoGlobesAreFoundLeftIsPlusX) {
  Mesh m;
  const uint16_t skin = m.add_part("skin", PartKind::skin), other = m.add_part("globe", PartKind::other);
  add_skin(m, skin);
  auto right = add_sphere(m, kRight, 12.0f, other);  // added first: order must not matter
  auto left = add_sphere(m, kLeft, 12.0f, other);
  auto eyes = detect_eyeballs(m);
  ASSERT_TRUE(eyes.ok()) << eyes.error().message;
  EXPECT_EQ((*eyes)[0].side, Side::left);
  EXPECT_LT(((*eyes)[0].centre - kLeft).norm(), 0.05f);
  EXPECT_LT(((*eyes)[1].centre - kRight).norm(), 0.05f);
  EXPECT_NEAR((*eyes)[0].radius_mm, 12.0f, 0.2f);  // a polyhedron's vertices lie on the sphere
  EXPECT_EQ((*eyes)[0].vertices, left);
  EXPECT_EQ((*eyes)[1].vertices, right);
  // One shell only: no iris to look toward, so the line of sight is +Z, up +Y.
  EXPECT_EQ((*eyes)[0].primary_direction, Vec3::UnitZ());
  EXPECT_EQ((*eyes)[0].up, Vec3::UnitY());
}

TEST(EyeballDetection, NestedIrisShellMergesAndGivesTheLineOfSight) {
  // Sclera r = 12 and a nested iris/cornea shell r = 11.5 whose centre sits 1 mm
  // from the sclera's, 10 degrees up: the eye looks 10 degrees up, up stays
  // orthogonal to it.
  Mesh m;
  const uint16_t sclera = m.add_part("eye_white", PartKind::other), iris = m.add_part("iris", PartKind::iris);
  const Vec3 dir(0.0f, std::sin(float(deg_to_rad(10))), std::cos(float(deg_to_rad(10))));
  std::vector<uint32_t> want[2];
  int k = 0;
  for (const Vec3& c : {kLeft, kRight}) {
    auto a = add_sphere(m, c, 12.0f, sclera);
    auto b = add_sphere(m, c + dir, 11.5f, iris);
    want[k].insert(want[k].end(), a.begin(), a.end());
    want[k].insert(want[k].end(), b.begin(), b.end());
    ++k;
  }
  auto eyes = detect_eyeballs(m);
  ASSERT_TRUE(eyes.ok()) << eyes.error().message;
  for (int e = 0; e < 2; ++e) {
    const Eyeball& eye = (*eyes)[e];
    EXPECT_EQ(eye.vertices, want[e]);
    EXPECT_NEAR(eye.radius_mm, 12.0f, 0.2f);  // the largest shell: the sclera
    EXPECT_LT((eye.centre - (e == 0 ? kLeft : kRight)).norm(), 0.05f);
    EXPECT_GT(eye.primary_direction.dot(dir), std::cos(float(deg_to_rad(1.0))));
    EXPECT_NEAR(eye.up.dot(eye.primary_direction), 0.0f, 1e-5f);
    EXPECT_GT(eye.up.y(), 0.98f);
  }
}

// The centre of rotation is the centre of the posterior scleral sphere, not
// of the whole shell: a sclera shell whose front bulges into a cornea (rays
// within 30° of the axis pushed out onto a 7.8 mm corneal ball, as scanned
// globes are modelled) is found at its posterior sphere's centre, where a
// whole-shell fit lies pulled toward the cornea.
TEST(EyeballDetection, CentreIsThePosteriorScleralSphereBehindACornealBulge) {
  Mesh m;
  const uint16_t sclera = m.add_part("sclera", PartKind::sclera), iris = m.add_part("iris", PartKind::iris);
  const float R = 12.0f, rc = 7.8f, offset = 5.2f;  // corneal ball centred 5.2 mm in front of the centre
  for (const Vec3& c : {kLeft, kRight}) {
    auto shell = add_sphere(m, c, R, sclera, 180.0f, 32, 48);
    for (uint32_t v : shell) {
      const Vec3 d = (m.positions[v] - c).normalized();
      const float b = offset * d.z(), disc = b * b - offset * offset + rc * rc;
      if (disc > 0) m.positions[v] = c + std::max(R, b + std::sqrt(disc)) * d;
    }
    add_sphere(m, c + Vec3(0, 0, 2.5f), 6.0f, iris, 60.0f);  // an iris cap behind the cornea
  }
  std::vector<Vec3> left_shell;
  for (size_t f = 0; f < m.triangles.size(); ++f)
    if (m.part_of(f) == sclera)
      for (uint32_t v : m.triangles[f])
        if (m.positions[v].x() > 0) left_shell.push_back(m.positions[v]);
  const SphereFit whole = fit_sphere(left_shell);
  ASSERT_GT((whole.centre - kLeft).norm(), 0.15f);  // the bulge pulls a whole-shell fit forward
  auto eyes = detect_eyeballs(m);
  ASSERT_TRUE(eyes.ok()) << eyes.error().message;
  for (int e = 0; e < 2; ++e) {
    EXPECT_LT(((*eyes)[e].centre - (e == 0 ? kLeft : kRight)).norm(), 0.02f);
    EXPECT_NEAR((*eyes)[e].radius_mm, R, 0.02f);
    EXPECT_GT((*eyes)[e].primary_direction.z(), 0.999f);
  }
}

TEST(EyeballDetection, TearFilmStripInFrontOfTheGlobeIsNotPartOfIt) {
  // A cap of the sphere r = 12.5 around +Z (like ICT's lacrimal fluid / occlusion
  // meshes) fits a sphere near the globe centre but does not wrap around it.
  Mesh m;
  const uint16_t other = m.add_part("M_LacrimalFluid", PartKind::other);
  auto left = add_sphere(m, kLeft, 12.0f, other);
  add_sphere(m, kLeft, 12.5f, other, 50.0f);
  add_sphere(m, kRight, 12.0f, other);
  add_sphere(m, kRight, 12.5f, other, 50.0f);
  auto eyes = detect_eyeballs(m);
  ASSERT_TRUE(eyes.ok()) << eyes.error().message;
  EXPECT_EQ((*eyes)[0].vertices, left);
}

TEST(EyeballDetection, EyePartPiecesInsideTheGlobeJoinIt) {
  // A pupil cap (too small to be a shell) of kind pupil inside the globe joins it
  // and sets the line of sight.
  Mesh m;
  const uint16_t sclera = m.add_part("sclera", PartKind::sclera), pupil = m.add_part("pupil", PartKind::pupil);
  auto s = add_sphere(m, kLeft, 12.0f, sclera);
  auto p = add_sphere(m, kLeft + Vec3(0, 0, 8), 3.0f, pupil, 60.0f, 4, 12);
  add_sphere(m, kRight, 12.0f, sclera);
  auto eyes = detect_eyeballs(m);
  ASSERT_TRUE(eyes.ok()) << eyes.error().message;
  std::vector<uint32_t> want = s;
  want.insert(want.end(), p.begin(), p.end());
  EXPECT_EQ((*eyes)[0].vertices, want);
  EXPECT_GT((*eyes)[0].primary_direction.z(), 0.999f);
}

TEST(EyeballDetection, OneGlobeIsReportedAsOneEye) {
  Mesh m;
  const uint16_t p = m.add_part("globe", PartKind::other);
  add_sphere(m, kLeft, 12.0f, p);
  auto eyes = detect_eyeballs(m);
  ASSERT_FALSE(eyes.ok());
  EXPECT_EQ(eyes.error().message, "found one eye: expected two separate, near-spherical parts");
}

TEST(EyeballDetection, NoGlobeSizedSphereMeansNoEyeball) {
  // Skin, a 3 mm bead and a 40 mm ball: none is globe-sized (8-18 mm radius).
  Mesh m;
  const uint16_t p = m.add_part("thing", PartKind::other);
  add_skin(m, p);
  add_sphere(m, kLeft, 3.0f, p);
  add_sphere(m, kRight, 40.0f, p);
  auto eyes = detect_eyeballs(m);
  ASSERT_FALSE(eyes.ok());
  EXPECT_EQ(eyes.error().message, "no eyeball found: expected two separate, near-spherical parts");
  EXPECT_EQ(detect_eyeballs(Mesh{}).error().message, "no eyeball found: expected two separate, near-spherical parts");
}

TEST(EyeballDetection, InvalidMeshIsAnErrorNotACrash) {
  Mesh m;
  m.positions.assign(3, Vec3::Zero());
  m.triangles.push_back({0, 1, 7});
  auto eyes = detect_eyeballs(m);
  ASSERT_FALSE(eyes.ok());
  EXPECT_NE(eyes.error().message.find("invalid mesh"), std::string::npos);
}

}  // namespace
}  // namespace palpebra
