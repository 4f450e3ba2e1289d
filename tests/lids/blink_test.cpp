// Blinks compose with the gaze-driven lids: at blink 1 the upper margin meets
// the lower along the whole fissure at every pitch from −30° to +30°; the upper
// lid does nearly all the travel, the lower a little, mostly nasally (Doane
// 1980); the margins never cross and never enter the globe. Every method closes.
#include <gtest/gtest.h>

#include <cstdio>

#include "lid_test_util.hpp"
#include "palpebra/lids/lid_regions.hpp"

using namespace palpebra;
using namespace palpebra::test;

namespace {
// Upper minus lower margin height (eye's up) at matching horizontal positions
// along the fissure, from 10 % to 90 % of its width: min and max.
std::pair<double, double> gap_along_fissure(const Mesh& posed, const EyeRig& rig) {
  const EyeFrame F = eye_frame_of(rig.eyeball);
  auto curve = [&](const std::vector<uint32_t>& m) {
    std::vector<Vec3> c;
    for (uint32_t v : m) c.push_back(F.to_local(posed.positions[v]));
    return c;
  };
  const auto up = curve(rig.upper_margin), lo = curve(rig.lower_margin);
  auto y_at = [](const std::vector<Vec3>& c, float x, bool& found) {
    for (size_t i = 0; i + 1 < c.size(); ++i) {
      const float a = c[i].x(), b = c[i + 1].x();
      if ((a - x) * (b - x) <= 0 && a != b) {
        found = true;
        const float t = (x - a) / (b - a);
        return double((1 - t) * c[i].y() + t * c[i + 1].y());
      }
    }
    found = false;
    return 0.0;
  };
  const float x0 = up.front().x(), x1 = up.back().x();
  double mn = 1e9, mx = -1e9;
  for (int k = 1; k <= 9; ++k) {
    const float x = x0 + (x1 - x0) * k / 10.f;
    bool fu = false, fl = false;
    const double yu = y_at(up, x, fu), yl = y_at(lo, x, fl);
    if (!fu || !fl) continue;
    mn = std::min(mn, yu - yl);
    mx = std::max(mx, yu - yl);
  }
  return {mn, mx};
}
}  // namespace

TEST(Blink, FullBlinkClosesTheFissureAtEveryPitchForEveryMethod) {
  Mesh out = test_head().mesh;
  for (LidMethod m : kAllMethods)
    for (int pitch = -30; pitch <= 30; pitch += 5)
      for (Side side : {Side::left, Side::right}) {
        const EyeMeasurement me = pose_and_measure(engine_for(m), state_of(0, pitch, 1.0), side, out);
        EXPECT_LE(me.aperture_mm, 0.3) << lid_method_name(m) << " pitch " << pitch;
        EXPECT_GE(me.aperture_mm, -0.1) << "margins crossed: " << lid_method_name(m) << " pitch " << pitch;
        const auto [mn, mx] = gap_along_fissure(out, test_head().rig[side]);
        EXPECT_LE(mx, 0.3) << "fissure open along its length: " << lid_method_name(m) << " pitch " << pitch;
        EXPECT_GE(mn, -0.1) << "margins crossed along the fissure: " << lid_method_name(m) << " pitch " << pitch;
        // The closed margins rest on the globe, never in it.
        const EyeRig& rig = test_head().rig[side];
        const Vec3 g = eye_gaze_direction(rig.eyeball, state_of(0, pitch).gaze[side]);
        for (const auto* margin : {&rig.upper_margin, &rig.lower_margin})
          for (uint32_t v : *margin)
            EXPECT_GE(eyeball_signed_distance(rig.eyeball, g, out.positions[v]), 0.0f) << lid_method_name(m);
      }
}

TEST(Blink, HalfBlinkHalvesTheAperture) {
  Mesh out = test_head().mesh;
  for (LidMethod m : kAllMethods) {
    const double open = pose_and_measure(engine_for(m), state_of(0, 0, 0.0), Side::left, out).aperture_mm;
    const double half = pose_and_measure(engine_for(m), state_of(0, 0, 0.5), Side::left, out).aperture_mm;
    EXPECT_NEAR(half, open / 2, 0.5) << lid_method_name(m);
  }
}

// Blink amplitude depends on gaze (VanderWerf et al. 2003, physiology.md
// "blink vs gaze": at 30° up the largest, at 30° down the smallest): the lid
// closes from wherever the gaze put it, so the upper margin's travel in a full
// blink falls strictly as the eyes look further down, for every method that
// lets the lid follow the gaze, by more than 0.2 mm per 15° step (measured on
// the built-in head: 10.5, 10.0, 9.6, 8.7, 7.5 mm from 30° up to 30° down;
// eyeball-only's static lid travels the same at
// every pitch; it closes too, but its amplitude cannot depend on gaze).
TEST(Blink, AmplitudeIsLargestLookingUpAndSmallestLookingDown_VanderWerf2003) {
  Mesh out = test_head().mesh;
  for (LidMethod m : kAllMethods) {
    if (m == LidMethod::eyeball_only) continue;
    for (Side side : {Side::left, Side::right}) {
      double previous = 1e9;
      for (int pitch : {30, 15, 0, -15, -30}) {
        const EyeMeasurement open = pose_and_measure(engine_for(m), state_of(0, pitch, 0), side, out);
        const EyeMeasurement shut = pose_and_measure(engine_for(m), state_of(0, pitch, 1), side, out);
        const double travel = open.upper_lid_mm - shut.upper_lid_mm;
        EXPECT_GT(travel, 0.0) << lid_method_name(m) << " pitch " << pitch;
        EXPECT_LT(travel, previous - 0.2) << lid_method_name(m) << " " << side_name(side) << " pitch " << pitch;
        previous = travel;
      }
    }
  }
}

