// Each basic emotion shows its signature in the render of the built-in head
// (issue #9), measured from the mask pass: brows up for surprise and fear,
// down for anger and disgust, the inner brows up for sadness; lids wide for
// surprise and fear, narrowed for anger and happiness; the cheek up and the
// lower lid's edge up for happiness, the skin over the ala up for disgust. Thresholds are about
// two thirds of what the test measures (printed), in pixels of a 640x480 face
// view (about 1.5 px per mm at the brows). The built-in head has
// no eyebrow hair, so the test paints one: the skin triangles along the brow
// line (from the placed muscles' landmarks) get their own part, which the mask
// pass labels "other"; the eye is what the mask shows of sclera, iris and pupil.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "palpebra/expressions/emotion.hpp"
#include "palpebra/builtin_head/builtin_head.hpp"
#include "palpebra/lids/eyelid_engine.hpp"
#include "palpebra/render/mask_label.hpp"
#include "render_checks.hpp"

using namespace palpebra;
using namespace palpebra::render;

namespace {
const Head& head() {
  static const Head h = make_builtin_head();
  return h;
}
const EyelidEngine& engine() {
  static const EyelidEngine e = [] {
    auto r = EyelidEngine::create(head(), LidMethod::palpebra);
    EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().message);
    return std::move(r.value());
  }();
  return e;
}

// The head's triangle parts with an eyebrow painted over each brow line: skin
// triangles whose rest centroid lies within 2.5 mm of the line through the
// medial brow, the middle and the tail (face frame).
struct Paint {
  std::vector<uint16_t> triangle_part;
  std::vector<Part> parts;
};
const Paint& eyebrow_paint() {
  static const Paint p = [] {
    Paint out{head().mesh.triangle_part, head().mesh.parts};
    if (out.triangle_part.empty()) out.triangle_part.assign(head().mesh.triangles.size(), 0);
    const uint16_t brow = uint16_t(out.parts.size());
    out.parts.push_back({"eyebrow_paint", PartKind::other});
    const FaceMuscles& fm = engine().face_muscles();
    for (size_t f = 0; f < head().mesh.triangles.size(); ++f) {
      const uint16_t part = head().mesh.part_of(f);
      if (part >= head().mesh.parts.size() || head().mesh.parts[part].kind != PartKind::skin) continue;
      const auto& t = head().mesh.triangles[f];
      const Vec3 c = fm.frame.to_local((head().mesh.positions[t[0]] + head().mesh.positions[t[1]] + head().mesh.positions[t[2]]) / 3);
      for (const SideMuscles& m : fm.sides) {
        const Vec3 a = fm.frame.to_local(head().mesh.positions[m.brow_medial]);
        const Vec3 b = fm.frame.to_local(head().mesh.positions[m.brow_lateral]);
        const float lo = std::min(a.x(), b.x()), hi = std::max(a.x(), b.x());
        if (c.x() < lo || c.x() > hi || c.z() < std::min(a.z(), b.z()) - 6) continue;
        const float line_y = a.y() + (b.y() - a.y()) * (c.x() - a.x()) / (b.x() - a.x());
        if (std::abs(c.y() - line_y) < 2.5f) out.triangle_part[f] = brow;
      }
    }
    return out;
  }();
  return p;
}

// The head's parts with round patches painted about the landmark vertices
// `which` picks (the cheek point, the skin over the ala) on both sides: skin
// triangles whose rest centroid lies within 4 mm of one.
template <class Pick>
Paint patch_paint(Pick which) {
  Paint out{head().mesh.triangle_part, head().mesh.parts};
  if (out.triangle_part.empty()) out.triangle_part.assign(head().mesh.triangles.size(), 0);
  const uint16_t patch = uint16_t(out.parts.size());
  out.parts.push_back({"landmark_paint", PartKind::other});
  const FaceMuscles& fm = engine().face_muscles();
  for (size_t f = 0; f < head().mesh.triangles.size(); ++f) {
    const uint16_t part = head().mesh.part_of(f);
    if (part >= head().mesh.parts.size() || head().mesh.parts[part].kind != PartKind::skin) continue;
    const auto& t = head().mesh.triangles[f];
    const Vec3 c = (head().mesh.positions[t[0]] + head().mesh.positions[t[1]] + head().mesh.positions[t[2]]) / 3;
    for (const SideMuscles& m : fm.sides)
      if ((c - head().mesh.positions[which(m)]).norm() < 4.f) out.triangle_part[f] = patch;
  }
  return out;
}
const Paint& cheek_paint() {
  static const Paint p = patch_paint([](const SideMuscles& m) { return m.cheek; });
  return p;
}
const Paint& ala_paint() {
  static const Paint p = patch_paint([](const SideMuscles& m) { return m.ala; });
  return p;
}

