// The action units on a scanned head palpebra was not designed around
// (ICT-FaceKit, auto-rigged): the muscles are placed from the rig alone, AU5
// widens and AU7 narrows the eye by the same 2-4 mm as on the built-in head,
// and the brows answer AU1/AU4. Skips when ../shared is absent.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "ict_head.hpp"

#include "palpebra/expressions/emotion.hpp"
#include "palpebra/lids/eyelid_engine.hpp"
#include "palpebra/lids/lid_measurements.hpp"

using namespace palpebra;

namespace {
const std::filesystem::path& kIct = test::kIctHead;
const Head* ict_head() { return test::rigged_ict_head(); }
}  // namespace

// The rigged scan and a palpebra engine on it with its expression muscles
// placed (every test here needs both); skipped, saying why, without ../shared.
class IctExpressions : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(kIct)) GTEST_SKIP() << "ICT-FaceKit head not found at " << kIct << " (the shipped head is missing)";
    h = ict_head();
    ASSERT_NE(h, nullptr);
    auto made = EyelidEngine::create(*h, LidMethod::palpebra);
    ASSERT_TRUE(made.ok()) << made.error().message;
    e.emplace(std::move(*made));
    ASSERT_TRUE(e->expressions_available().ok()) << e->expressions_available().error().message;
  }
  const Head* h = nullptr;
  std::optional<EyelidEngine> e;
};

TEST_F(IctExpressions, Au5WidensAndAu7NarrowsTheScannedEye) {
  for (Side side : {Side::left, Side::right}) {
    const auto clearance = clearance_vertices(h->mesh, h->rig[side]);
    auto measure = [&](const Expression& x, double blink) {
      Mesh out = h->mesh;
      LidState s;
      s.expression = x;
      s.blink = {blink, blink};
      e->pose(s, out);
      return measure_eye(h->mesh, out, h->rig[side], s.gaze[side], clearance);
    };
    Expression none, wide, tight;
    wide.set(ActionUnit::au5, 1);
    tight.set(ActionUnit::au7, 1);
    const EyeMeasurement r = measure(none, 0), w = measure(wide, 0), t = measure(tight, 0);
    EXPECT_GE(w.upper_lid_mm - r.upper_lid_mm, 2.0) << side_name(side);
    EXPECT_LE(w.upper_lid_mm - r.upper_lid_mm, 4.0) << side_name(side);
    EXPECT_GE(r.aperture_mm - t.aperture_mm, 2.0) << side_name(side);
    EXPECT_LE(r.aperture_mm - t.aperture_mm, 4.0) << side_name(side);
    // The scan's lids rest slightly inside its fitted globe: an expression
    // never takes them deeper than they rest (eyelid-engine.md, known limits).
    EXPECT_GE(w.min_clearance_mm, r.min_clearance_mm - 0.05) << side_name(side);
    // Surprise and a blink from it still close the eye.
    EXPECT_LE(measure(*emotion_expression(Emotion::surprise, 1.0), 1).aperture_mm, 0.3) << side_name(side);
  }
  // The brows answer: AU1 lifts the medial brow, AU4 lowers it.
  for (Side side : {Side::left, Side::right}) {
    const uint32_t v = e->face_muscles().sides[size_t(side)].brow_medial;
    auto brow_y = [&](ActionUnit a) {
      Mesh out = h->mesh;
      LidState s;
      s.expression.set(a, 1);
      e->pose(s, out);
      return double(e->face_muscles().frame.to_local(out.positions[v]).y() -
                    e->face_muscles().frame.to_local(h->mesh.positions[v]).y());
    };
    EXPECT_GT(brow_y(ActionUnit::au1), 4.0) << side_name(side);
    EXPECT_LT(brow_y(ActionUnit::au4), -1.0) << side_name(side);
  }
}

// On the scanned head too, the skin AUs move what their muscles move, by the
// documented amounts (docs/expressions.md): AU2 (frontalis, lateral part)
// lifts the brow's tail 5-13 mm, AU6 (orbital orbicularis) the cheek 2-4 mm,
// AU9 (levator labii superioris alaeque nasi) the skin over the ala 2-4 mm up
// and toward the midline (the muscle's origin lies medial of it, beside the
// medial canthus).
TEST_F(IctExpressions, Au2Au6Au9MoveTheBrowTailCheekAndNoseSide) {
  const FaceMuscles& fm = e->face_muscles();
  auto moved = [&](ActionUnit a, uint32_t v) {
    Mesh out = h->mesh;
    LidState s;
    s.expression.set(a, 1);
    e->pose(s, out);
    return Vec3(fm.frame.to_local(out.positions[v]) - fm.frame.to_local(h->mesh.positions[v]));
  };
  for (Side side : {Side::left, Side::right}) {
    const SideMuscles& m = fm.sides[size_t(side)];
    const float medial = side == Side::left ? -1.f : 1.f;  // toward the midline in face-frame x
    const Vec3 tail = moved(ActionUnit::au2, m.brow_lateral), cheek = moved(ActionUnit::au6, m.cheek),
               ala = moved(ActionUnit::au9, m.ala);
    std::printf("ICT %s: AU2 tail (%+.2f, %+.2f, %+.2f), AU6 cheek (%+.2f, %+.2f, %+.2f), AU9 ala (%+.2f, %+.2f, %+.2f) mm\n",
                side_name(side), tail.x(), tail.y(), tail.z(), cheek.x(), cheek.y(), cheek.z(), ala.x(), ala.y(), ala.z());
    EXPECT_GE(tail.y(), 5.0f) << side_name(side);
    EXPECT_LE(tail.y(), 13.0f) << side_name(side);
    EXPECT_GT(tail.y(), moved(ActionUnit::au2, m.brow_medial).y()) << side_name(side);
    EXPECT_GE(cheek.y(), 2.0f) << side_name(side);
    EXPECT_LE(cheek.y(), 4.0f) << side_name(side);
    EXPECT_GE(ala.y(), 2.0f) << side_name(side);
    EXPECT_LE(ala.y(), 4.0f) << side_name(side);
    EXPECT_GT(medial * ala.x(), 0.f) << side_name(side);
  }
}

// Per-side AUs on the scanned head move only their own side: no vertex more
// than the shared midline strip's half (2 mm) across the midline moves, for
// the skin AUs and the lid AUs alike.
TEST_F(IctExpressions, PerSideActionUnitsMoveOnlyTheirSide) {
  Mesh neutral = h->mesh;
  e->pose(LidState{}, neutral);
  const FaceFrame& f = e->face_muscles().frame;
  for (ActionUnit a : {ActionUnit::au1, ActionUnit::au2, ActionUnit::au4, ActionUnit::au6, ActionUnit::au9,
                       ActionUnit::au5, ActionUnit::au7}) {
    for (Side s : {Side::left, Side::right}) {
      LidState st;
      st.expression.at(a, s) = 1;
      Mesh out = h->mesh;
      e->pose(st, out);
      size_t own = 0, other = 0;
      const float sign = s == Side::left ? 1.f : -1.f;
      for (uint32_t v = 0; v < neutral.positions.size(); ++v) {
        if (out.positions[v] == neutral.positions[v]) continue;
        if (sign * f.to_local(h->mesh.positions[v]).x() < -2.0f) ++other;
        else ++own;
      }
      EXPECT_GT(own, 0u) << "AU" << action_unit_number(a) << " " << side_name(s);
      EXPECT_EQ(other, 0u) << "AU" << action_unit_number(a) << " " << side_name(s);
    }
  }
}