TEST(Blink, UpperLidDoesNearlyAllTheTravelLowerMovesMostlyNasally_Doane1980) {
  Mesh out = test_head().mesh;
  const Head& h = test_head();
  for (LidMethod m : kAllMethods)
    for (Side side : {Side::left, Side::right}) {
      const EyeMeasurement open = pose_and_measure(engine_for(m), state_of(0, 0, 0), side, out);
      const EyeMeasurement shut = pose_and_measure(engine_for(m), state_of(0, 0, 1), side, out);
      const double up_travel = open.upper_lid_mm - shut.upper_lid_mm;
      const double lo_travel = shut.lower_lid_mm - open.lower_lid_mm;
      EXPECT_GT(up_travel, 5 * std::abs(lo_travel)) << lid_method_name(m);
      // The lower margin midpoint's nasal motion exceeds its vertical motion.
      const EyeRig& rig = h.rig[side];
      const MarginPoint lo = margin_midpoint(h.mesh, rig, false);
      const Vec3 d = lo.at(out.positions) - lo.at(h.mesh.positions);
      const float nasal_sign = h.mesh.positions[rig.medial_canthus()].x() < rig.eyeball.centre.x() ? -1.f : 1.f;
      EXPECT_GT(nasal_sign * d.x(), std::abs(d.y())) << lid_method_name(m) << " " << side_name(side);
    }
}

// Lashes (parts the rig attaches to a margin) follow their margin: rooted on
// it, they turn rigidly about their root point with the margin's local frame
// as the lid moves and blinks (issue #17): each keeps its distance from the
// root, and its angles with the margin's tangent and with the direction from
// the eye's centre to the root.
TEST(Blink, AttachedLashesFollowTheirMargin) {
  SyntheticEyeOptions o;
  o.lashes = true;
  const Head h = make_synthetic_head(o);
  auto e = EyelidEngine::create(h, LidMethod::palpebra);
  ASSERT_TRUE(e.ok()) << e.error().message;
  const EyeRig& rig = h.rig[Side::left];
  ASSERT_FALSE(rig.attached.empty());
  // The nearest point of the upper margin polyline to a rest position.
  auto root_of = [&](const Vec3& p, uint32_t& a, uint32_t& b, float& t) {
    float best = 1e30f;
    for (size_t k = 0; k + 1 < rig.upper_margin.size(); ++k) {
      const Vec3 &A = h.mesh.positions[rig.upper_margin[k]], &B = h.mesh.positions[rig.upper_margin[k + 1]];
      const float tt = std::clamp((p - A).dot(B - A) / (B - A).squaredNorm(), 0.f, 1.f);
      const float d = (A + tt * (B - A) - p).squaredNorm();
      if (d < best) best = d, a = rig.upper_margin[k], b = rig.upper_margin[k + 1], t = tt;
    }
  };
  for (const LidState& s : {state_of(0, -25, 0), state_of(15, 20, 1)}) {
    Mesh out = h.mesh;
    e->pose(s, out);
    float moved = 0;
    for (const auto& [v, m] : rig.attached) {
      EXPECT_TRUE(std::binary_search(e->touched_vertices().begin(), e->touched_vertices().end(), v));
      uint32_t a = 0, b = 0;
      float t = 0;
      root_of(h.mesh.positions[v], a, b, t);
      const Vec3 c = rig.eyeball.centre;
      const Vec3 r0 = (1 - t) * h.mesh.positions[a] + t * h.mesh.positions[b];
      const Vec3 r1 = (1 - t) * out.positions[a] + t * out.positions[b];
      const Vec3 d0 = h.mesh.positions[v] - r0, d1 = out.positions[v] - r1;
      EXPECT_NEAR(d1.norm(), d0.norm(), 0.02f * d0.norm() + 1e-3f) << "lash vertex " << v;
      if (d0.norm() > 0.2f) {
        const Vec3 t0 = (h.mesh.positions[b] - h.mesh.positions[a]).normalized();
        const Vec3 t1 = (out.positions[b] - out.positions[a]).normalized();
        EXPECT_NEAR(d1.normalized().dot(t1), d0.normalized().dot(t0), 0.05f) << "lash vertex " << v;
        EXPECT_NEAR(d1.normalized().dot((r1 - c).normalized()), d0.normalized().dot((r0 - c).normalized()), 0.05f)
            << "lash vertex " << v;
      }
      moved = std::max(moved, (out.positions[v] - h.mesh.positions[v]).norm());
    }
    EXPECT_GT(moved, 1.0f);
  }
}
