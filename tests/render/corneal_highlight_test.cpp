// The corneal highlight stays put as the eye turns (issue #18 item 4): a
// light's catch light is fixed by the light and the camera, not by the gaze,
// while the pupil moves under it (the physical corneal reflex, on a cornea of
// radius ~7.8 mm turning about a centre ~13 mm behind its apex, moves about
// half as far as the pupil, which is how gaze trackers tell gaze from head
// motion; the artist's rule, kept here, is that it does not move). The renderer's sharp catch lights are fixed in the head (about
// the cornea's centre of curvature at rest): measured on the scanned head's
// shaded close-up, the highlights on the iris and pupil, and the pupil's
// centroid from the mask, at two gazes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "palpebra/eyes/eye_pose.hpp"
#include "palpebra/io/head_source.hpp"
#include "palpebra/render/camera.hpp"
#include "palpebra/render/mask_label.hpp"
#include "palpebra/render/renderer.hpp"

using namespace palpebra;
using namespace palpebra::render;

TEST(CornealHighlight, StaysPutWhileThePupilMovesWithTheGaze) {
  io::HeadSource source;
  auto head = io::load_head(source);
  if (!head) GTEST_SKIP() << head.error().message;
  const int W = 640, H = 400;
  auto r = Renderer::create_headless(W, H, renderer_options(Quality::high));
  if (!r) GTEST_SKIP() << "no headless OpenGL: " << r.error().message;
  auto cam = named_camera("left-eye", head->mesh, head->rig, float(W) / H);
  ASSERT_TRUE(cam.ok());
  std::array<Vec2, 2> pupil;
  std::array<std::vector<Vec2>, 2> spots;  // the highlights' pixels: within 90 % of the brightest
  for (int k = 0; k < 2; ++k) {
    const Gaze gaze = Gaze::both(k == 0 ? 0.0 : 12.0, 0);
    Mesh posed = head->mesh;
    pose_eyeballs(head->mesh, head->rig.eyeballs(), gaze, posed);
    ASSERT_TRUE((*r)->set_mesh(posed, head->rig).ok());
    (*r)->set_eye_gaze(gaze);
    const Image mask = (*r)->render_mask(*cam);
    const Image img = (*r)->render(*cam);
    Vec2 sum = Vec2::Zero();
    int n = 0, best = -1;
    auto on_cornea = [&](int x, int y) {
      return mask.at(x, y) == uint8_t(MaskLabel::pupil) || mask.at(x, y) == uint8_t(MaskLabel::iris);
    };
    auto value = [&](int x, int y) { return img.at(x, y, 0) + img.at(x, y, 1) + img.at(x, y, 2); };
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        if (mask.at(x, y) == uint8_t(MaskLabel::pupil)) sum += Vec2(float(x), float(y)), ++n;
        if (on_cornea(x, y)) best = std::max(best, value(x, y));
      }
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        if (on_cornea(x, y) && value(x, y) >= 0.9 * best) spots[size_t(k)].push_back(Vec2(float(x), float(y)));
    ASSERT_GT(n, 20) << "the pupil shows";
    EXPECT_GT(best, 3 * 200) << "a bright highlight on the cornea";
    pupil[size_t(k)] = sum / float(n);
  }
  // A highlight of the turned eye lies where one of the eye at rest was (a
  // light's catch light can leave the cornea as it turns away; the others
  // stay put), within a tenth of the pupil's move.
  const float pupil_move = (pupil[1] - pupil[0]).norm();
  float spot_move = 1e30f;
  for (const Vec2& b : spots[1])
    for (const Vec2& a : spots[0]) spot_move = std::min(spot_move, (b - a).norm());
  EXPECT_GT(pupil_move, 15.f) << "a 12 degree turn moves the pupil";
  EXPECT_LT(spot_move, 0.1f * pupil_move) << "nearest highlight " << spot_move << " px away, pupil moved " << pupil_move << " px";
}
