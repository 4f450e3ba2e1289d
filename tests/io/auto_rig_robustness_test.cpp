// The auto-rig finds the same eyes and lid margins as the built-in head's own
// ground truth, and rigs the head the same when it is moved, turned, stored in
// other units, or re-triangulated.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "palpebra/auto_rig/auto_rig.hpp"
#include "palpebra/builtin_head/builtin_head.hpp"
#include "ict_head.hpp"
#include "io_test_support.hpp"
#include "palpebra/io/mesh_file.hpp"

using namespace palpebra;
namespace fs = std::filesystem;

namespace {
const Head& builtin() {
  static const Head h = make_builtin_head();
  return h;
}

// Share of `truth` vertices found in `found`.
double overlap(const std::vector<uint32_t>& truth, const std::vector<uint32_t>& found) {
  const std::set<uint32_t> f(found.begin(), found.end());
  size_t hit = 0;
  for (uint32_t v : truth) hit += f.count(v);
  return double(hit) / double(truth.size());
}

void expect_same_rig(const HeadRig& truth, const HeadRig& found, const Eigen::Affine3f& to_found, const char* what) {
  for (int e = 0; e < 2; ++e) {
    const EyeRig& t = truth.eyes[e];
    const EyeRig& f = found.eyes[e];
    EXPECT_LT((to_found * t.eyeball.centre - f.eyeball.centre).norm(), 0.1f) << what << " eye " << e;
    EXPECT_NEAR(f.eyeball.radius_mm, t.eyeball.radius_mm, 0.1f) << what;
    EXPECT_GE(overlap(t.upper_margin, f.upper_margin), 0.95) << what << " upper margin, eye " << e;
    EXPECT_GE(overlap(t.lower_margin, f.lower_margin), 0.95) << what << " lower margin, eye " << e;
    EXPECT_EQ(t.eyeball.vertices, f.eyeball.vertices) << what;
    // The primary direction is detected, not assumed to be +Z.
    EXPECT_LT((to_found.linear() * t.eyeball.primary_direction - f.eyeball.primary_direction).norm(), 0.02f) << what;
  }
}
}  // namespace

TEST(AutoRigBuiltinHead, FindsTheGeneratorsEyesAndMargins) {
  auto rig = auto_rig(builtin().mesh);
  ASSERT_TRUE(rig.ok()) << rig.error().message;
  expect_same_rig(builtin().rig, *rig, Eigen::Affine3f::Identity(), "as generated");
}

TEST(AutoRigBuiltinHead, TranslatedAndRotatedUpTo20DegreesAboutAnyAxis) {
  const Eigen::Vector3f axes[] = {Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitY(), Eigen::Vector3f::UnitZ(),
                                  Eigen::Vector3f(1, 1, 1).normalized()};
  for (const auto& axis : axes)
    for (float deg : {-20.f, 20.f}) {
      Eigen::Affine3f T = Eigen::Translation3f(40, -25, 130) * Eigen::AngleAxisf(float(deg_to_rad(deg)), axis);
      Mesh m = builtin().mesh;
      for (Vec3& p : m.positions) p = T * p;
      compute_normals(m);
      auto rig = auto_rig(m);
      ASSERT_TRUE(rig.ok()) << rig.error().message;
      expect_same_rig(builtin().rig, *rig, T, "moved and turned");
    }
}

TEST(AutoRigBuiltinHead, StoredInMetresAndReadBackIsRiggedTheSame) {
  const fs::path p = fs::temp_directory_path() / ("palpebra_builtin_" + std::to_string(::getpid()) + ".glb");
  ASSERT_TRUE(io::save_mesh(builtin().mesh, p).ok());
  auto m = io::load_mesh(p);  // glTF metres -> mm
  ASSERT_TRUE(m.ok()) << m.error().message;
  auto rig = auto_rig(*m);
  ASSERT_TRUE(rig.ok()) << rig.error().message;
  expect_same_rig(builtin().rig, *rig, Eigen::Affine3f::Identity(), "metres");
  fs::remove(p);
}

