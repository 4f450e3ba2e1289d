// Issue #7, "which part is what ... geometry when [the file has no names]": a
// head whose parts carry no names (one part, kind other, name "" or "default")
// is classified by geometry (part_classification.hpp) and rigged as its named
// self: the same eyes (centres within 0.1 mm), the same lid margins (95 % of
// the vertices), the lashes bound; tear-line and occlusion meshes are not
// mistaken for the skin's lid opening.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <set>

#include "ict_head.hpp"
#include "palpebra/auto_rig/auto_rig.hpp"
#include "palpebra/builtin_head/builtin_head.hpp"
#include "palpebra/auto_rig/eyeball_detection.hpp"
#include "palpebra/auto_rig/part_classification.hpp"

using namespace palpebra;

namespace {

// The mesh with every name and kind stripped: one part of kind other.
Mesh unnamed(const Mesh& m, const char* name) {
  Mesh out = m;
  out.parts.assign(1, Part{name, PartKind::other});
  out.triangle_part.assign(out.triangles.size(), 0);
  return out;
}

double overlap(const std::vector<uint32_t>& truth, const std::vector<uint32_t>& found) {
  const std::set<uint32_t> f(found.begin(), found.end());
  size_t hit = 0;
  for (uint32_t v : truth) hit += f.count(v);
  return truth.empty() ? 0.0 : double(hit) / double(truth.size());
}

void expect_same_eyes_and_margins(const HeadRig& truth, const HeadRig& found, const std::string& what) {
  for (int e = 0; e < 2; ++e) {
    const EyeRig& t = truth.eyes[e];
    const EyeRig& f = found.eyes[e];
    EXPECT_LT((t.eyeball.centre - f.eyeball.centre).norm(), 0.1f) << what << " eye " << e;
    EXPECT_NEAR(f.eyeball.radius_mm, t.eyeball.radius_mm, 0.1f) << what << " eye " << e;
    EXPECT_GE(overlap(t.upper_margin, f.upper_margin), 0.95) << what << " upper margin, eye " << e;
    EXPECT_GE(overlap(t.lower_margin, f.lower_margin), 0.95) << what << " lower margin, eye " << e;
    EXPECT_GE(overlap(f.upper_margin, t.upper_margin), 0.95) << what << " no extra upper margin vertices, eye " << e;
    EXPECT_GE(overlap(f.lower_margin, t.lower_margin), 0.95) << what << " no extra lower margin vertices, eye " << e;
  }
}

}  // namespace

// Built-in head without names: the eyeball is all four pieces (the sclera shell
// and the round iris cone, pupil disc and corneal cap in front of it, found by
// geometry), and the margins are the generator's posterior rows, not the
// cornea's rim.
TEST(AutoRigUnnamed, BuiltinHeadWithoutNamesMatchesTheGroundTruth) {
  const Head h = make_builtin_head();
  for (const char* name : {"", "default"}) {
    const Mesh m = unnamed(h.mesh, name);
    RigReport report;
    auto rig = auto_rig(m, &report);
    ASSERT_TRUE(rig.ok()) << rig.error().message;
    expect_same_eyes_and_margins(h.rig, *rig, std::string("builtin, part '") + name + "'");
    for (int e = 0; e < 2; ++e) {
      EXPECT_EQ(rig->eyes[e].eyeball.vertices, h.rig.eyes[e].eyeball.vertices) << "eye " << e;
      EXPECT_EQ(rig->eyes[e].upper_margin.size(), h.rig.eyes[e].upper_margin.size());
      EXPECT_EQ(rig->eyes[e].lower_margin.size(), h.rig.eyes[e].lower_margin.size());
      EXPECT_FALSE(report.eyes[e].lid_opening_closed_skin) << "the built-in skin has a hole at each eye";
    }
  }
}

// Classification of the unnamed built-in head: one skin, the eye pieces by
// their shapes (the outer shell the sclera, the narrow disc the pupil, the cap
// beyond the sphere the cornea, the cone the iris).
TEST(AutoRigUnnamed, BuiltinHeadPiecesAreClassifiedByShape) {
  const Head h = make_builtin_head();
  const Mesh m = unnamed(h.mesh, "");
  auto eyes = detect_eyeballs(m);
  ASSERT_TRUE(eyes.ok()) << eyes.error().message;
  const Mesh c = classify_parts_by_geometry(m, *eyes);
  ASSERT_TRUE(has_named_skin(c));
  for (size_t f = 0; f < h.mesh.triangle_count(); ++f) {
    const PartKind truth = h.mesh.parts[h.mesh.part_of(f)].kind;
    const PartKind found = c.parts[c.part_of(f)].kind;
    ASSERT_EQ(part_kind_name(found), std::string(part_kind_name(truth))) << "triangle " << f;
  }
}

