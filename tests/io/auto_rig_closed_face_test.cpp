// Issue #7, the lid opening "or, if the face is closed there, the skin nearest
// the cornea": the built-in head with each eye's skin hole (the conjunctival
// rim under the lids) filled by a triangle fan is still rigged with the
// generator's margins, found as the rim of the skin that faces away from the
// globe (lid_opening_detection.hpp), and the report marks that detection as
// the less certain closed-skin fallback.
#include <gtest/gtest.h>

#include <set>

#include "palpebra/geometry/topology.hpp"
#include "palpebra/auto_rig/auto_rig.hpp"
#include "palpebra/builtin_head/builtin_head.hpp"

using namespace palpebra;

namespace {

double overlap(const std::vector<uint32_t>& truth, const std::vector<uint32_t>& found) {
  const std::set<uint32_t> f(found.begin(), found.end());
  size_t hit = 0;
  for (uint32_t v : truth) hit += f.count(v);
  return truth.empty() ? 0.0 : double(hit) / double(truth.size());
}

// Fills every skin boundary loop lying within 20 mm of an eye centre with a fan
// from a new vertex at the loop's centroid, wound against the loop
// (boundary_loops follows the triangles' winding), so the closed skin stays
// consistently oriented.
Mesh close_eye_holes(const Head& h, size_t* filled) {
  Mesh m = h.mesh;
  const uint16_t skin = uint16_t(m.find_part("skin"));
  const std::array<uint16_t, 1> parts{skin};
  *filled = 0;
  for (const auto& loop : boundary_loops(h.mesh, parts)) {
    bool near_eye = false;
    for (const EyeRig& e : h.rig.eyes) near_eye = near_eye || (m.positions[loop[0]] - e.eyeball.centre).norm() < 20.f;
    if (!near_eye) continue;
    Vec3 centroid = Vec3::Zero();
    for (uint32_t v : loop) centroid += m.positions[v];
    m.positions.push_back(centroid / float(loop.size()));
    if (!m.uvs.empty()) m.uvs.push_back(m.uvs[loop[0]]);
    const uint32_t c = uint32_t(m.positions.size() - 1);
    for (size_t k = 0; k < loop.size(); ++k) {
      m.triangles.push_back({c, loop[(k + 1) % loop.size()], loop[k]});
      m.triangle_part.push_back(skin);
    }
    ++*filled;
  }
  compute_normals(m);
  return m;
}

}  // namespace

TEST(AutoRigClosedFace, FilledEyeHolesGiveTheGeneratorsMarginsAtLowerConfidence) {
  const Head h = make_builtin_head();
  size_t filled = 0;
  const Mesh closed = close_eye_holes(h, &filled);
  ASSERT_EQ(filled, 2u) << "the built-in skin is open at the two conjunctival rims";
  {
    const std::array<uint16_t, 1> parts{uint16_t(closed.find_part("skin"))};
    for (const auto& loop : boundary_loops(closed, parts))
      for (const EyeRig& e : h.rig.eyes)
        ASSERT_GT((closed.positions[loop[0]] - e.eyeball.centre).norm(), 20.f) << "an eye hole is still open";
  }
  RigReport report, open_report;
  auto rig = auto_rig(closed, &report);
  ASSERT_TRUE(rig.ok()) << rig.error().message;
  ASSERT_TRUE(auto_rig(h.mesh, &open_report).ok());
  for (int e = 0; e < 2; ++e) {
    const EyeRig& t = h.rig.eyes[e];
    const EyeRig& f = rig->eyes[e];
    EXPECT_LT((t.eyeball.centre - f.eyeball.centre).norm(), 0.1f);
    EXPECT_GE(overlap(t.upper_margin, f.upper_margin), 0.95) << "upper margin, eye " << e;
    EXPECT_GE(overlap(t.lower_margin, f.lower_margin), 0.95) << "lower margin, eye " << e;
    EXPECT_GE(overlap(f.upper_margin, t.upper_margin), 0.95) << "no extra upper margin vertices, eye " << e;
    EXPECT_GE(overlap(f.lower_margin, t.lower_margin), 0.95) << "no extra lower margin vertices, eye " << e;
    EXPECT_TRUE(report.eyes[e].lid_opening_closed_skin);
    EXPECT_FALSE(open_report.eyes[e].lid_opening_closed_skin);
    EXPECT_LT(report.eyes[e].lid_confidence, open_report.eyes[e].lid_confidence) << "the fallback is less certain";
  }
}