struct Signature {
  double brow_row = 0, medial_brow_row = 0;  // centroid rows of the painted brows (image rows), all / medial half
  double gap = 0;                            // between the two brows' medial ends (pixels)
  size_t eye_pixels = 0;
  double eye_lower_row = 0;  // the eye's lowest row, averaged over the columns that show it
  double up = 1;  // +1 when a smaller row is higher in the image
};

Signature measure(Renderer& r, const Expression& x, const Paint& paint = eyebrow_paint()) {
  LidState s;
  s.expression = x;
  Mesh posed = head().mesh;
  engine().pose(s, posed);
  posed.triangle_part = paint.triangle_part;
  posed.parts = paint.parts;
  EXPECT_TRUE(r.set_mesh(posed, head().rig).ok());
  r.set_eye_gaze(s.gaze);
  auto cam = named_camera("face", head().mesh, head().rig, float(r.width()) / float(r.height()));
  const Image mask = r.render_mask(*cam);
  Signature sig;
  double sum = 0, n = 0, msum = 0, mn = 0, eye_sum = 0, eye_n = 0;
  double brow_cols = 0;
  for (int y = 0; y < mask.height; ++y)
    for (int xx = 0; xx < mask.width; ++xx) {
      const auto l = MaskLabel(mask.at(xx, y));
      if (l == MaskLabel::other) sum += y, n += 1, brow_cols += xx;
      if (l == MaskLabel::sclera || l == MaskLabel::iris || l == MaskLabel::pupil) eye_sum += y, eye_n += 1;
    }
  // The medial halves: brow pixels nearer the image's centre column than the
  // brows' mean distance from it.
  const double cx = 0.5 * mask.width;
  double mean_off = 0;
  for (int y = 0; y < mask.height; ++y)
    for (int xx = 0; xx < mask.width; ++xx)
      if (MaskLabel(mask.at(xx, y)) == MaskLabel::other) mean_off += std::abs(xx - cx);
  mean_off /= std::max(1.0, n);
  for (int y = 0; y < mask.height; ++y)
    for (int xx = 0; xx < mask.width; ++xx)
      if (MaskLabel(mask.at(xx, y)) == MaskLabel::other && std::abs(xx - cx) < mean_off) msum += y, mn += 1;
  // The brows' medial ends: per image half, the 5th percentile of the painted
  // pixels' distance from the centre column (the whole strip's centroid would
  // weigh the tail, which AU4 leaves, against the compressed medial part).
  std::vector<double> left_off, right_off;
  for (int y = 0; y < mask.height; ++y)
    for (int xx = 0; xx < mask.width; ++xx)
      if (MaskLabel(mask.at(xx, y)) == MaskLabel::other) (xx < cx ? left_off : right_off).push_back(std::abs(xx - cx));
  auto medial_end = [](std::vector<double>& v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[v.size() / 20];
  };
  double lower_sum = 0, lower_n = 0;
  for (int xx = 0; xx < mask.width; ++xx)
    for (int y = mask.height - 1; y >= 0; --y) {
      const auto l = MaskLabel(mask.at(xx, y));
      if (l == MaskLabel::sclera || l == MaskLabel::iris || l == MaskLabel::pupil) {
        lower_sum += y, lower_n += 1;
        break;
      }
    }
  sig.eye_lower_row = lower_sum / std::max(1.0, lower_n);
  sig.gap = medial_end(left_off) + medial_end(right_off);
  EXPECT_GT(n, 50) << "painted patches visible";
  sig.brow_row = sum / std::max(1.0, n);
  sig.medial_brow_row = msum / std::max(1.0, mn);
  sig.eye_pixels = size_t(eye_n);
  sig.up = sig.brow_row < eye_sum / std::max(1.0, eye_n) ? 1 : -1;
  return sig;
}
}  // namespace