// ICT-FaceKit without names: the scan's face, back of the head and eye sockets
// are one closed surface (the sockets cup inside the globes behind the lids),
// so the lid opening is found by the closed-skin rule (lid_opening_detection.hpp):
// on the face, never on the tear film, occlusion or blend meshes lying on the
// globe (before, the opening was taken from those, vertex 24737...). The seam
// the names give (M_Face / M_BackHead) has no geometric mark (no crease: 6°
// between its faces, as around it; the face curls under the lid edge with the
// socket's clearance), so the loop found is the lid's rim, where the face turns
// to face the globe, 1-2 rows in front of the seam: each margin vertex within
// 4 mm of the named margin, 2 mm on average, and the arcs hold about as many
// vertices (the 95 % vertex match of the named rig is not reached). The eyes are
// the named rig's (centres within 0.1 mm, the same vertices), and the 12 lash
// strips are lashes, bound to this eye's margin.
TEST(AutoRigUnnamed, IctWithoutNamesIsRiggedOnTheSkinWithTheLashesBound) {
  if (!std::filesystem::exists(test::kIctHead))
    GTEST_SKIP() << "ICT-FaceKit head not found at " << test::kIctHead << " (the shipped head is missing)";
  const Head* named = test::rigged_ict_head();
  ASSERT_NE(named, nullptr);
  const Mesh m = unnamed(named->mesh, "");
  RigReport report;
  auto rig = auto_rig(m, &report);
  ASSERT_TRUE(rig.ok()) << rig.error().message;
  for (int e = 0; e < 2; ++e) {
    const EyeRig& eye = rig->eyes[e];
    const EyeRig& truth = named->rig.eyes[e];
    EXPECT_LT((eye.eyeball.centre - truth.eyeball.centre).norm(), 0.1f) << "eye " << e;
    EXPECT_NEAR(eye.eyeball.radius_mm, truth.eyeball.radius_mm, 0.1f) << "eye " << e;
    EXPECT_EQ(eye.eyeball.vertices, truth.eyeball.vertices) << "eye " << e;
    EXPECT_TRUE(report.eyes[e].lid_opening_closed_skin) << "eye " << e;
    // The margins: on the face (vertices 0..9408 in the kit), near the named ones.
    std::vector<uint32_t> named_loop = truth.upper_margin;
    named_loop.insert(named_loop.end(), truth.lower_margin.begin(), truth.lower_margin.end());
    float worst = 0, mean = 0;
    for (const auto* arc : {&eye.upper_margin, &eye.lower_margin})
      for (uint32_t v : *arc) {
        EXPECT_LE(v, 9408u) << "margin vertex " << v << " is not on the face";
        float nearest = 1e9f;
        for (uint32_t w : named_loop) nearest = std::min(nearest, (m.positions[v] - m.positions[w]).norm());
        worst = std::max(worst, nearest);
        mean += nearest;
      }
    mean /= float(eye.upper_margin.size() + eye.lower_margin.size());
    std::printf("[ICT unnamed, %s eye] margins %zu + %zu vertices (named %zu + %zu), at most %.2f mm from the named "
                "margin (mean %.2f); upper overlap %.2f, lower %.2f\n",
                side_name(eye.eyeball.side), eye.upper_margin.size(), eye.lower_margin.size(), truth.upper_margin.size(),
                truth.lower_margin.size(), worst, mean, overlap(truth.upper_margin, eye.upper_margin),
                overlap(truth.lower_margin, eye.lower_margin));
    EXPECT_LT(worst, 4.f) << "eye " << e;
    EXPECT_LT(mean, 2.f) << "eye " << e;
    const size_t n = eye.upper_margin.size() + eye.lower_margin.size(), n_named = named_loop.size();
    EXPECT_GT(n, n_named * 8 / 10);
    EXPECT_LT(n, n_named * 12 / 10);
    // Upper above lower; the medial canthus nearer the midline.
    EXPECT_GT(m.positions[eye.upper_margin[eye.upper_margin.size() / 2]].y(),
              m.positions[eye.lower_margin[eye.lower_margin.size() / 2]].y() + 5.f);
    EXPECT_LT(std::abs(m.positions[eye.medial_canthus()].x()), std::abs(m.positions[eye.lateral_canthus()].x()));
    // Lashes (684 vertices per side in the kit, from vertex 25351) follow this eye's margins.
    size_t lashes = 0;
    for (auto [v, margin] : eye.attached) {
      if (v >= 25351) ++lashes;
      const bool on_margin =
          std::find(eye.upper_margin.begin(), eye.upper_margin.end(), margin) != eye.upper_margin.end() ||
          std::find(eye.lower_margin.begin(), eye.lower_margin.end(), margin) != eye.lower_margin.end();
      EXPECT_TRUE(on_margin);
    }
    EXPECT_EQ(lashes, 684u) << "eye " << e;
    EXPECT_EQ(eye.attached.size(), truth.attached.size()) << "eye " << e << ": lashes, tear film, occlusion, blend";
  }
}

