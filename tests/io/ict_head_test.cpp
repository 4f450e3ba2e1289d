// The ICT-FaceKit neutral head (shared assets, centimetres): the OBJ reader keeps
// its 26,719 vertices numbered as the file, names its material parts, loads fast,
// and eyeball detection finds both globes where the kit's README says they are.
// Skips when ../shared is absent. The README's vertex ranges are used here only,
// to check; detection never sees them.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>

#include "palpebra/geometry/sphere_fit.hpp"
#include "palpebra/head/eyeball_detection.hpp"
#include "palpebra/io/mesh_file.hpp"

namespace palpebra {
namespace {

const std::filesystem::path kIct = std::filesystem::path(PALPEBRA_SOURCE_DIR) / "assets/heads/ict-facekit.glb";

class IctHead : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!std::filesystem::exists(kIct)) return;
    const auto t0 = std::chrono::steady_clock::now();
    auto m = io::load_mesh(kIct);
    load_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (m.ok()) mesh = new Mesh(std::move(m).value());
    else error = m.error().message;
  }
  static void TearDownTestSuite() {
    delete mesh;
    mesh = nullptr;
  }
  void SetUp() override {
    if (!std::filesystem::exists(kIct)) GTEST_SKIP() << "ICT-FaceKit head not found at " << kIct << " (the shipped head is missing)";
    ASSERT_NE(mesh, nullptr) << error;
  }
  static SphereFit fit_range(uint32_t first, uint32_t last) {
    std::vector<Vec3> pts(mesh->positions.begin() + first, mesh->positions.begin() + last + 1);
    return fit_sphere(pts);
  }
  static inline Mesh* mesh = nullptr;
  static inline std::string error;
  static inline double load_seconds = 0;
};

TEST_F(IctHead, LoadsAllVerticesNumberedAsTheFileWithItsMaterialParts) {
  EXPECT_EQ(mesh->vertex_count(), 26719u);
  EXPECT_EQ(error_message(validate_mesh(*mesh)), "");
  for (const char* name : {"M_Face", "M_BackHead", "M_ScleraLeft", "M_IrisLeft", "M_ScleraRight", "M_IrisRight",
                           "M_EyeLashes", "M_LacrimalFluid", "M_EyeOcclusion"})
    EXPECT_GE(mesh->find_part(name), 0) << name;
  EXPECT_EQ(mesh->parts[mesh->find_part("M_ScleraLeft")].kind, PartKind::sclera);
  EXPECT_EQ(mesh->parts[mesh->find_part("M_IrisRight")].kind, PartKind::iris);
  EXPECT_EQ(mesh->parts[mesh->find_part("M_Face")].kind, PartKind::skin);
  EXPECT_EQ(mesh->parts[mesh->find_part("M_EyeLashes")].kind, PartKind::lashes);
  // The left sclera is exactly the README's first half of the left eyeball range.
  auto sclera = mesh->vertices_of_part(static_cast<uint16_t>(mesh->find_part("M_ScleraLeft")));
  EXPECT_EQ(sclera.front(), 21451u);
  // The kit's centimetres, shipped as metres, became millimetres: the head is about 200 mm tall.
  float lo = 1e9f, hi = -1e9f;
  for (const Vec3& p : mesh->positions) lo = std::min(lo, p.y()), hi = std::max(hi, p.y());
  EXPECT_GT(hi - lo, 150.0f);
  EXPECT_LT(hi - lo, 400.0f);
}

TEST_F(IctHead, LoadsInWellUnderASecond) { EXPECT_LT(load_seconds, 1.0) << "the 3 MB shipped .glb took " << load_seconds << " s"; }

