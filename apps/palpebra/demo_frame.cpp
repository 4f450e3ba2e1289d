// The demo video's frame (demo_frame.hpp).
#include "demo_frame.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "palpebra/expressions/action_unit.hpp"
#include "palpebra/render/camera.hpp"
#include "palpebra/render/frame_upload.hpp"
#include "palpebra/render/text.hpp"

namespace palpebra::cli {

DemoLayout demo_layout(int width, int height) {
  DemoLayout l;
  l.width = width;
  l.height = height;
  const int gutter = std::max(2, height / 270);
  l.caption_height = height / 12;                            // 90 rows at 1080
  const int panels = height - l.caption_height - gutter;     // the panels' rows
  const int eye_h = (panels - gutter) / 2;                   // 491 at 1080: 45 % of the frame
  const int eye_w = std::min(width / 2, int(std::lround(eye_h * 1.7)));
  const int face_w = width - eye_w - gutter;
  const int base = l.caption_height + gutter;                // GL y of the panels' bottom
  l.face = {0, base, face_w, panels};
  l.left_eye = {face_w + gutter, base, eye_w, eye_h};
  l.right_eye = {face_w + gutter, base + eye_h + gutter, eye_w, panels - eye_h - gutter};
  return l;
}

std::array<int, 4> image_rect(const DemoLayout& l, const render::Viewport& v) {
  return {v.x, l.height - (v.y + v.height), v.width, v.height};
}

Result<std::array<render::View, 3>> demo_views(const Head& head, const DemoLayout& l) {
  std::array<render::View, 3> views;
  const std::array<std::pair<const char*, render::Viewport>, 3> panels = {
      std::pair{"face", l.face}, std::pair{"right-eye", l.right_eye}, std::pair{"left-eye", l.left_eye}};
  for (size_t i = 0; i < 3; ++i) {
    const render::Viewport& v = panels[i].second;
    Result<render::Camera> cam = render::named_camera(panels[i].first, head.mesh, head.rig, float(v.width) / float(v.height));
    if (!cam) return cam.error();
    if (i > 0) {
      // The named eye camera frames 0.8 x 0.5 IPD; come in to about 0.5 IPD
      // across, so the eye's opening (about 30 mm) spans most of the panel.
      const Vec3 back = cam->position - cam->target;
      cam->position = cam->target + 0.62f * back;
      cam->near_mm = std::min(cam->near_mm, 0.3f * back.norm() * 0.62f);
    }
    views[i] = {*cam, v};
  }
  return views;
}

std::array<std::string, 2> demo_caption(const FrameState& f, const std::string& mode) {
  char a[256], b[256];
  std::snprintf(a, sizeof a,
                "%s    t %5.2f s    gaze  R yaw %+5.1f\xC2\xB0 pitch %+5.1f\xC2\xB0   L yaw %+5.1f\xC2\xB0 pitch %+5.1f\xC2\xB0"
                "    blink R %.2f  L %.2f",
                mode.c_str(), f.t_s, f.gaze.eye[1].yaw_deg, f.gaze.eye[1].pitch_deg, f.gaze.eye[0].yaw_deg,
                f.gaze.eye[0].pitch_deg, f.blink[1], f.blink[0]);
  std::string aus;
  for (size_t i = 0; i < kActionUnitCount; ++i) {
    const double w = std::max(f.expression.intensity[i][0], f.expression.intensity[i][1]);
    if (w < 0.005) continue;
    char item[48];
    std::snprintf(item, sizeof item, "%sAU%d %.2f", aus.empty() ? "" : ", ", action_unit_number(ActionUnit(i)), w);
    aus += item;
  }
  std::snprintf(b, sizeof b, "AUs: %s    pupils  R %.2f mm  L %.2f mm", aus.empty() ? "none" : aus.c_str(),
                f.pupil_mm[1], f.pupil_mm[0]);
  return {a, b};
}

namespace {

void fill(render::Image& img, int x0, int y0, int w, int h, std::array<uint8_t, 3> c) {
  for (int y = std::max(0, y0); y < std::min(img.height, y0 + h); ++y)
    for (int x = std::max(0, x0); x < std::min(img.width, x0 + w); ++x)
      for (int k = 0; k < 3; ++k) img.at(x, y, k) = c[size_t(k)];
}

}  // namespace

Result<render::Image> render_demo_frame(render::Renderer& r, const EyelidEngine& engine, const FrameState& frame,
                                        const std::string& mode, Mesh& posed, bool first_frame, const DemoLayout& l,
                                        const std::array<render::View, 3>& views) {
  const render::Upload upload = first_frame ? render::Upload::whole_mesh : render::Upload::changed;
  if (Result<void> ok = render::upload_frame(r, engine, frame, posed, upload); !ok) return ok.error();
  r.set_pupil_diameters({float(frame.pupil_mm[0]), float(frame.pupil_mm[1])});
  render::Image img = r.render_views(views);
  // Panel labels, and the caption strip.
  const float label_px = float(l.height) / 60;
  for (const auto& [v, name] : {std::pair{l.right_eye, "right eye"}, std::pair{l.left_eye, "left eye"}}) {
    const std::array<int, 4> rect = image_rect(l, v);
    render::draw_text(img, rect[0] + int(label_px), rect[1] + int(label_px), name, label_px, {235, 235, 235});
  }
  const int top = l.height - l.caption_height;
  fill(img, 0, top, l.width, l.caption_height, {18, 19, 22});
  const std::array<std::string, 2> lines = demo_caption(frame, mode);
  const float px = float(l.caption_height) / 4.2f;
  render::draw_text(img, int(px), top + int(0.55f * px), lines[0], px, {240, 240, 240});
  render::draw_text(img, int(px), top + int(2.35f * px), lines[1], px, {200, 205, 215});
  return img;
}

}  // namespace palpebra::cli
