// The drawn pupil follows the pupil model's diameter (issue #18 item 5):
// Renderer::set_pupil_diameters takes FrameState::pupil_mm, and the pupil the
// mask pass sees (and the shaded pass draws black) is that wide. Measured in
// pixels on a frontal close-up: the pupil's width on its widest row, against
// the camera's pixels per millimetre at the pupil. The diameters are the
// light reflex's steady state (behaviour/pupil.hpp; Watson & Yellott 2012's
// unified formula) in a dim (0.1 cd/m^2) and a bright (1000 cd/m^2) room.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "palpebra/behaviour/pupil.hpp"
#include "palpebra/builtin_head/builtin_head.hpp"
#include "palpebra/io/head_source.hpp"
#include "palpebra/render/camera.hpp"
#include "palpebra/render/mask_label.hpp"
#include "palpebra/render/renderer.hpp"

using namespace palpebra;
using namespace palpebra::render;

namespace {

// The widest run of pupil pixels on any row, and the iris pixels on that row.
struct RowWidths {
  int pupil = 0, iris = 0;
};
RowWidths widest_pupil_row(const Image& mask) {
  RowWidths best;
  for (int y = 0; y < mask.height; ++y) {
    RowWidths w;
    for (int x = 0; x < mask.width; ++x) {
      w.pupil += mask.at(x, y) == uint8_t(MaskLabel::pupil);
      w.iris += mask.at(x, y) == uint8_t(MaskLabel::iris);
    }
    if (w.pupil > best.pupil) best = w;
  }
  return best;
}

// Pixels per millimetre at distance `d` for a camera of `height` rows.
double pixels_per_mm(const Camera& c, int height, double d) {
  return height / (2 * d * std::tan(deg_to_rad(c.fov_y_deg) / 2));
}

void check_pupil_follows_light(const Head& head, const char* what) {
  const int W = 640, H = 400;
  auto r = Renderer::create_headless(W, H);
  if (!r) GTEST_SKIP() << "no headless OpenGL: " << r.error().message;
  ASSERT_TRUE((*r)->set_mesh(head.mesh, head.rig).ok());
  auto cam = named_camera("left-eye", head.mesh, head.rig, float(W) / H);
  ASSERT_TRUE(cam.ok());
  const Eyeball& eye = head.rig.eyes[0].eyeball;
  // The pupil lies about 3 mm behind the corneal apex, on the axis.
  const Vec3 pupil = eye.centre + eye.optical_axis.normalized() * (eye.apex_distance_mm() - 3.0f);
  const double ppm = pixels_per_mm(*cam, H, (cam->position - pupil).norm());
  PupilParams params;
  const PupilModel model(params, 1);
  const double dim = model.steady_mm(0.1), bright = model.steady_mm(1000);
  ASSERT_GT(dim - bright, 2.0) << "the model constricts in bright light";
  std::array<int, 2> width{};
  for (int k = 0; k < 2; ++k) {
    const float d = float(k == 0 ? dim : bright);
    (*r)->set_pupil_diameters({d, d});
    const RowWidths w = widest_pupil_row((*r)->render_mask(*cam));
    width[size_t(k)] = w.pupil;
    // Within 12 % and 2 pixels of the model's diameter (the pupil sits
    // behind a cornea that the mask does not refract; perspective).
    EXPECT_NEAR(w.pupil, d * ppm, 0.12 * d * ppm + 2) << what << ": pupil " << d << " mm";
    EXPECT_GT(w.iris, 0) << what << ": iris around the pupil on its widest row";
  }
  EXPECT_GT(width[0], width[1] * 1.5) << what << ": dim light dilates (" << dim << " vs " << bright << " mm)";
  // Back to the mesh's own pupil.
  (*r)->set_pupil_diameters({0, 0});
  EXPECT_GT(widest_pupil_row((*r)->render_mask(*cam)).pupil, 0);
}

}  // namespace

TEST(PupilRender, BuiltinHeadPupilWidthFollowsTheLightModel) {
  check_pupil_follows_light(make_builtin_head(), "builtin");
}

// The scanned head's iris is a whole globe with a fixed pupil hole (2.7 mm
// across): a bright-room pupil narrower than the hole shows iris around it
// (the plug is drawn as iris), not the hole.
TEST(PupilRender, ScannedHeadPupilNarrowerThanItsHoleShowsIrisAroundIt) {
  io::HeadSource source;
  auto head = io::load_head(source);
  if (!head) GTEST_SKIP() << head.error().message;
  check_pupil_follows_light(*head, "scanned");
}
