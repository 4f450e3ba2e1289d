// Writes the named camera views of the test scene when PALPEBRA_RENDER_DEV_DIR is
// set (for people to look at); otherwise checks that every named camera frames
// a non-empty image with both skin and eye visible (the camera contract).
#include <gtest/gtest.h>

#include <cstdlib>

#include "palpebra/eyes/eye_pose.hpp"
#include "palpebra/render/mask_label.hpp"
#include "palpebra/render/renderer.hpp"
#include "test_scene.hpp"

using namespace palpebra;
using namespace palpebra::render;

TEST(RenderCameras, EveryNamedCameraSeesSkinAndEyes) {
  auto r = Renderer::create_headless(640, 360);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Head head = make_test_scene();
  Mesh posed = head.mesh;
  const Gaze gaze = Gaze::both(10, 5);
  pose_eyeballs(head.mesh, head.rig.eyeballs(), gaze, posed);
  ASSERT_TRUE((*r)->set_mesh(posed, head.rig).ok());
  (*r)->set_eye_gaze(gaze);
  const char* dir = std::getenv("PALPEBRA_RENDER_DEV_DIR");
  for (const std::string& name : camera_names()) {
    auto cam = named_camera(name, head.mesh, head.rig, 640.f / 360.f);
    ASSERT_TRUE(cam.ok()) << cam.error().message;
    const Image mask = (*r)->render_mask(*cam);
    EXPECT_GT(count_label(mask, MaskLabel::skin), 1000u) << name;
    EXPECT_GT(count_label(mask, MaskLabel::iris), 50u) << name;
    EXPECT_GT(count_label(mask, MaskLabel::sclera), 20u) << name;
    if (dir) {
      ASSERT_TRUE(write_png((*r)->render(*cam), std::string(dir) + "/" + name + ".png").ok());
      ASSERT_TRUE(write_png(colourise_mask(mask), std::string(dir) + "/" + name + "-mask.png").ok());
    }
  }
}
