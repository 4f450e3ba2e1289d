// The auto-rig on a real scanned head (ICT-FaceKit, the shipped .glb): both eyes (the
// sclera and iris shells together), both lid openings, and the eyelash strips.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "palpebra/geometry/sphere_fit.hpp"
#include "palpebra/auto_rig/auto_rig.hpp"
#include "io_test_support.hpp"
#include "palpebra/io/mesh_file.hpp"

using namespace palpebra;

namespace {
const std::filesystem::path kIct = std::filesystem::path(PALPEBRA_SOURCE_DIR) / "assets/heads/ict-facekit.glb";

const Mesh* ict_mesh() {
  static Result<Mesh> mesh = [] {
    return io::load_mesh(kIct);
  }();
  return mesh.ok() ? &mesh.value() : nullptr;
}
}  // namespace

TEST(AutoRigIct, FindsBothEyesBothLidOpeningsAndTheLashes) {
  if (!std::filesystem::exists(kIct)) GTEST_SKIP() << "ICT-FaceKit head not found at " << kIct << " (the shipped head is missing)";
  const Mesh* m = ict_mesh();
  ASSERT_NE(m, nullptr);
  RigReport report;
  Result<HeadRig> rig = auto_rig(*m, &report);
  ASSERT_TRUE(rig.ok()) << rig.error().message;
  // The kit's README: eyeball left 21451-23020, right 23021-24590 (checked here only).
  const uint32_t first[2] = {21451, 23021};
  for (int e = 0; e < 2; ++e) {
    const EyeRig& eye = rig->eyes[e];
    EXPECT_EQ(eye.eyeball.vertices.size(), 1570u);
    EXPECT_EQ(eye.eyeball.vertices.front(), first[e]);
    // The lid opening is ICT's 42-vertex loop: upper + lower share the two canthi.
    EXPECT_EQ(eye.upper_margin.size() + eye.lower_margin.size() - 2, 42u);
    EXPECT_EQ(eye.upper_margin.front(), eye.lower_margin.front());
    EXPECT_EQ(eye.upper_margin.back(), eye.lower_margin.back());
    // Upper above lower at the middle; medial canthus nearer the midline.
    const Vec3 up_mid = m->positions[eye.upper_margin[eye.upper_margin.size() / 2]];
    const Vec3 lo_mid = m->positions[eye.lower_margin[eye.lower_margin.size() / 2]];
    EXPECT_GT(up_mid.y(), lo_mid.y() + 5.f);
    EXPECT_LT(std::abs(m->positions[eye.medial_canthus()].x()), std::abs(m->positions[eye.lateral_canthus()].x()));
    // Lashes (684 vertices per side in the kit) are bound to this eye's margins.
    size_t lashes = 0;
    for (auto [v, margin] : eye.attached) {
      if (v >= 25351) ++lashes;
      const bool on_margin = std::find(eye.upper_margin.begin(), eye.upper_margin.end(), margin) != eye.upper_margin.end() ||
                             std::find(eye.lower_margin.begin(), eye.lower_margin.end(), margin) != eye.lower_margin.end();
      EXPECT_TRUE(on_margin);
    }
    EXPECT_EQ(lashes, 684u);
  }
  EXPECT_GT(rig->eyes[0].eyeball.centre.x(), 0.f);  // left = +X
}

