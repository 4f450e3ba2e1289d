// On a scanned head whose iris is a whole inner globe with its own pupil hole
// (ICT-FaceKit), the drawn pupil lies on that hole at every gaze: the renderer
// takes the iris's axis and pupil from the front of the iris as posed
// (head/iris_aperture.hpp), so no dark crescent of the scan's hole shows beside
// the drawn pupil when the eye is turned out. Measured in pixels: the dark
// pixels around the pupil lie within the projected drawn pupil (plus its
// 0.3 mm dark ruff), and the drawn pupil is dark. Skips when ../shared is absent.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "palpebra/eyes/eye_pose.hpp"
#include "palpebra/head/auto_rig.hpp"
#include "palpebra/head/iris_aperture.hpp"
#include "palpebra/io/mesh_file.hpp"
#include "palpebra/render/camera.hpp"
#include "palpebra/render/renderer.hpp"

using namespace palpebra;
using namespace palpebra::render;

namespace {
const std::filesystem::path kIct = std::filesystem::path(PALPEBRA_SHARED_DIR) / "assets/ict-facekit/generic_neutral_mesh.obj";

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
  if (!std::filesystem::exists(kIct)) GTEST_SKIP() << "ICT-FaceKit head not found at " << kIct << " (../shared absent)";
  io::MeshLoadOptions o;
  o.units = io::Units::cm;
  auto mesh = io::load_mesh(kIct, o);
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
    const Image img = (*r)->render(*cam);
    // The drawn pupil: radius pr about the eye's turned optical axis, on the
    // iris front (the front's inner edge, as posed).
    const IrisAperture ap = measure_iris_aperture(posed, eye);
    ASSERT_TRUE(ap.found);
    const Vec3 axis = (eye_rotation(eye, gaze.eye[0]) * eye.optical_axis).normalized();
    EXPECT_GT(axis.dot(ap.axis), std::cos(float(deg_to_rad(0.2))));  // the hole turns with the eye
    const float pr = ap.pupil_radius_mm;
    float depth = 0;
    std::vector<char> in_eye(posed.vertex_count(), 0);
    for (uint32_t v : eye.vertices) in_eye[v] = 1;
    for (uint32_t v : posed.vertices_of_kind(PartKind::iris)) {
      if (!in_eye[v]) continue;
      const Vec3 q = posed.positions[v] - eye.centre;
      const float along = q.dot(axis), rho = (q - along * axis).norm();
      if (rho >= pr && rho < pr + 0.6f) depth = std::max(depth, along);
    }
    Vec3 u = axis.cross(Vec3::UnitY()).normalized(), w = axis.cross(u);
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
    const std::vector<Vec2> outer = ring(pr + 0.3f), inner = ring(std::max(0.f, pr - 0.2f)), box = ring(2.5f * pr);
    size_t dark_outside = 0, dark_inside = 0, inner_pixels = 0, inner_dark = 0;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        const float fx = float(x) + 0.5f, fy = float(y) + 0.5f;
        if (!inside(box, fx, fy)) continue;
        const bool dark = std::max({img.at(x, y, 0), img.at(x, y, 1), img.at(x, y, 2)}) < 40;
        const bool in_outer = inside(outer, fx, fy);
        if (dark) ++(in_outer ? dark_inside : dark_outside);
        if (inside(inner, fx, fy)) {
          ++inner_pixels;
          if (dark) ++inner_dark;
        }
      }
    std::printf("[ICT left eye, yaw %+.0f] pupil %.2f mm: %zu dark pixels in it, %zu dark pixels beside it; drawn pupil "
                "%zu of %zu pixels dark\n",
                yaw, pr, dark_inside, dark_outside, inner_dark, inner_pixels);
    ASSERT_GT(inner_pixels, 30u) << "the pupil is too small in the image to measure";
    EXPECT_GT(double(inner_dark), 0.8 * double(inner_pixels)) << "yaw " << yaw;
    EXPECT_LT(double(dark_outside), 0.05 * double(dark_inside)) << "yaw " << yaw;
  }
}
