// The action units on a scanned head palpebra was not designed around
// (ICT-FaceKit, auto-rigged): the muscles are placed from the rig alone, AU5
// widens and AU7 narrows the eye by the same 2-4 mm as on the built-in head,
// and the brows answer AU1/AU4. Skips when ../shared is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "ict_head.hpp"

#include "palpebra/expressions/emotion.hpp"
#include "palpebra/lids/eyelid_engine.hpp"
#include "palpebra/lids/lid_measurements.hpp"

using namespace palpebra;

namespace {
const std::filesystem::path& kIct = test::kIctHead;
const Head* ict_head() { return test::rigged_ict_head(); }
}  // namespace

TEST(IctExpressions, Au5WidensAndAu7NarrowsTheScannedEye) {
  if (!std::filesystem::exists(kIct)) GTEST_SKIP() << "ICT-FaceKit head not found at " << kIct << " (../shared absent)";
  const Head* h = ict_head();
  ASSERT_NE(h, nullptr);
  auto e = EyelidEngine::create(*h, LidMethod::palpebra);
  ASSERT_TRUE(e.ok()) << e.error().message;
  ASSERT_TRUE(e->expressions_available().ok()) << e->expressions_available().error().message;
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
