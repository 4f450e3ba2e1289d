// Issue #7, "--report ... with a confidence for each part": the RigReport's
// confidences (auto_rig.hpp) rank a correct rig above a broken or guessed one.
// The globe score is made of what measures a good eye (posterior sclera on its
// sphere, iris/cornea found, two eyes alike and mirror-placed, plausibly
// spaced), so an eye whose line of sight had to be assumed, or a mismatched
// pair, scores lower than the correct eye; every part class gets a confidence.
#include <gtest/gtest.h>

#include <filesystem>

#include "ict_head.hpp"
#include "io_test_support.hpp"
#include "palpebra/auto_rig/auto_rig.hpp"
#include "palpebra/builtin_head/builtin_head.hpp"

using namespace palpebra;

namespace {

Result<HeadRig> rig_with_report(const Mesh& m, RigReport& r) { return auto_rig(m, &r); }

// The mesh with only the sclera of each eye (iris, cornea and pupil removed).
Mesh sclera_only(const Mesh& m) {
  return test::keep_triangles(m, [&](size_t f) {
    const PartKind k = m.parts[m.part_of(f)].kind;
    return k != PartKind::iris && k != PartKind::cornea && k != PartKind::pupil;
  });
}

const RigReport::PartClass* part_class(const RigReport& r, const std::string& name) {
  for (const auto& p : r.parts)
    if (p.name == name) return &p;
  return nullptr;
}

}  // namespace

TEST(AutoRigConfidence, BuiltinHeadScoresHighAndEveryPartClassHasOne) {
  const Head h = make_builtin_head();
  RigReport r;
  ASSERT_TRUE(rig_with_report(h.mesh, r).ok());
  EXPECT_NEAR(r.pairing_confidence, 1.f, 1e-3f);  // exact mirror images
  for (const auto& e : r.eyes) {
    EXPECT_TRUE(e.front_found);
    EXPECT_LT(e.posterior_rms_mm, 0.01f);
    EXPECT_GT(e.globe_confidence, 0.95f);
    EXPECT_GT(e.lid_confidence, 0.9f);
    EXPECT_EQ(e.attached_confidence, -1.f) << "the built-in head has no lashes: nothing to bind";
  }
  for (const char* name : {"skin", "eyeballs", "lashes", "lid attachments", "teeth", "other"})
    ASSERT_NE(part_class(r, name), nullptr) << name;
  EXPECT_GT(part_class(r, "skin")->confidence, 0.9f);
  EXPECT_GT(part_class(r, "eyeballs")->confidence, 0.95f);
  EXPECT_EQ(part_class(r, "lashes")->confidence, -1.f);
}

// Broken or guessed rigs rank below the correct one.
TEST(AutoRigConfidence, AssumedLineOfSightAndMismatchedEyesScoreLower) {
  const Head h = make_builtin_head();
  RigReport good, bare, odd;
  ASSERT_TRUE(rig_with_report(h.mesh, good).ok());
  // Only the scleras: the line of sight is assumed (+Z), not found.
  ASSERT_TRUE(rig_with_report(sclera_only(h.mesh), bare).ok());
  for (int e = 0; e < 2; ++e) {
    EXPECT_FALSE(bare.eyes[e].front_found);
    EXPECT_LE(bare.eyes[e].globe_confidence, 0.5f * good.eyes[e].globe_confidence + 1e-4f);
  }
  // The right globe 15 % larger than the left: not a plausible pair.
  Mesh scaled = h.mesh;
  const Vec3 c = h.rig.eyes[1].eyeball.centre;
  for (uint32_t v : h.rig.eyes[1].eyeball.vertices) scaled.positions[v] = c + 1.15f * (scaled.positions[v] - c);
  auto rig = rig_with_report(scaled, odd);
  ASSERT_TRUE(rig.ok()) << rig.error().message;
  EXPECT_LT(odd.pairing_confidence, 0.1f);
  for (int e = 0; e < 2; ++e) EXPECT_LT(odd.eyes[e].globe_confidence, good.eyes[e].globe_confidence - 0.5f);
}

// ICT: the correct eye scores well (before: 0.35, below broken rigs' 0.54 and
// 1.00); without its iris shells it scores lower; rigged without names (the
// closed-skin fallback) its lid opening scores lower than with them.
TEST(AutoRigConfidence, IctCorrectEyeRanksAboveGuessedOnes) {
  if (!std::filesystem::exists(test::kIctHead))
    GTEST_SKIP() << "ICT-FaceKit head not found at " << test::kIctHead << " (the shipped head is missing)";
  const Head* ict = test::rigged_ict_head();
  ASSERT_NE(ict, nullptr);
  RigReport good, bare, unnamed;
  ASSERT_TRUE(rig_with_report(ict->mesh, good).ok());
  ASSERT_TRUE(rig_with_report(sclera_only(ict->mesh), bare).ok());
  Mesh stripped = ict->mesh;
  stripped.parts.assign(1, Part{"", PartKind::other});
  stripped.triangle_part.assign(stripped.triangles.size(), 0);
  ASSERT_TRUE(rig_with_report(stripped, unnamed).ok());
  for (int e = 0; e < 2; ++e) {
    EXPECT_GT(good.eyes[e].globe_confidence, 0.8f);
    EXPECT_LT(good.eyes[e].posterior_rms_mm, 0.02f * ict->rig.eyes[e].eyeball.radius_mm);
    EXPECT_LT(bare.eyes[e].globe_confidence, good.eyes[e].globe_confidence);
    EXPECT_GT(good.eyes[e].lid_confidence, 0.7f);
    EXPECT_TRUE(unnamed.eyes[e].lid_opening_closed_skin);
    EXPECT_LT(unnamed.eyes[e].lid_confidence, good.eyes[e].lid_confidence);
    EXPECT_EQ(good.eyes[e].attached_confidence, 1.f);
    EXPECT_EQ(unnamed.eyes[e].attached_confidence, 1.f);
  }
  EXPECT_FALSE(part_class(good, "teeth")->by_geometry);
  EXPECT_EQ(part_class(good, "teeth")->confidence, 1.f);  // clear of both eyes
  EXPECT_TRUE(part_class(unnamed, "skin")->by_geometry);
  EXPECT_EQ(part_class(unnamed, "lashes")->vertices, 2u * 684u);
}
