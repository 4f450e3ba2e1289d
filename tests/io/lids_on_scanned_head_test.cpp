// The eyelid engine on a real scanned head (ICT-FaceKit, auto-rigged): the
// methods are built from the rig alone, so the thesis calibration, the globe
// clearance of the palpebra method and full blinks hold on a head palpebra was
// not designed around. The globe is the auto-rig's measured one (a radial
// profile containing the scan's sclera and iris shells, turned with the eye),
// so "the lids never enter the eye" (issue #7) is checked against the scan's
// own eyeball. Skips when ../shared is absent.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <string>

#include "ict_head.hpp"

#include "palpebra/builtin_head/builtin_head.hpp"
#include "palpebra/lids/eyelid_engine.hpp"
#include "palpebra/lids/lid_regions.hpp"
#include "palpebra/lids/lid_measurements.hpp"

using namespace palpebra;

namespace {
const std::filesystem::path& kIct = test::kIctHead;
const Head* ict_head() { return test::rigged_ict_head(); }

LidState state_of(double yaw, double pitch, double blink) {
  LidState s;
  s.gaze = Gaze::both(yaw, pitch);
  s.blink = {blink, blink};
  return s;
}
}  // namespace

TEST(LidsOnScannedHead, ThesisCalibrationClearanceAndBlinkHoldOnIct) {
  if (!std::filesystem::exists(kIct)) GTEST_SKIP() << "ICT-FaceKit head not found at " << kIct << " (the shipped head is missing)";
  const Head* h = ict_head();
  ASSERT_NE(h, nullptr);
  const std::array<std::vector<uint32_t>, 2> clearances = {clearance_vertices(h->mesh, h->rig.eyes[0]),
                                                           clearance_vertices(h->mesh, h->rig.eyes[1])};
  Mesh out = h->mesh;
  auto measure = [&](const EyelidEngine& e, const LidState& s, int eye = 0) {
    out.positions = h->mesh.positions;
    e.pose(s, out);
    return measure_eye(h->mesh, out, h->rig.eyes[eye], s.gaze.eye[eye], clearances[eye]);
  };
  for (LidMethod m : {LidMethod::eyeball_only, LidMethod::waters_linear, LidMethod::eye_muscle, LidMethod::palpebra}) {
    auto e = EyelidEngine::create(*h, m);
    ASSERT_TRUE(e.ok()) << lid_method_name(m) << ": " << e.error().message;
    if (m != LidMethod::eyeball_only)  // its lids do not follow the gaze
    for (const CalibrationRow& row : thesis_targets().rows) {
      const EyeMeasurement me = measure(*e, state_of(0, row.pitch_deg, 0));
      EXPECT_NEAR(me.upper_lid_mm, row.upper_mm, 0.05) << lid_method_name(m);
      EXPECT_NEAR(me.lower_lid_mm, row.lower_mm, 0.05) << lid_method_name(m);
    }
    for (int pitch = -30; pitch <= 30; pitch += 10)
      EXPECT_LE(measure(*e, state_of(0, pitch, 1)).aperture_mm, 0.3) << lid_method_name(m) << " pitch " << pitch;
    // The lashes follow the lid margin: at a full blink looking up each lash
    // vertex turns rigidly about its root on the margin (the visible edge, the
    // lash line) with the margin's local frame (issue #17; canthal_and_lashes_test.cpp checks the turn), so it
    // stays as far from its margin vertex as it rests, within the spread of
    // that vertex's neighbours' motion (it is rooted on the nearest point of the
    // margin polyline) and 2 %, while the upper margin travels about 10 mm.
    {
      (void)measure(*e, state_of(0, 20, 1));
      double worst = 0, margin_travel = 0;
      auto moved = [&](uint32_t v) { return Vec3(out.positions[v] - h->mesh.positions[v]); };
      for (const EyeRig& eye : h->rig.eyes)
        for (auto [v, bound] : eye.attached) {
          if (std::binary_search(eye.canthal.begin(), eye.canthal.end(), v)) continue;  // canthal tissue: below
          // Lashes root on the lash line (the visible edge): its vertex
          // nearest the lash at rest stands for the margin vertex.
          const bool upper = std::find(eye.upper_margin.begin(), eye.upper_margin.end(), bound) != eye.upper_margin.end();
          const std::vector<uint32_t>& row = eye.visible_margin(upper);
          uint32_t root = row.front();
          for (uint32_t r : row)
            if ((h->mesh.positions[r] - h->mesh.positions[v]).squaredNorm() <
                (h->mesh.positions[root] - h->mesh.positions[v]).squaredNorm())
              root = r;
          const Vec3 dr = moved(root);
          float spread = 0;
          for (const auto* margin : {&row})
            for (size_t k = 0; k < margin->size(); ++k) {
              if ((*margin)[k] != root) continue;
              for (size_t n : {k - 1, k + 1})
                if (n < margin->size()) spread = std::max(spread, (moved((*margin)[n]) - dr).norm());
            }
          const float rest_d = (h->mesh.positions[v] - h->mesh.positions[root]).norm();
          const float now_d = (out.positions[v] - out.positions[root]).norm();
          worst = std::max(worst, double(std::abs(now_d - rest_d) - spread - 0.02f * rest_d));
          margin_travel = std::max(margin_travel, double(dr.norm()));
        }
      std::printf("[ICT, %s] blink 1 at +20°: lash distances from their margin vertex off by at most %+.3f mm "
                  "beyond the spread between neighbouring margin vertices and 2 %% (margin moves up to %.1f mm)\n",
                  lid_method_name(m), worst, margin_travel);
      if (m != LidMethod::eyeball_only) {
        EXPECT_GT(margin_travel, 3.0) << lid_method_name(m);
      }
      EXPECT_LE(worst, 1e-3) << lid_method_name(m);
    }
    double worst = 1e9, worst_vs_rest = 1e9;
    double at_yaw = 0, at_pitch = 0, at_blink = 0;
    for (int side = 0; side < 2; ++side)
    for (int yaw = -40; yaw <= 40; yaw += 10)
      for (int pitch = -40; pitch <= 40; pitch += 10)
        for (double blink : {0.0, 0.5, 1.0}) {
          const EyeRig& eye = h->rig.eyes[side];
          const LidState s = state_of(yaw, pitch, blink);
          const double c = measure(*e, s, side).min_clearance_mm;
          if (c < worst) worst = c, at_yaw = yaw, at_pitch = pitch, at_blink = blink;
          // Per vertex: never deeper in the globe than it rests.
          const Vec3 g = eye_gaze_direction(eye.eyeball, s.gaze.eye[side]);
          for (uint32_t v : clearances[side]) {
            const double now = eyeball_signed_distance(eye.eyeball, g, out.positions[v]);
            const double rest = eyeball_signed_distance(eye.eyeball, eye.eyeball.primary_direction, h->mesh.positions[v]);
            worst_vs_rest = std::min(worst_vs_rest, now - std::min(0.0, rest));
          }
        }
    // The scan's own lids and socket lining rest partly inside its globe (the
    // measured one); the palpebra method puts them on it (lid_globe_contact.cpp).
    const double at_rest = std::min(measure_eye(h->mesh, h->mesh, h->rig.eyes[0], EyeAngles{}, clearances[0]).min_clearance_mm,
                                    measure_eye(h->mesh, h->mesh, h->rig.eyes[1], EyeAngles{}, clearances[1]).min_clearance_mm);
    std::printf("[ICT, %s] min clearance over yaw, pitch ±40° x blink 0, 0.5, 1, both eyes: %+.3f mm at yaw %+.0f "
                "pitch %+.0f blink %.1f (rest mesh: %+.3f mm)\n",
                lid_method_name(m), worst, at_yaw, at_pitch, at_blink, at_rest);
    std::printf("[ICT, %s] worst per-vertex depth beyond its rest depth: %+.3f mm\n", lid_method_name(m), worst_vs_rest);
    if (m == LidMethod::palpebra) {
      EXPECT_GE(worst, 0.0) << "yaw " << at_yaw << " pitch " << at_pitch << " blink " << at_blink;
      EXPECT_GE(worst_vs_rest, 0.0);
    }
  }
}