// The scan, transformed, is rigged the same: moved and turned by 20°, without
// its lashes, and with its quads split the other way.
TEST(AutoRigIct, TransformedScanIsRiggedTheSame) {
  if (!std::filesystem::exists(kIct)) GTEST_SKIP() << "ICT-FaceKit head not found at " << kIct << " (the shipped head is missing)";
  const Mesh* m = ict_mesh();
  ASSERT_NE(m, nullptr);
  auto truth = auto_rig(*m);
  ASSERT_TRUE(truth.ok()) << truth.error().message;
  auto same = [&](const HeadRig& r, const Eigen::Affine3f& T, const char* what) {
    for (int e = 0; e < 2; ++e) {
      EXPECT_LT((T * truth->eyes[e].eyeball.centre - r.eyes[e].eyeball.centre).norm(), 0.1f) << what;
      EXPECT_EQ(r.eyes[e].upper_margin, truth->eyes[e].upper_margin) << what;
      EXPECT_EQ(r.eyes[e].lower_margin, truth->eyes[e].lower_margin) << what;
    }
  };
  {
    const Eigen::Affine3f T = Eigen::Translation3f(-12, 30, 5) * Eigen::AngleAxisf(float(deg_to_rad(20)), Vec3(0.3f, 1, 0.2f).normalized());
    Mesh moved = *m;
    for (Vec3& p : moved.positions) p = T * p;
    auto r = auto_rig(moved);
    ASSERT_TRUE(r.ok()) << r.error().message;
    same(*r, T, "moved and turned");
  }
  {
    // Stored in metres (glTF) and in centimetres (OBJ), read back: the same rig.
    for (const char* ext : {".glb", ".obj"}) {
      const auto p = std::filesystem::temp_directory_path() / ("palpebra_ict_" + std::to_string(::getpid()) + ext);
      ASSERT_TRUE(io::save_mesh(*m, p).ok());
      io::MeshLoadOptions o;
      if (std::string(ext) == ".obj") o.units = io::Units::mm;  // save_mesh writes OBJ in mm
      auto back = io::load_mesh(p, o);
      ASSERT_TRUE(back.ok()) << back.error().message;
      auto r = auto_rig(*back);
      ASSERT_TRUE(r.ok()) << r.error().message;
      same(*r, Eigen::Affine3f::Identity(), ext);
      std::filesystem::remove(p);
    }
  }
  {
    const int lashes = m->find_part("M_EyeLashes");
    ASSERT_GE(lashes, 0);
    const Mesh bare = test::keep_triangles(*m, [&](size_t f) { return m->part_of(f) != lashes; });
    auto r = auto_rig(bare);
    ASSERT_TRUE(r.ok()) << r.error().message;
    same(*r, Eigen::Affine3f::Identity(), "without lashes");
  }
  {
    Mesh split = *m;
    size_t flipped = 0;
    for (size_t f = 0; f + 1 < split.triangles.size(); ++f) {
      Triangle& a = split.triangles[f];
      Triangle& b = split.triangles[f + 1];
      if (a[0] == b[0] && a[2] == b[1] && split.part_of(f) == split.part_of(f + 1)) {
        const uint32_t p = a[0], q = a[1], r = a[2], s = b[2];
        a = {p, q, s};
        b = {q, r, s};
        ++flipped;
        ++f;
      }
    }
    ASSERT_GT(flipped, 10000u);
    auto r = auto_rig(split);
    ASSERT_TRUE(r.ok()) << r.error().message;
    same(*r, Eigen::Affine3f::Identity(), "quads split the other way");
  }
}

// ICT's globe is not a sphere with a corneal cap: the auto-rig measures its
// surface (a radial profile about the centre of rotation and optical axis, the
// largest over azimuths). Every vertex of the scan's sclera and iris shells
// lies within it, the cornea bulges beyond the posterior sphere, and the
// profile at the back is that sphere.
TEST(AutoRigIct, MeasuredGlobeContainsTheScansEyeball) {
  if (!std::filesystem::exists(kIct)) GTEST_SKIP() << "ICT-FaceKit head not found at " << kIct << " (the shipped head is missing)";
  const Mesh* m = ict_mesh();
  ASSERT_NE(m, nullptr);
  RigReport report;
  Result<HeadRig> rig = auto_rig(*m, &report);
  ASSERT_TRUE(rig.ok()) << rig.error().message;
  for (int e = 0; e < 2; ++e) {
    const Eyeball& eye = rig->eyes[e].eyeball;
    ASSERT_TRUE(eye.profile.has_value());
    const EyeballSurface s = eyeball_surface(eye, eye.primary_direction);
    float worst_outside = -1e9f, mean_gap = 0;
    for (uint32_t v : eye.vertices) {
      const Vec3 q = m->positions[v] - eye.centre;
      const float gap = q.norm() - s.radius_along(q.normalized());
      worst_outside = std::max(worst_outside, gap);
      mean_gap += gap;
    }
    mean_gap /= float(eye.vertices.size());
    std::printf("[ICT %s eye] globe profile: apex %.2f mm, %.2f-%.2f mm, azimuthal spread up to %.2f mm; shell vertices "
                "at most %+.3f mm outside it\n",
                side_name(eye.side), eye.apex_distance_mm(), eye.profile->min_radius_mm(), eye.profile->max_radius_mm(),
                report.eyes[e].globe_azimuthal_spread_mm, worst_outside);
    EXPECT_LE(worst_outside, 1e-4f);
    EXPECT_GT(eye.apex_distance_mm(), eye.radius_mm + 2.f);  // the corneal bulge (17.9 vs 15.2 mm)
    EXPECT_NEAR(eye.profile->radius_mm.back(), eye.radius_mm, 0.15f);  // the posterior pole is on the fitted sphere
    EXPECT_LT(eye.surface_relief_mm(), 3.5f);
  }
}
