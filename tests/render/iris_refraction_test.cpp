// Iris depth behind a refracting cornea (issue #18 item 4): the pupil lies a
// depth d behind the corneal apex and is seen through the cornea (radius R,
// index n = 1.376), which magnifies it: the entrance pupil is
// m = n / (n - d (n - 1) / R) times the real one across (paraxial refraction
// at one spherical surface; about 1.13 for Le Grand's eye, d = 3.05 mm; Atchison
// & Smith, Optics of the Human Eye, ch. 5), m^2 its area. The mask pass draws
// the real pupil (unrefracted geometry); the shaded pass at high quality
// refracts: its black pupil covers about m^2 as many pixels. On the scanned
// head (d from its own iris aperture), eye at rest, frontal close-up.
#include <gtest/gtest.h>

#include "palpebra/auto_rig/iris_aperture.hpp"
#include "palpebra/io/head_source.hpp"
#include "palpebra/render/camera.hpp"
#include "palpebra/render/mask_label.hpp"
#include "palpebra/render/renderer.hpp"

using namespace palpebra;
using namespace palpebra::render;

TEST(IrisRefraction, TheCorneaMagnifiesThePupilAsAnEntrancePupil) {
  io::HeadSource source;
  auto head = io::load_head(source);
  if (!head) GTEST_SKIP() << head.error().message;
  const int W = 640, H = 400;
  auto r = Renderer::create_headless(W, H, renderer_options(Quality::high));
  if (!r) GTEST_SKIP() << "no headless OpenGL: " << r.error().message;
  ASSERT_TRUE((*r)->set_mesh(head->mesh, head->rig).ok());
  (*r)->set_pupil_diameters({4.0f, 4.0f});
  auto cam = named_camera("left-eye", head->mesh, head->rig, float(W) / H);
  ASSERT_TRUE(cam.ok());
  const Image mask = (*r)->render_mask(*cam);
  const Image img = (*r)->render(*cam);
  size_t real = 0, seen = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const uint8_t l = mask.at(x, y);
      real += l == uint8_t(MaskLabel::pupil);
      // the black pupil as drawn, within the iris's outline
      if ((l == uint8_t(MaskLabel::pupil) || l == uint8_t(MaskLabel::iris)) &&
          img.at(x, y, 0) + img.at(x, y, 1) + img.at(x, y, 2) < 3 * 40)
        ++seen;
    }
  ASSERT_GT(real, 200u);
  const Eyeball& eye = head->rig.eyes[0].eyeball;
  const IrisAperture aperture = measure_iris_aperture(head->mesh, eye);
  ASSERT_TRUE(aperture.found);
  const double n = 1.376, R = eye.cornea_radius_mm, d = eye.apex_distance_mm() - aperture.pupil_depth_mm;
  ASSERT_GT(d, 0.5);
  const double m = n / (n - d * (n - 1) / R);
  const double ratio = double(seen) / double(real);
  EXPECT_GT(m * m, 1.05) << "the pupil lies " << d << " mm behind the apex";
  EXPECT_NEAR(ratio, m * m, 0.35 * (m * m - 1)) << "seen " << seen << " vs real " << real << " pupil pixels; d " << d
                                              << " mm, R " << R << " mm";
}
