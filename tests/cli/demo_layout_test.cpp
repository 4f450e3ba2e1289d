// The demo video's frame (issue #18 item 3, apps/palpebra/demo_frame.hpp):
// the whole face on the left, both eyes close up beside it, each close-up at
// least 40 % of the frame's height, a caption strip with the state. Checked
// on the layout and on pixel masks of its views (the built-in head, masks
// only: cheap), not on a video.
#include <gtest/gtest.h>

#include <algorithm>

#include "demo_frame.hpp"
#include "demo_script.hpp"
#include "palpebra/builtin_head/builtin_head.hpp"
#include "palpebra/render/mask_label.hpp"

using namespace palpebra;
using namespace palpebra::cli;

namespace {

bool eye_label(uint8_t l) {
  return l == uint8_t(render::MaskLabel::sclera) || l == uint8_t(render::MaskLabel::iris) ||
         l == uint8_t(render::MaskLabel::pupil);
}

struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
  size_t pixels = 0;
};

Box eye_box(const render::Image& mask) {
  Box b;
  for (int y = 0; y < mask.height; ++y)
    for (int x = 0; x < mask.width; ++x)
      if (eye_label(mask.at(x, y))) {
        b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x);
        b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y);
        ++b.pixels;
      }
  return b;
}

}  // namespace

// Contract: at 1920x1080 the panels tile the frame above the caption without
// overlapping: the face panel on the left, the two close-ups stacked to its
// right, each close-up >= 40 % of the frame height.
TEST(DemoLayout, FaceBesideTwoCloseUpsEachAtLeastFortyPercentHigh) {
  const DemoLayout l = demo_layout(1920, 1080);
  for (const render::Viewport& v : {l.face, l.left_eye, l.right_eye}) {
    EXPECT_GE(v.x, 0);
    EXPECT_GE(v.y, l.caption_height) << "above the caption strip";
    EXPECT_LE(v.x + v.width, 1920);
    EXPECT_LE(v.y + v.height, 1080);
  }
  EXPECT_GE(l.left_eye.height, 0.4 * 1080);
  EXPECT_GE(l.right_eye.height, 0.4 * 1080);
  EXPECT_GE(l.left_eye.x, l.face.x + l.face.width) << "close-ups beside the face";
  EXPECT_GE(l.right_eye.y, l.left_eye.y + l.left_eye.height) << "stacked, not overlapping";
  EXPECT_GE(l.caption_height, 60) << "room for two lines of state";
}

// Contract: in each close-up the eye (sclera, iris and pupil in the mask) is
// whole (its box does not touch the panel's edges) and large: its opening
// spans >= 50 % of the panel's width and its box >= 15 % of the frame's
// height (an adult palpebral fissure is about 30 x 10 mm); the face panel
// shows both eyes, one on each side of its centre, each far smaller.
TEST(DemoLayout, CloseUpsFrameEachEyeWholeAndLarge) {
  const Head head = make_builtin_head();
  const DemoLayout l = demo_layout(1920, 1080);
  auto views = demo_views(head, l);
  ASSERT_TRUE(views.ok()) << views.error().message;
  for (size_t i = 1; i < 3; ++i) {
    const render::View& v = (*views)[i];
    auto r = render::Renderer::create_headless(v.viewport.width, v.viewport.height);
    if (!r) GTEST_SKIP() << "no headless OpenGL: " << r.error().message;
    ASSERT_TRUE((*r)->set_mesh(head.mesh, head.rig).ok());
    const render::Image mask = (*r)->render_mask(v.camera);
    const Box b = eye_box(mask);
    ASSERT_GT(b.pixels, 0u) << "view " << i;
    EXPECT_GT(b.x0, 0) << "view " << i << ": the eye is cut at the left";
    EXPECT_LT(b.x1, mask.width - 1) << "view " << i;
    EXPECT_GT(b.y0, 0) << "view " << i;
    EXPECT_LT(b.y1, mask.height - 1) << "view " << i;
    EXPECT_GE(b.x1 - b.x0 + 1, 0.5 * mask.width) << "view " << i;
    EXPECT_GE(b.y1 - b.y0 + 1, 0.15 * l.height) << "view " << i;
  }
  const render::View& face = (*views)[0];
  auto r = render::Renderer::create_headless(face.viewport.width, face.viewport.height);
  ASSERT_TRUE(r.ok());
  ASSERT_TRUE((*r)->set_mesh(head.mesh, head.rig).ok());
  const render::Image mask = (*r)->render_mask(face.camera);
  size_t left = 0, right = 0;
  for (int y = 0; y < mask.height; ++y)
    for (int x = 0; x < mask.width; ++x)
      if (eye_label(mask.at(x, y))) (x < mask.width / 2 ? left : right)++;
  EXPECT_GT(left, 50u);
  EXPECT_GT(right, 50u);
}

// Contract: the caption names the mode and carries gaze yaw and pitch per
// eye, blink, the action units under way, and the pupils.
TEST(DemoLayout, CaptionCarriesTheState) {
  FrameState f;
  f.t_s = 13.5;
  f.gaze = Gaze::both(12.5, -20.25);
  f.blink = {0.25, 0.5};
  f.expression.set(ActionUnit::au5, 0.8);
  f.pupil_mm = {3.1, 3.2};
  const auto lines = demo_caption(f, "surprise");
  const std::string all = lines[0] + "\n" + lines[1];
  for (const char* s : {"surprise", "+12.5", "-20.2", "blink", "0.50", "0.25", "AU5 0.80", "3.10 mm", "3.20 mm"})
    EXPECT_NE(all.find(s), std::string::npos) << s << " in\n" << all;
}

// Contract: the default 20 s script has the look around, the reading, the
// blink at downgaze and the surprise, in order, each with events in it.
TEST(DemoLayout, TwentySecondScriptHasItsSegments) {
  const DemoScript d = demo_script(Vec3(0, 0, 0), 20, 30, 7, 100);
  EXPECT_EQ(d.spec.duration_s, 20);
  std::vector<std::string> modes;
  for (const DemoSegment& s : d.segments) modes.push_back(s.mode);
  for (const char* m : {"looking around", "reading", "blink at downgaze", "surprise"})
    EXPECT_NE(std::find(modes.begin(), modes.end(), m), modes.end()) << m;
  EXPECT_EQ(demo_mode_at(d, 8.0), "reading");
  ASSERT_EQ(d.spec.blink_times_s.size(), 1u);
  EXPECT_EQ(demo_mode_at(d, d.spec.blink_times_s[0]), "blink at downgaze");
  ASSERT_EQ(d.spec.expressions.size(), 1u);
  EXPECT_EQ(demo_mode_at(d, d.spec.expressions[0].t_s), "surprise");
  EXPECT_TRUE(validate(d.spec).ok());
  // A 10 s clip keeps only the events before 10 s.
  const DemoScript shorter = demo_script(Vec3(0, 0, 0), 10, 30, 7, 100);
  EXPECT_TRUE(shorter.spec.expressions.empty());
  EXPECT_TRUE(validate(shorter.spec).ok());
}
