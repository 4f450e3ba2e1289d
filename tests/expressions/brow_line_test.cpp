// The brow's landmarks found on the skin (brow_line.hpp): on the built-in head
// they lie on its generator's brow ridge, on the scanned ICT-FaceKit head at a
// measured brow height; the medial head sits over the medial canthus and the
// tail beyond the lateral canthus (classic brow proportions, Westmore 1974);
// where the skin has no ridge the formula stands in and says so.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "expression_test_util.hpp"
#include "ict_head.hpp"
#include "palpebra/expressions/brow_line.hpp"
#include "palpebra/expressions/face_muscles.hpp"

using namespace palpebra;
using namespace palpebra::test;

namespace {

void print(const char* head, Side s, const BrowLine& b, const Vec3& c) {
  std::printf("%s %s brow (face frame, mm; y above the eye centre): medial (%.2f, %+.2f) %s, middle (%.2f, %+.2f) %s, "
              "tail (%.2f, %+.2f) %s\n",
              head, side_name(s), b.medial.local.x(), b.medial.local.y() - c.y(),
              std::string(brow_source_name(b.medial.source)).c_str(), b.middle.local.x(), b.middle.local.y() - c.y(),
              std::string(brow_source_name(b.middle.source)).c_str(), b.tail.local.x(), b.tail.local.y() - c.y(),
              std::string(brow_source_name(b.tail.source)).c_str());
}

// Checks shared by both heads: the brow's columns come from the canthi, the
// three points lie over the medial canthus, the eye centre and beyond the
// lateral canthus, above the upper margin; the muscles' brow vertices are the
// skin nearest them.
void expect_brow_from_canthi(const Head& head, const FaceMuscles& fm, Side s) {
  const SideMuscles& m = fm.sides[size_t(s)];
  const BrowLine& b = m.brow;
  const FaceFrame& f = fm.frame;
  const EyeRig& eye = head.rig[s];
  const Vec3 mc = f.to_local(head.mesh.positions[eye.medial_canthus()]);
  const Vec3 lc = f.to_local(head.mesh.positions[eye.lateral_canthus()]);
  const Vec3 c = f.to_local(eye.eyeball.centre);
  const Vec3 um = f.to_local(margin_midpoint(head.mesh, eye, true).at(head.mesh.positions));
  EXPECT_TRUE(b.from_canthi) << side_name(s);
  EXPECT_TRUE(b.detected()) << side_name(s);
  EXPECT_NEAR(b.medial.local.x(), mc.x(), 1e-3) << side_name(s);
  EXPECT_NEAR(b.middle.local.x(), c.x(), 1e-3) << side_name(s);
  EXPECT_GT(std::abs(b.tail.local.x()), std::abs(lc.x())) << side_name(s);
  for (const BrowPoint* p : {&b.medial, &b.middle, &b.tail}) EXPECT_GT(p->local.y(), um.y() + 3.f) << side_name(s);
  // The landmark vertices are within 2.5 mm of the brow points (the nearest front-most skin).
  EXPECT_LT((f.to_local(head.mesh.positions[m.brow_medial]) - b.medial.local).norm(), 2.5f) << side_name(s);
  EXPECT_LT((f.to_local(head.mesh.positions[m.brow_middle]) - b.middle.local).norm(), 2.5f) << side_name(s);
  EXPECT_LT((f.to_local(head.mesh.positions[m.brow_lateral]) - b.tail.local).norm(), 2.5f) << side_name(s);
  // The brow's tail lies well above the lateral canthus (its upper edge 21.3 mm
  // above the intercanthal line there in women of 20-30, Yaremchuk & Baker 2009).
  EXPECT_GT(b.tail.local.y() - lc.y(), 8.f) << side_name(s);
}

}  // namespace