// Centimetres, not only metres: the head written as an OBJ whose numbers are
// centimetres and read with --units cm is rigged the same, in millimetres.
TEST(AutoRigBuiltinHead, StoredInCentimetresAndReadBackIsRiggedTheSame) {
  Mesh cm = builtin().mesh;
  for (Vec3& p : cm.positions) p *= 0.1f;
  const fs::path p = fs::temp_directory_path() / ("palpebra_builtin_cm_" + std::to_string(::getpid()) + ".obj");
  ASSERT_TRUE(io::save_mesh(cm, p).ok());  // OBJ numbers written as they are: here centimetres
  io::MeshLoadOptions o;
  o.units = io::Units::cm;
  auto m = io::load_mesh(p, o);
  fs::remove(p);
  ASSERT_TRUE(m.ok()) << m.error().message;
  auto rig = auto_rig(*m);
  ASSERT_TRUE(rig.ok()) << rig.error().message;
  expect_same_rig(builtin().rig, *rig, Eigen::Affine3f::Identity(), "centimetres");
}

TEST(AutoRigBuiltinHead, RetriangulatedIsRiggedTheSame) {
  // Flip the diagonal of every pair of skin triangles that form a quad.
  Mesh m = builtin().mesh;
  size_t flipped = 0;
  for (size_t f = 0; f + 1 < m.triangles.size(); f += 2) {
    Triangle& a = m.triangles[f];
    Triangle& b = m.triangles[f + 1];
    // a = (p, q, r), b = (p, r, s) -> (p, q, s), (q, r, s) when they share p and r.
    if (a[0] == b[0] && a[2] == b[1]) {
      const uint32_t p = a[0], q = a[1], r = a[2], s = b[2];
      a = {p, q, s};
      b = {q, r, s};
      ++flipped;
    }
  }
  ASSERT_GT(flipped, 1000u) << "the test must re-triangulate much of the lid region";
  auto rig = auto_rig(m);
  ASSERT_TRUE(rig.ok()) << rig.error().message;
  expect_same_rig(builtin().rig, *rig, Eigen::Affine3f::Identity(), "retriangulated");
}

// Failure cases give the documented errors and never a silently broken rig.
TEST(AutoRigFailures, NoEyesOneEyeAndEyesNotSeparateFromTheSkin) {
  const Mesh& head = builtin().mesh;
  const Mesh skin_only =
      test::keep_triangles(head, [&](size_t f) { return head.parts[head.part_of(f)].kind == PartKind::skin; });
  auto none = auto_rig(skin_only);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("no eyeball found: expected two separate, near-spherical parts"), std::string::npos)
      << none.error().message;

  const std::set<uint32_t> right(builtin().rig.eyes[1].eyeball.vertices.begin(), builtin().rig.eyes[1].eyeball.vertices.end());
  const Mesh one = test::keep_triangles(head, [&](size_t f) { return !right.count(head.triangles[f][0]); });
  auto found_one = auto_rig(one);
  ASSERT_FALSE(found_one.ok());
  EXPECT_NE(found_one.error().message.find("found one eye"), std::string::npos) << found_one.error().message;

  // Eyes welded into the skin: join each globe to the skin by one triangle.
  Mesh welded = builtin().mesh;
  for (const EyeRig& e : builtin().rig.eyes) {
    welded.triangles.push_back({e.eyeball.vertices[0], e.upper_margin[0], e.upper_margin[1]});
    welded.triangle_part.push_back(welded.triangle_part.front());
  }
  auto joined = auto_rig(welded);
  ASSERT_FALSE(joined.ok());
  EXPECT_NE(joined.error().message.find("is not separate from the skin"), std::string::npos) << joined.error().message;

  // No lid opening: the skin cut away 25 mm round the left eye leaves a hole
  // far from the globe and no skin closing over it.
  const EyeRig& left = builtin().rig.eyes[0];
  const Mesh holed = test::keep_triangles(head, [&](size_t f) {
    if (head.parts[head.part_of(f)].kind != PartKind::skin) return true;
    return (head.positions[head.triangles[f][0]] - left.eyeball.centre).norm() > 25.f;
  });
  auto no_opening = auto_rig(holed);
  ASSERT_FALSE(no_opening.ok());
  EXPECT_NE(no_opening.error().message.find("no lid opening found around the left eye"), std::string::npos)
      << no_opening.error().message;

  // A non-manifold lid region: a third triangle on an upper-lid edge.
  Mesh fin = builtin().mesh;
  {
    const EyeRig& e = builtin().rig.eyes[0];
    const uint32_t a = e.upper_margin[40], b = e.upper_margin[41];
    fin.positions.push_back(fin.positions[a] + Vec3(0, 1, 2));
    fin.normals.push_back(Vec3::UnitZ());
    if (!fin.uvs.empty()) fin.uvs.push_back(Vec2::Zero());
    fin.triangles.push_back({a, b, uint32_t(fin.positions.size() - 1)});
    fin.triangle_part.push_back(fin.triangle_part.front());
  }
  auto fins = auto_rig(fin);
  ASSERT_FALSE(fins.ok());
  EXPECT_NE(fins.error().message.find("non-manifold lid region around the left eye"), std::string::npos)
      << fins.error().message;
}

