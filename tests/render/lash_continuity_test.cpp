// Lashes are unbroken strands (issue #18 item 4): on the scanned head, whose
// lashes are textured cards drawn as procedural strands (lash_strands.hpp),
// every connected piece of the lash mask in a close-up reaches the lid
// margin, where lashes grow (their follicles line the anterior lid margin);
// a lash drawn as a dotted line would leave pieces floating millimetres
// away from it (8-connected pieces of the mask's lash label, each measured
// by its nearest pixel to the projected margin polylines). The mask takes a
// strand where it passes through a pixel (lash_strands in shaders.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "palpebra/io/head_source.hpp"
#include "palpebra/render/camera.hpp"
#include "palpebra/render/mask_label.hpp"
#include "palpebra/render/renderer.hpp"

using namespace palpebra;
using namespace palpebra::render;

namespace {

float segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const float t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.f, 1.f) : 0.f;
  return (p - (a + t * ab)).norm();
}

}  // namespace

TEST(LashContinuity, EveryLashPieceInACloseUpReachesTheLidMargin) {
  io::HeadSource source;  // the shipped scanned head
  auto head = io::load_head(source);
  if (!head) GTEST_SKIP() << head.error().message;
  const int W = 800, H = 500;
  auto r = Renderer::create_headless(W, H);
  if (!r) GTEST_SKIP() << "no headless OpenGL: " << r.error().message;
  ASSERT_TRUE((*r)->set_mesh(head->mesh, head->rig).ok());
  auto cam = named_camera("left-eye", head->mesh, head->rig, float(W) / H);
  ASSERT_TRUE(cam.ok());
  const Image mask = (*r)->render_mask(*cam);
  // The margins projected into the image.
  const Eigen::Matrix4f vp = cam->projection(float(W) / H) * cam->view();
  auto project = [&](const Vec3& p) {
    const Eigen::Vector4f c = vp * Eigen::Vector4f(p.x(), p.y(), p.z(), 1);
    return Vec2((c.x() / c.w() + 1) * 0.5f * W, (1 - c.y() / c.w()) * 0.5f * H);
  };
  std::vector<std::vector<Vec2>> margins;
  for (const auto* m : {&head->rig.eyes[0].upper_margin, &head->rig.eyes[0].lower_margin}) {
    std::vector<Vec2> line;
    for (uint32_t v : *m) line.push_back(project(head->mesh.positions[v]));
    margins.push_back(line);
  }
  const Eyeball& eye = head->rig.eyes[0].eyeball;
  const float mm = float(H / (2 * (cam->position - eye.centre).norm() * std::tan(deg_to_rad(cam->fov_y_deg) / 2)));
  const float reach = 2.5f * mm;  // the cards' roots lie within about 2 mm of the rig's margin line
  // 8-connected pieces of the lash mask.
  std::vector<int> piece(size_t(W) * H, -1);
  std::vector<float> nearest;
  std::vector<size_t> sizes;
  size_t lash_pixels = 0;
  for (int y0 = 0; y0 < H; ++y0)
    for (int x0 = 0; x0 < W; ++x0) {
      if (mask.at(x0, y0) != uint8_t(MaskLabel::lashes) || piece[size_t(y0) * W + x0] >= 0) continue;
      const int id = int(sizes.size());
      sizes.push_back(0);
      nearest.push_back(1e30f);
      std::vector<std::pair<int, int>> stack = {{x0, y0}};
      piece[size_t(y0) * W + x0] = id;
      while (!stack.empty()) {
        const auto [x, y] = stack.back();
        stack.pop_back();
        ++sizes[size_t(id)];
        ++lash_pixels;
        for (const auto& line : margins)
          for (size_t i = 0; i + 1 < line.size(); ++i)
            nearest[size_t(id)] = std::min(nearest[size_t(id)], segment_distance(Vec2(float(x), float(y)), line[i], line[i + 1]));
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= W || ny >= H) continue;
            int& p = piece[size_t(ny) * W + nx];
            if (p >= 0 || mask.at(nx, ny) != uint8_t(MaskLabel::lashes)) continue;
            p = id;
            stack.push_back({nx, ny});
          }
      }
    }
  ASSERT_GT(lash_pixels, 500u) << "the close-up shows lashes";
  size_t floating = 0, floating_pixels = 0, dots = 0, dot_pixels = 0;
  for (size_t i = 0; i < sizes.size(); ++i) {
    if (nearest[i] <= reach) continue;
    ++floating, floating_pixels += sizes[i];
    if (sizes[i] <= 8) ++dots, dot_pixels += sizes[i];
  }
  // Dots (floating pieces of at most 8 pixels) hold at most 1 % of the lash
  // pixels, and floating pieces of any size at most 4 % (a strand may show
  // beyond a fold of the lid that hides its root). Lashes drawn at their
  // true width, under a pixel, broke into dots between pixel centres and
  // failed here: 265 of 1007 pieces floated, 20 % of the pixels, nearly all dots.
  EXPECT_LE(double(dot_pixels), 0.01 * double(lash_pixels))
      << dots << " dots of " << sizes.size() << " lash pieces (" << dot_pixels << " of " << lash_pixels << " pixels)";
  EXPECT_LE(double(floating_pixels), 0.04 * double(lash_pixels))
      << floating << " of " << sizes.size() << " lash pieces (" << floating_pixels << " of " << lash_pixels
      << " pixels) lie over " << reach << " px (2.5 mm) from the lid margins";
}