// Issue #7: the lid regions "never cross to the nose or the other eye". On the
// built-in head and on ICT, under every method, at a full blink and at ±40°
// gaze (corners included), no vertex within 3 mm of the mid-sagittal plane (the
// plane midway between the eye centres, normal to the line joining them: the
// nasal bridge and the glabella) moves, and no vertex belongs to both eyes'
// lid regions.
namespace {
void expect_lids_stay_off_the_midline(const Head& h, const char* head_name) {
  const Vec3 cl = h.rig.eyes[0].eyeball.centre, cr = h.rig.eyes[1].eyeball.centre;
  const Vec3 mid = 0.5f * (cl + cr), across = (cl - cr).normalized();
  std::vector<uint32_t> midline;
  for (uint32_t v = 0; v < h.mesh.positions.size(); ++v)
    if (std::abs(across.dot(h.mesh.positions[v] - mid)) < 3.f) midline.push_back(v);
  ASSERT_GT(midline.size(), 50u) << head_name << ": the test needs vertices near the mid-sagittal plane";

  auto regions = build_lid_regions(h);
  ASSERT_TRUE(regions.ok()) << head_name << ": " << regions.error().message;
  const std::vector<uint32_t>& a = (*regions)[0].vertices;  // sorted (lid_regions.hpp)
  const std::vector<uint32_t>& b = (*regions)[1].vertices;
  std::vector<uint32_t> both;
  std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(both));
  EXPECT_TRUE(both.empty()) << head_name << ": " << both.size() << " vertices in both eyes' lid regions, e.g. "
                            << (both.empty() ? 0u : both.front());
  // The regions reach 25 mm along the skin (LidRegionOptions::reach_mm), so
  // they may list midline vertices, but with lid weight 0: beyond the falloff
  // band, or medial to the canthus, where the canthal taper holds the skin
  // (the built-in head's nasal bridge lies 16 mm along the skin from the
  // medial canthus, inside the upper band's 8.4 + 10 mm).
  for (const LidRegions& r : *regions)
    for (size_t i = 0; i < r.vertices.size(); ++i)
      if (std::abs(across.dot(h.mesh.positions[r.vertices[i]] - mid)) < 3.f) {
        EXPECT_EQ(band_falloff(r.band[i]) * canthal_taper(r.canthal[i]), 0.f)
            << head_name << ": lid-region vertex " << r.vertices[i] << " on the mid-sagittal plane has a lid weight";
      }