// The kit's pieces by geometry: face (vertex 0) skin, lash strips (25351..)
// lashes, lacrimal fluid (24591..) and occlusion (25047..) lid attachments,
// teeth (17039..) and gums (14062) neither skin nor lashes.
TEST(AutoRigUnnamed, IctPiecesAreClassifiedByGeometry) {
  if (!std::filesystem::exists(test::kIctHead))
    GTEST_SKIP() << "ICT-FaceKit head not found at " << test::kIctHead << " (the shipped head is missing)";
  const Head* named = test::rigged_ict_head();
  ASSERT_NE(named, nullptr);
  const Mesh m = unnamed(named->mesh, "");
  auto eyes = detect_eyeballs(m);
  ASSERT_TRUE(eyes.ok()) << eyes.error().message;
  const Mesh c = classify_parts_by_geometry(m, *eyes);
  std::vector<const Part*> part_of_vertex(c.vertex_count(), nullptr);
  for (size_t f = 0; f < c.triangle_count(); ++f)
    for (uint32_t v : c.triangles[f]) part_of_vertex[v] = &c.parts[c.part_of(f)];
  auto kind = [&](uint32_t v) { return part_kind_name(part_of_vertex[v]->kind); };
  EXPECT_STREQ(kind(0), "skin");
  EXPECT_STREQ(kind(13300), "skin");  // the left eye socket, joined to the face
  EXPECT_STREQ(kind(21451), "sclera");
  EXPECT_STREQ(kind(22221), "iris");
  for (uint32_t v = 25351; v < 26719; ++v) ASSERT_STREQ(kind(v), "lashes") << v;
  for (uint32_t v : {24591u, 24795u, 25047u, 25199u}) EXPECT_EQ(part_of_vertex[v]->name, kLidAttachmentPartName) << v;
  for (uint32_t v : {14062u, 17039u, 20000u}) {
    EXPECT_STREQ(kind(v), "other") << v;
    EXPECT_NE(part_of_vertex[v]->name, kLidAttachmentPartName) << v;
  }
}

// A head whose names give the skin but not the lashes (the lash strips in a
// part called "default"): geometry still finds the strips and binds them.
TEST(AutoRigUnnamed, IctWithUnnamedLashesNextToANamedFaceBindsThem) {
  if (!std::filesystem::exists(test::kIctHead))
    GTEST_SKIP() << "ICT-FaceKit head not found at " << test::kIctHead << " (the shipped head is missing)";
  const Head* named = test::rigged_ict_head();
  ASSERT_NE(named, nullptr);
  Mesh m = named->mesh;
  const int lashes = m.find_part("M_EyeLashes");
  ASSERT_GE(lashes, 0);
  m.parts[size_t(lashes)] = Part{"default", PartKind::other};
  auto rig = auto_rig(m);
  ASSERT_TRUE(rig.ok()) << rig.error().message;
  for (int e = 0; e < 2; ++e) {
    EXPECT_EQ(rig->eyes[e].upper_margin, named->rig.eyes[e].upper_margin);
    EXPECT_EQ(rig->eyes[e].lower_margin, named->rig.eyes[e].lower_margin);
    size_t bound = 0;
    for (auto [v, margin] : rig->eyes[e].attached) bound += v >= 25351 ? 1 : 0;
    EXPECT_EQ(bound, 684u) << "eye " << e;
  }
}

// Geometry, not the head frame, classifies the parts: the unnamed built-in head
// moved and turned by 20° about a skew axis is rigged as the generator says.
TEST(AutoRigUnnamed, BuiltinHeadWithoutNamesTurned20DegreesMatchesTheGroundTruth) {
  const Head h = make_builtin_head();
  const Eigen::Affine3f T =
      Eigen::Translation3f(40, -25, 130) * Eigen::AngleAxisf(float(deg_to_rad(20)), Vec3(1, 1, 1).normalized());
  Mesh m = unnamed(h.mesh, "default");
  for (Vec3& p : m.positions) p = T * p;
  compute_normals(m);
  auto rig = auto_rig(m);
  ASSERT_TRUE(rig.ok()) << rig.error().message;
  for (int e = 0; e < 2; ++e) {
    const EyeRig& t = h.rig.eyes[e];
    const EyeRig& f = rig->eyes[e];
    EXPECT_LT((T * t.eyeball.centre - f.eyeball.centre).norm(), 0.1f) << "eye " << e;
    EXPECT_EQ(f.eyeball.vertices, t.eyeball.vertices) << "eye " << e;
    EXPECT_GE(overlap(t.upper_margin, f.upper_margin), 0.95) << "eye " << e;
    EXPECT_GE(overlap(t.lower_margin, f.lower_margin), 0.95) << "eye " << e;
  }
}