TEST(EmotionRender, EachEmotionShowsItsSignature) {
  auto rr = Renderer::create_headless(640, 480);
  ASSERT_TRUE(rr.ok()) << rr.error().message;
  Renderer& r = **rr;
  const Signature neutral = measure(r, Expression{});
  auto rise = [&](const Signature& s) { return neutral.up * (neutral.brow_row - s.brow_row); };
  auto medial_rise = [&](const Signature& s) { return neutral.up * (neutral.medial_brow_row - s.medial_brow_row); };
  auto eye_ratio = [&](const Signature& s) { return double(s.eye_pixels) / double(neutral.eye_pixels); };
  auto sig = [&](Emotion e) { return measure(r, *emotion_expression(e, 1.0)); };
  const Signature surprise = sig(Emotion::surprise), fear = sig(Emotion::fear), anger = sig(Emotion::anger),
                  sadness = sig(Emotion::sadness), happiness = sig(Emotion::happiness), disgust = sig(Emotion::disgust);
  const std::pair<const char*, Signature> all[] = {{"surprise", surprise}, {"fear", fear},           {"anger", anger},
                                                   {"sadness", sadness},   {"happiness", happiness}, {"disgust", disgust}};
  for (const auto& [name, g] : all)
    std::printf("%-9s brow rise %+.2f px, medial %+.2f px, brows closer by %+.2f px, eye pixels x%.3f\n", name, rise(g),
                medial_rise(g), neutral.gap - g.gap, eye_ratio(g));
  // Brows up (pixels of the 640x480 face view).
  EXPECT_GT(rise(surprise), 6.0);
  EXPECT_GT(rise(fear), 3.0);
  EXPECT_GT(medial_rise(sadness), 2.0);
  // Brows down at their inner ends (AU4 lowers the medial brow most) and drawn
  // together for anger; the inner brows down for disgust.
  EXPECT_LT(medial_rise(anger), -0.9);
  EXPECT_GT(neutral.gap - anger.gap, 2.5);
  EXPECT_LT(medial_rise(disgust), -0.5);
  // Lids: wide for surprise and fear, narrowed for anger and happiness.
  EXPECT_GT(eye_ratio(surprise), 1.15);
  EXPECT_GT(eye_ratio(fear), 1.05);
  EXPECT_LT(eye_ratio(anger), 0.9);
  EXPECT_LT(eye_ratio(happiness), 0.97);

  // Happiness raises the cheek (AU6) and the lower lid with it; disgust
  // wrinkles the nose (AU9 lifts the skin over the ala). Painted patches about
  // the cheek and ala landmarks, centroid rows; the eye's lower edge row.
  const Signature cheek0 = measure(r, Expression{}, cheek_paint()), ala0 = measure(r, Expression{}, ala_paint());
  const Signature cheek_happy = measure(r, *emotion_expression(Emotion::happiness, 1.0), cheek_paint());
  const Signature ala_disgust = measure(r, *emotion_expression(Emotion::disgust, 1.0), ala_paint());
  const double cheek_rise = neutral.up * (cheek0.brow_row - cheek_happy.brow_row);
  const double ala_rise = neutral.up * (ala0.brow_row - ala_disgust.brow_row);
  const double lower_lid_rise = neutral.up * (neutral.eye_lower_row - happiness.eye_lower_row);
  std::printf("happiness cheek rise %+.2f px, lower lid rise %+.2f px; disgust ala rise %+.2f px\n", cheek_rise,
              lower_lid_rise, ala_rise);
  EXPECT_GT(cheek_rise, 2.5);
  EXPECT_GT(lower_lid_rise, 1.8);
  EXPECT_GT(ala_rise, 3.5);
}