// The built-in head's generator puts the brow ridge (supraorbital rim) at a
// swell centred 19 mm above the eye centres, its ellipsoid 19 ± 11 mm high
// (head_surface.cpp): the detected brow lies on it, found on the skin, not from
// the formula; the brow's head at the ridge's centre height. (Over the eye's
// middle the skin is most prominent higher up, where the lid patch's orbit
// lining has blended into the ridge.)
TEST(BrowLine, BuiltinBrowLiesOnTheGeneratorsBrowRidge) {
  const EyelidEngine& e = engine_for(LidMethod::palpebra);
  ASSERT_TRUE(e.expressions_available().ok()) << e.expressions_available().error().message;
  const FaceMuscles& fm = e.face_muscles();
  for (Side s : {Side::left, Side::right}) {
    const BrowLine& b = fm.sides[size_t(s)].brow;
    const Vec3 c = fm.frame.to_local(test_head().rig[s].eyeball.centre);
    print("built-in", s, b, c);
    expect_brow_from_canthi(test_head(), fm, s);
    for (const BrowPoint* p : {&b.medial, &b.middle, &b.tail}) {
      EXPECT_GE(p->local.y() - c.y(), 8.f) << side_name(s);
      EXPECT_LE(p->local.y() - c.y(), 30.f) << side_name(s);
    }
    EXPECT_NEAR(b.medial.local.y() - c.y(), 19.f, 3.f) << side_name(s);
  }
  // Mirror-symmetric head, mirror-symmetric brows.
  const BrowLine& l = fm.sides[0].brow;
  const BrowLine& r = fm.sides[1].brow;
  EXPECT_NEAR(l.middle.local.y(), r.middle.local.y(), 0.51f);
  EXPECT_NEAR(l.tail.local.x(), -r.tail.local.x(), 1.01f);
}

// On the scanned head the brow is found too, at a height people have: the
// brow's upper edge is 15.7 / 19.8 / 21.3 mm above the intercanthal line at the
// medial canthus / pupil / lateral canthus in women of 20-30, and 19.1 / 22.4 /
// 22.4 mm at 50-60 (Yaremchuk & Baker, Plast Reconstr Surg 2009;124:1296);
// its ridge lies a few mm below that edge: 10-26 mm above the eye centre.
TEST(BrowLine, IctBrowIsFoundAtAMeasuredHeight) {
  if (!std::filesystem::exists(kIctHead)) GTEST_SKIP() << "ICT-FaceKit head not found at " << kIctHead << " (the shipped head is missing)";
  const Head* h = rigged_ict_head();
  ASSERT_NE(h, nullptr);
  auto fm = place_face_muscles(*h);
  ASSERT_TRUE(fm.ok()) << fm.error().message;
  for (Side s : {Side::left, Side::right}) {
    const BrowLine& b = fm->sides[size_t(s)].brow;
    const Vec3 c = fm->frame.to_local(h->rig[s].eyeball.centre);
    print("ICT", s, b, c);
    expect_brow_from_canthi(*h, *fm, s);
    for (const BrowPoint* p : {&b.medial, &b.middle, &b.tail}) {
      EXPECT_GE(p->local.y() - c.y(), 10.f) << side_name(s);
      EXPECT_LE(p->local.y() - c.y(), 26.f) << side_name(s);
    }
  }
}

// Skin without a ridge (everything above the eye centres pressed flat onto a
// plane in front of the face): nothing is detected, the formula y = C.y + 1.55 R stands in, and
// each point says so; the muscles are still placed.
TEST(BrowLine, FlatSkinFallsBackToTheFormulaAndSaysSo) {
  Head flat = test_head();
  const FaceMuscles& ref = engine_for(LidMethod::palpebra).face_muscles();
  const FaceFrame& f = ref.frame;
  for (Vec3& p : flat.mesh.positions) {
    Vec3 l = f.to_local(p);
    if (l.y() > 1.f && l.z() > -40.f) {
      l.z() = 30.f;
      p = f.to_world(l);
    }
  }
  // The eyeballs are not skin; keep them where they were.
  for (const EyeRig& e : flat.rig.eyes)
    for (uint32_t v : e.eyeball.vertices) flat.mesh.positions[v] = test_head().mesh.positions[v];
  auto lines = find_brow_lines(flat, f);
  ASSERT_TRUE(lines.ok()) << lines.error().message;
  for (Side s : {Side::left, Side::right}) {
    const BrowLine& b = (*lines)[size_t(s)];
    const Eyeball& eye = flat.rig[s].eyeball;
    print("flattened", s, b, f.to_local(eye.centre));
    EXPECT_FALSE(b.detected()) << side_name(s);
    for (const BrowPoint* p : {&b.medial, &b.middle, &b.tail}) {
      EXPECT_EQ(p->source, BrowSource::formula) << side_name(s);
      EXPECT_NEAR(p->local.y(), f.to_local(eye.centre).y() + 1.55f * eye.radius_mm, 1e-3) << side_name(s);
    }
    EXPECT_EQ(brow_source_name(b.middle.source), "formula");
  }
  auto fm = place_face_muscles(flat);
  ASSERT_TRUE(fm.ok()) << fm.error().message;
  EXPECT_EQ(fm->sides[0].brow.middle.source, BrowSource::formula);
}
