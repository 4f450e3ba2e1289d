// The viewer's input each frame: the mouse's orbit and pan, and the state the
// panels are posed for (viewer_app.hpp).
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>

#include "look_around.hpp"
#include "mouse_gaze.hpp"
#include "palpebra/eyes/eye_pose.hpp"
#include "palpebra/eyes/gaze.hpp"
#include "viewer_app.hpp"

namespace palpebra::viewer {

void orbit_with_mouse(App& app, GLFWwindow* window, double mx, double my, bool ui_wants_mouse) {
  if (!ui_wants_mouse) {
    const bool l = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    const bool r = glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
    if (l && app.dragging_left) {
      app.orbit.yaw -= float(mx - app.last_x) * 0.3f;
      app.orbit.pitch = std::clamp(app.orbit.pitch + float(my - app.last_y) * 0.3f, -80.f, 80.f);
    }
    if (r && app.dragging_right) {
      const render::Camera c = render::orbit_camera(app.orbit.target, app.orbit.yaw, app.orbit.pitch, app.orbit.distance);
      const Vec3 f = (c.target - c.position).normalized(), s = f.cross(c.up).normalized(), u = s.cross(f);
      const float k = app.orbit.distance * 0.0015f;
      app.orbit.target += (-float(mx - app.last_x) * s + float(my - app.last_y) * u) * k;
    }
    app.dragging_left = l;
    app.dragging_right = r;
  }
  app.last_x = mx;
  app.last_y = my;
}

LidState frame_state(App& app, double dt, const render::Camera& camera, const PanelLayout& layout, double mx,
                     double my, int win_w, int win_h, bool ui_wants_mouse) {
  LidState state;
  if (app.playing) {
    app.play_time += dt;
    state = look_around_sweep(app.play_time);
  } else if (app.follow_mouse && !ui_wants_mouse && win_w > 0 && win_h > 0) {
    // the cursor in its panel's normalised coordinates (panels share the camera)
    const double px = std::fmod(mx / win_w * layout.cols, 1.0), py = std::fmod(my / win_h * layout.rows, 1.0);
    const Vec3 mid = 0.5f * (app.head.rig.eyes[0].eyeball.centre + app.head.rig.eyes[1].eyeball.centre);
    const Vec3 fwd = (app.head.rig.eyes[0].eyeball.primary_direction + app.head.rig.eyes[1].eyeball.primary_direction).normalized();
    const Vec3 target = cursor_look_target(camera, layout.aspect(), float(px * 2 - 1), float(1 - py * 2), mid, fwd);
    state.gaze = clamp_gaze(look_at(app.head.rig.eyeballs(), target), GazeLimits{}, nullptr);
    app.yaw = float(0.5 * (state.gaze.eye[0].yaw_deg + state.gaze.eye[1].yaw_deg));
    app.pitch = float(0.5 * (state.gaze.eye[0].pitch_deg + state.gaze.eye[1].pitch_deg));
  } else {
    state.gaze = Gaze::both(app.yaw, app.pitch);
  }
  if (!app.playing) state.blink = {app.blink, app.blink};
  for (size_t i = 0; i < kActionUnitCount; ++i)
    for (size_t sd = 0; sd < 2; ++sd) state.expression.intensity[i][sd] = std::clamp(double(app.au[i][sd]), 0.0, 1.0);
  return state;
}

}  // namespace palpebra::viewer
