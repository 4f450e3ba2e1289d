// Issue #17, item 5: eyes modelled as a front cap. Character-creator and game
// heads often model each eye as a sphere cut behind its equator, or as a set
// of open shells (cornea, sclera). The auto-rig accepts them
// (eyeball_detection.hpp: a shell is a whole sphere or a front cap reaching
// 80° or more from its axis all round) and finds the same globe: the built-in
// head with its scleras cut at the equator and 2, 4 and 8 mm behind it, with
// names and without, gives the generator's eye centres within 0.05 mm and
// radii within 0.05 mm (the cut sclera is an exact sphere, so any error is the
// fit's), the same lid margins, and lids that pose: the palpebra method keeps
// them out of the globe (clearance ≥ 0) over gaze and blink.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

#include "palpebra/auto_rig/auto_rig.hpp"
#include "palpebra/builtin_head/builtin_head.hpp"
#include "palpebra/lids/eyelid_engine.hpp"
#include "palpebra/lids/lid_measurements.hpp"

using namespace palpebra;

namespace {

// A head whose eyeball triangles with a vertex more than `behind_mm` behind
// the eye's centre (along its line of sight) are removed, with the vertices no
// triangle uses any more; `drop` removes whole eye parts by kind too. The rig
// is the generator's, renumbered.
Head cut_eyes(const Head& h, float behind_mm, std::set<PartKind> drop = {}) {
  const Mesh& m = h.mesh;
  std::vector<char> eye_of(m.vertex_count(), -1);
  for (int e = 0; e < 2; ++e)
    for (uint32_t v : h.rig.eyes[e].eyeball.vertices) eye_of[v] = char(e);
  Mesh out = m;
  out.triangles.clear();
  out.triangle_part.clear();
  std::vector<char> used(m.vertex_count(), 0);
  for (size_t f = 0; f < m.triangle_count(); ++f) {
    const Triangle& t = m.triangles[f];
    bool keep = true;
    if (eye_of[t[0]] >= 0) {
      const Eyeball& eb = h.rig.eyes[size_t(eye_of[t[0]])].eyeball;
      for (uint32_t v : t) keep = keep && (m.positions[v] - eb.centre).dot(eb.primary_direction) >= -behind_mm;
      keep = keep && !drop.count(m.parts[m.part_of(f)].kind);
    }
    if (!keep) continue;
    out.triangles.push_back(t);
    out.triangle_part.push_back(m.part_of(f));
    for (uint32_t v : t) used[v] = 1;
  }
  std::vector<uint32_t> index(m.vertex_count(), UINT32_MAX);
  out.positions.clear();
  out.uvs.clear();
  out.normals.clear();
  for (uint32_t v = 0; v < m.vertex_count(); ++v)
    if (used[v]) {
      index[v] = uint32_t(out.positions.size());
      out.positions.push_back(m.positions[v]);
      if (!m.uvs.empty()) out.uvs.push_back(m.uvs[v]);
      if (!m.normals.empty()) out.normals.push_back(m.normals[v]);
    }
  for (Triangle& t : out.triangles)
    for (uint32_t& v : t) v = index[v];
  Head r{std::move(out), h.rig};
  for (EyeRig& e : r.rig.eyes) {
    auto renumber = [&](std::vector<uint32_t>& vs) {
      std::vector<uint32_t> kept;
      for (uint32_t v : vs)
        if (index[v] != UINT32_MAX) kept.push_back(index[v]);
      vs = kept;
    };
    renumber(e.eyeball.vertices);
    renumber(e.upper_margin);
    renumber(e.lower_margin);
    renumber(e.upper_crease);
  }
  return r;
}

Mesh unnamed(const Mesh& m) {
  Mesh out = m;
  out.parts.assign(1, Part{"", PartKind::other});
  out.triangle_part.assign(out.triangles.size(), 0);
  return out;
}

double overlap(const std::vector<uint32_t>& truth, const std::vector<uint32_t>& found) {
  const std::set<uint32_t> f(found.begin(), found.end());
  size_t hit = 0;
  for (uint32_t v : truth) hit += f.count(v);
  return truth.empty() ? 0.0 : double(hit) / double(truth.size());
}

// The rig of `cut` finds the generator's globes and margins; with `pose`, the
// palpebra lids pose over a gaze × blink grid and stay out of the globe.
void expect_same_globes(const Head& cut, const std::string& what, bool pose) {
  for (bool names : {true, false}) {
    if (!names && pose) continue;  // posing the named rig is enough
    Head h{names ? cut.mesh : unnamed(cut.mesh), {}};
    RigReport report;
    auto rig = auto_rig(h.mesh, &report);
    ASSERT_TRUE(rig.ok()) << what << (names ? "" : ", unnamed") << ": " << rig.error().message;
    h.rig = *rig;
    for (int e = 0; e < 2; ++e) {
      const Eyeball& t = cut.rig.eyes[e].eyeball;
      const Eyeball& f = rig->eyes[e].eyeball;
      const std::string at = what + (names ? "" : ", unnamed") + ", eye " + std::to_string(e);
      EXPECT_LT((t.centre - f.centre).norm(), 0.05f) << at;
      EXPECT_NEAR(f.radius_mm, t.radius_mm, 0.05f) << at;
      EXPECT_EQ(f.vertices, t.vertices) << at << ": every piece of the eye, nothing else";
      EXPECT_GE(overlap(cut.rig.eyes[e].upper_margin, rig->eyes[e].upper_margin), 0.95) << at;
      EXPECT_GE(overlap(cut.rig.eyes[e].lower_margin, rig->eyes[e].lower_margin), 0.95) << at;
    }
    if (!pose) continue;
    auto engine = EyelidEngine::create(h, LidMethod::palpebra);
    ASSERT_TRUE(engine.ok()) << what << ": " << engine.error().message;
    Mesh out = h.mesh;
    for (int e = 0; e < 2; ++e) {
      const std::vector<uint32_t> clearance = clearance_vertices(h.mesh, h.rig.eyes[e]);
      for (double yaw : {-25.0, 0.0, 25.0})
        for (double pitch : {-30.0, 0.0, 25.0})
          for (double blink : {0.0, 1.0}) {
            LidState s;
            s.gaze = Gaze::both(yaw, pitch);
            s.blink = {blink, blink};
            engine->pose(s, out);
            const EyeMeasurement m = measure_eye(h.mesh, out, h.rig.eyes[e], s.gaze.eye[e], clearance);
            EXPECT_GE(m.min_clearance_mm, 0.0) << what << " eye " << e << " yaw " << yaw << " pitch " << pitch
                                               << " blink " << blink;
            if (blink == 0 && yaw == 0 && pitch == 0) {
              EXPECT_GT(m.aperture_mm, 5.0) << what;
            }
            if (blink == 1) {
              EXPECT_LT(m.aperture_mm, 0.5) << what << " yaw " << yaw << " pitch " << pitch;
            }
          }
    }
  }
}

}  // namespace

// A sphere cut at its equator and 2, 4 and 8 mm behind it (a 12 mm globe:
// 90° to 132° from the line of sight), the cornea, iris and pupil kept.
TEST(FrontCapEyes, ScleraCutAtOrBehindTheEquatorRigsTheSameGlobe) {
  const Head h = make_builtin_head();
  for (float behind : {0.f, 2.f, 4.f, 8.f}) {
    const Head cut = cut_eyes(h, behind);
    ASSERT_LT(cut.mesh.vertex_count(), h.mesh.vertex_count()) << "the cut removes eye vertices";
    expect_same_globes(cut, "cut " + std::to_string(int(behind)) + " mm behind the equator", behind == 0.f || behind == 8.f);
  }
}

// The eye as two open shells only, each its own part: a sclera cut at its
// equator with a hole where the cornea is, and the corneal cap in front of it
// (no iris or pupil mesh).
TEST(FrontCapEyes, SplitCorneaAndScleraOpenShellsRigTheSameGlobe) {
  const Head h = make_builtin_head();
  expect_same_globes(cut_eyes(h, 0.f, {PartKind::iris, PartKind::pupil}), "cornea + sclera open shells", true);
}
