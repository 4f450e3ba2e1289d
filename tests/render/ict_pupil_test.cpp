// On a scanned head whose iris is a whole inner globe with its own pupil hole
// (ICT-FaceKit), the drawn pupil lies on that hole at every gaze: the renderer
// takes the iris's axis and pupil from the front of the iris as posed
// (head/iris_aperture.hpp) and closes the scan's hole with a black plug, so
// neither the hole nor the globe's inside shows beside the drawn pupil when the
// eye is turned out. Measured in the mask pass: the projected drawn pupil reads
// pupil, no pupil lies beside it, and the iris around it reads iris (a hole
// shows the inside of the iris globe there, labelled sclera). Skips when
// ../shared is absent.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "palpebra/eyes/eye_pose.hpp"
#include "palpebra/auto_rig/auto_rig.hpp"
#include "palpebra/auto_rig/iris_aperture.hpp"
#include "palpebra/io/mesh_file.hpp"
#include "palpebra/render/camera.hpp"
#include "palpebra/render/mask_label.hpp"
#include "palpebra/render/renderer.hpp"

using namespace palpebra;
using namespace palpebra::render;

namespace {
const std::filesystem::path kIct = std::filesystem::path(PALPEBRA_SOURCE_DIR) / "assets/heads/ict-facekit.glb";

// Crossing-number point-in-polygon.
bool inside(const std::vector<Vec2>& poly, float x, float y) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 &a = poly[i], &b = poly[j];
    if ((a.y() > y) != (b.y() > y) && x < (b.x() - a.x()) * (y - a.y()) / (b.y() - a.y()) + a.x()) in = !in;
  }
  return in;
}
}  // namespace

TEST(IctPupil, DrawnPupilCoversTheScansPupilHoleWithTheEyeTurnedOut) {
  if (!std::filesystem::exists(kIct)) GTEST_SKIP() << "ICT-FaceKit head not found at " << kIct << " (the shipped head is missing)";
  auto mesh = io::load_mesh(kIct);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  auto rig = auto_rig(*mesh);
  ASSERT_TRUE(rig.ok()) << rig.error().message;
  const int W = 640, H = 480;
  auto r = Renderer::create_headless(W, H);
  ASSERT_TRUE(r.ok()) << r.error().message;
  const Eyeball& eye = rig->eyes[0].eyeball;  // the left eye: yaw + turns it out
  const IrisAperture rest_aperture = measure_iris_aperture(*mesh, eye);
  ASSERT_TRUE(rest_aperture.found);
  ASSERT_GT(rest_aperture.pupil_radius_mm, 0.8f);  // ICT's hole: 1.36 mm
  for (double yaw : {0.0, 20.0, 35.0}) {
    const Gaze gaze = Gaze::both(yaw, 0);
    Mesh posed = *mesh;
    pose_eyeballs(*mesh, rig->eyeballs(), gaze, posed);
    ASSERT_TRUE((*r)->set_mesh(posed, *rig).ok());
    (*r)->set_eye_gaze(gaze);
    auto cam = named_camera("left-eye", mesh.value(), *rig, float(W) / float(H));
    ASSERT_TRUE(cam.ok()) << cam.error().message;
    const Image mask = (*r)->render_mask(*cam);
    // The drawn pupil: radius pr about the eye's turned optical axis, on the
    // iris front (the front's inner edge, as posed).
    const IrisAperture ap = measure_iris_aperture(posed, eye);
    ASSERT_TRUE(ap.found);
    const Vec3 axis = (eye_rotation(eye, gaze.eye[0]) * eye.optical_axis).normalized();
    EXPECT_GT(axis.dot(ap.axis), std::cos(float(deg_to_rad(0.2))));  // the hole turns with the eye
    const float pr = ap.pupil_radius_mm, depth = ap.pupil_depth_mm, iris_r = 0.5f * eye.cornea_diameter_mm;
    const Vec3 u = axis.cross(Vec3::UnitY()).normalized(), w = axis.cross(u);
    const Eigen::Matrix4f vp = cam->projection(float(W) / float(H)) * cam->view();
    auto project = [&](const Vec3& p) {
      const Eigen::Vector4f c = vp * Eigen::Vector4f(p.x(), p.y(), p.z(), 1.f);
      return Vec2((c.x() / c.w() + 1) * 0.5f * W, (1 - c.y() / c.w()) * 0.5f * H);
    };
    auto ring = [&](float radius) {
      std::vector<Vec2> poly;
      for (int k = 0; k < 64; ++k) {
        const float a = float(2 * kPi * k / 64);
        poly.push_back(project(eye.centre + depth * axis + radius * (std::cos(a) * u + std::sin(a) * w)));
      }
      return poly;
    };
    // Mask labels: the drawn pupil's disc must read pupil; the iris annulus
    // around it must show no pupil and no sclera (a scan's hole shows the
    // globe's inside, labelled sclera, or the pupil beside the drawn one).
    const std::vector<Vec2> pupil_in = ring(std::max(0.f, pr - 0.25f)), pupil_out = ring(pr + 0.4f),
                            iris_out = ring(iris_r - 1.f);
    std::array<size_t, 8> other_in{};
    size_t in_pixels = 0, in_pupil = 0, annulus = 0, annulus_wrong = 0, pupil_beside = 0, pupil_all = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const float fx = float(x) + 0.5f, fy = float(y) + 0.5f;
        const uint8_t l = mask.at(x, y);
        const bool is_pupil = l == uint8_t(MaskLabel::pupil), is_sclera = l == uint8_t(MaskLabel::sclera);
        if (is_pupil) ++pupil_all;
        const bool eye_label = is_pupil || is_sclera || l == uint8_t(MaskLabel::iris);
        if (inside(pupil_in, fx, fy)) {
          if (!eye_label) continue;  // the lids (static here) cover it
          ++in_pixels;
          if (is_pupil) ++in_pupil;
          else ++other_in[std::min<int>(l, 7)];
        } else if (!inside(pupil_out, fx, fy)) {
          if (is_pupil) ++pupil_beside;
          if (inside(iris_out, fx, fy)) {
            ++annulus;
            if (is_pupil || is_sclera) ++annulus_wrong;
          }
        }
      }
    std::printf("[ICT left eye, yaw %+.0f] pupil %.2f mm: %zu of %zu drawn-pupil pixels not under a lid read pupil; %zu pupil pixels "
                "beside it (of %zu); %zu of %zu iris pixels around it read pupil or sclera\n",
                yaw, pr, in_pupil, in_pixels, pupil_beside, pupil_all, annulus_wrong, annulus);
    for (int l = 0; l < 8; ++l)
      if (other_in[size_t(l)] > 0) std::printf("    inside the drawn pupil: %zu %s\n", other_in[size_t(l)], mask_label_name(MaskLabel(l)));
    ASSERT_GT(in_pixels, 30u) << "the pupil is too small in the image to measure";
    EXPECT_GT(double(in_pupil), 0.95 * double(in_pixels)) << "yaw " << yaw;
    EXPECT_LT(double(pupil_beside), 0.02 * double(pupil_all)) << "yaw " << yaw;
    EXPECT_LT(double(annulus_wrong), 0.01 * double(annulus)) << "yaw " << yaw;
  }
}