// ICT turned by 20° about X (nodding), Y (turning), Z (tilting) and a tilted
// axis: the primary direction is detected (the rotated one, within 1°; not
// assumed to be +Z), the centres move with the head, and the same lashes are
// still bound to the same margin vertices.
TEST(AutoRigIct, RotatedBy20DegreesDetectsThePrimaryDirectionAndKeepsTheLashes) {
  if (!std::filesystem::exists(test::kIctHead))
    GTEST_SKIP() << "ICT-FaceKit head not found at " << test::kIctHead << " (the shipped head is missing)";
  const Head* ict = test::rigged_ict_head();
  ASSERT_NE(ict, nullptr) << "ICT could not be loaded or rigged";
  const struct {
    Eigen::Vector3f axis;
    const char* what;
  } turns[] = {{Eigen::Vector3f::UnitX(), "about X"},
               {Eigen::Vector3f::UnitY(), "about Y"},
               {Eigen::Vector3f::UnitZ(), "about Z"},
               {Eigen::Vector3f(0.6f, -1.f, 0.4f).normalized(), "about a tilted axis"}};
  for (const auto& t : turns) {
    const Eigen::AngleAxisf R(float(deg_to_rad(20)), t.axis);
    Mesh m = ict->mesh;
    for (Vec3& p : m.positions) p = R * p;
    compute_normals(m);
    auto rig = auto_rig(m);
    ASSERT_TRUE(rig.ok()) << t.what << ": " << rig.error().message;
    for (int e = 0; e < 2; ++e) {
      const EyeRig& truth = ict->rig.eyes[e];
      const EyeRig& found = rig->eyes[e];
      const Vec3 expected = (R * truth.eyeball.primary_direction).normalized();
      const double off_deg = rad_to_deg(std::acos(std::clamp(double(expected.dot(found.eyeball.primary_direction)), -1.0, 1.0)));
      EXPECT_LT(off_deg, 1.0) << t.what << ", eye " << e;
      // The turned head's primary direction is not +Z (the detection is not an assumption).
      if (t.axis.z() < 0.99f) {
        EXPECT_GT(rad_to_deg(std::acos(std::clamp(double(found.eyeball.primary_direction.z()), -1.0, 1.0))), 10.0) << t.what;
      }
      EXPECT_LT((R * truth.eyeball.centre - found.eyeball.centre).norm(), 0.1f) << t.what << ", eye " << e;
      EXPECT_EQ(found.attached.size(), truth.attached.size()) << t.what << ", eye " << e;
      EXPECT_EQ(found.attached, truth.attached) << t.what << ", eye " << e;
      EXPECT_EQ(found.upper_margin, truth.upper_margin) << t.what << ", eye " << e;
      EXPECT_EQ(found.lower_margin, truth.lower_margin) << t.what << ", eye " << e;
    }
  }
}