  Mesh out = h.mesh;
  for (LidMethod m : {LidMethod::eyeball_only, LidMethod::waters_linear, LidMethod::eye_muscle, LidMethod::palpebra}) {
    auto e = EyelidEngine::create(h, m);
    ASSERT_TRUE(e.ok()) << head_name << ", " << lid_method_name(m) << ": " << e.error().message;
    float worst = 0;
    std::string at;
    for (double blink : {0.0, 1.0})
      for (int yaw : {-40, 0, 40})
        for (int pitch : {-40, 0, 40}) {
          out.positions = h.mesh.positions;
          e->pose(state_of(yaw, pitch, blink), out);
          for (uint32_t v : midline) {
            const float d = (out.positions[v] - h.mesh.positions[v]).norm();
            if (d > worst)
              worst = d, at = "yaw " + std::to_string(yaw) + " pitch " + std::to_string(pitch) + " blink " +
                              std::to_string(blink) + ", vertex " + std::to_string(v);
          }
        }
    EXPECT_LE(worst, 1e-4f) << head_name << ", " << lid_method_name(m) << ": a mid-sagittal vertex moved " << worst
                            << " mm at " << at;
  }
}
}  // namespace

TEST(LidRegionsStayOffTheMidline, BuiltinHead) { expect_lids_stay_off_the_midline(make_builtin_head(), "built-in head"); }

TEST(LidRegionsStayOffTheMidline, Ict) {
  if (!std::filesystem::exists(kIct)) GTEST_SKIP() << "ICT-FaceKit head not found at " << kIct << " (the shipped head is missing)";
  const Head* h = ict_head();
  ASSERT_NE(h, nullptr);
  expect_lids_stay_off_the_midline(*h, "ICT");
}