TEST_F(IctHead, DetectsBothEyeballsAtTheKitsEyeballRanges) {
  auto eyes = detect_eyeballs(*mesh);
  ASSERT_TRUE(eyes.ok()) << eyes.error().message;
  const Eyeball& left = (*eyes)[0];
  const Eyeball& right = (*eyes)[1];
  EXPECT_EQ(left.side, Side::left);
  EXPECT_EQ(right.side, Side::right);
  // The reference centre: a sphere fit to the posterior sclera, computed here
  // from the kit's part names (detection never sees them). The eye turns about
  // the centre of its scleral sphere, behind the corneal bulge; a fit to the
  // whole eyeball (README: left 21451-23020, right 23021-24590, sclera + iris)
  // is pulled 1.2-1.6 mm toward the cornea, so the sclera vertices behind the
  // plane through that whole fit's centre, normal to the direction of the iris
  // shell's centroid, are fitted.
  auto posterior_sclera_fit = [&](const char* sclera_part, const char* iris_part, uint32_t first, uint32_t last) {
    const SphereFit whole = fit_range(first, last);
    Vec3 iris_centroid = Vec3::Zero();
    const auto iris = mesh->vertices_of_part(static_cast<uint16_t>(mesh->find_part(iris_part)));
    for (uint32_t v : iris) iris_centroid += mesh->positions[v];
    iris_centroid /= float(iris.size());
    const Vec3 axis = (iris_centroid - whole.centre).normalized();
    std::vector<Vec3> back;
    for (uint32_t v : mesh->vertices_of_part(static_cast<uint16_t>(mesh->find_part(sclera_part))))
      if ((mesh->positions[v] - whole.centre).dot(axis) < 0) back.push_back(mesh->positions[v]);
    const SphereFit f = fit_sphere(back);
    std::printf("[ICT %s] whole eyeball fit r %.2f mm (rms %.2f); posterior sclera r %.2f mm (rms %.2f), %.2f mm behind it\n",
                sclera_part, whole.radius, whole.rms_residual, f.radius, f.rms_residual,
                -(f.centre - whole.centre).dot(axis));
    return f;
  };
  const SphereFit l = posterior_sclera_fit("M_ScleraLeft", "M_IrisLeft", 21451, 23020);
  const SphereFit r = posterior_sclera_fit("M_ScleraRight", "M_IrisRight", 23021, 24590);
  EXPECT_LT(l.rms_residual, 0.2f);  // the posterior sclera is a sphere
  EXPECT_LT((left.centre - l.centre).norm(), 0.5f);
  EXPECT_LT((right.centre - r.centre).norm(), 0.5f);
  EXPECT_NEAR(left.radius_mm, l.radius, 0.3f);
  EXPECT_NEAR(right.radius_mm, r.radius, 0.3f);
  EXPECT_GT(left.centre.x(), 0.0f);  // +X is the head's own left
  EXPECT_NEAR((left.centre - right.centre).norm(), 62.3f, 4.0f);  // interpupillary distance ~ 60 mm
  // Exactly the kit's eyeball vertices move with each globe (not the tear film,
  // blend or occlusion meshes that wrap the front of the eye).
  std::vector<uint32_t> want_left, want_right;
  for (uint32_t v = 21451; v <= 23020; ++v) want_left.push_back(v);
  for (uint32_t v = 23021; v <= 24590; ++v) want_right.push_back(v);
  EXPECT_EQ(left.vertices, want_left);
  EXPECT_EQ(right.vertices, want_right);
  // The eyes look forward (+Z) and up is +Y, orthogonal to the line of sight.
  for (const Eyeball* e : {&left, &right}) {
    EXPECT_GT(e->primary_direction.z(), 0.97f);
    EXPECT_NEAR(e->primary_direction.norm(), 1.0f, 1e-5f);
    EXPECT_NEAR(e->up.dot(e->primary_direction), 0.0f, 1e-5f);
    EXPECT_GT(e->up.y(), 0.97f);
    EXPECT_GT(e->radius_mm, 10.0f);
    EXPECT_LT(e->radius_mm, 17.0f);
  }
}

TEST_F(IctHead, GlbRoundTripKeepsVertexNumberingAndParts) {
  const auto dir = std::filesystem::path(PALPEBRA_BINARY_DIR) / "test-tmp" / "ict_glb";
  std::filesystem::create_directories(dir);
  ASSERT_TRUE(io::save_mesh(*mesh, dir / "ict.glb").ok());
  auto back = io::load_mesh(dir / "ict.glb");
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(back.ok()) << back.error().message;
  ASSERT_EQ(back->vertex_count(), mesh->vertex_count());
  float worst = 0;
  for (size_t v = 0; v < mesh->vertex_count(); ++v) worst = std::max(worst, (back->positions[v] - mesh->positions[v]).norm());
  EXPECT_LT(worst, 1e-5f);
  EXPECT_EQ(back->parts.size(), mesh->parts.size());
}

}  // namespace
}  // namespace palpebra
