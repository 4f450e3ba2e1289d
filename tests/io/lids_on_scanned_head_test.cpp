// The eyelid engine on a real scanned head (ICT-FaceKit, auto-rigged): the
// methods are built from the rig alone, so the thesis calibration, the globe
// clearance of the palpebra method and full blinks hold on a head palpebra was
// not designed around. The globe is the auto-rig's measured one (a radial
// profile containing the scan's sclera and iris shells, turned with the eye),
// so "the lids never enter the eye" (issue #7) is checked against the scan's
// own eyeball. Skips when ../shared is absent.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>

#include "ict_head.hpp"

#include "palpebra/lids/eyelid_engine.hpp"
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
  if (!std::filesystem::exists(kIct)) GTEST_SKIP() << "ICT-FaceKit head not found at " << kIct << " (../shared absent)";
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
    // The lashes follow the lid margin: at a full blink looking up each bound
    // vertex moves as the margin does where it is rooted, between its margin
    // vertex and that vertex's neighbours on the margin (it follows the nearest
    // point of the margin polyline), while the upper margin travels about 10 mm.
    {
      (void)measure(*e, state_of(0, 20, 1));
      double worst = 0, margin_travel = 0;
      auto moved = [&](uint32_t v) { return Vec3(out.positions[v] - h->mesh.positions[v]); };
      for (const EyeRig& eye : h->rig.eyes)
        for (auto [v, root] : eye.attached) {
          const Vec3 dv = moved(v), dr = moved(root);
          float spread = 0;
          for (const auto* margin : {&eye.upper_margin, &eye.lower_margin})
            for (size_t k = 0; k < margin->size(); ++k) {
              if ((*margin)[k] != root) continue;
              for (size_t n : {k - 1, k + 1})
                if (n < margin->size()) spread = std::max(spread, (moved((*margin)[n]) - dr).norm());
            }
          worst = std::max(worst, double((dv - dr).norm() - spread));
          margin_travel = std::max(margin_travel, double(dr.norm()));
        }
      std::printf("[ICT, %s] blink 1 at +20°: lashes off their margin's motion by at most %+.3f mm beyond the "
                  "spread between neighbouring margin vertices (margin moves up to %.1f mm)\n",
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
