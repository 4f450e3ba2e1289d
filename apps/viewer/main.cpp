// palpebra-viewer: interactive view of a head whose eyes follow the mouse.
//
//   palpebra-viewer [--head default|builtin|FILE] [--units mm|cm|m] [--rig FILE] [--method M] [--split 1|2|4]
//                   [--size WxH] [--quality fast|high] [--frames N --screenshot FILE]
//
// Mouse: left-drag orbits, right-drag pans, wheel zooms; the eyes look at the
// cursor (a point on a plane ~400 mm in front of the face, with vergence).
// Keys: S screenshot, R reset, Space plays a scripted look-around sweep.
//
// main reads as its steps: the options, the window, the head, the frames, the
// shutdown; each frame as input, pose and draw, screenshot, controls.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "palpebra/render/image.hpp"
#include "viewer_app.hpp"
#include "viewer_options.hpp"

using namespace palpebra;
using namespace palpebra::viewer;

namespace {

App* g_app = nullptr;

void key_callback(GLFWwindow*, int key, int, int action, int) {
  if (!g_app || action != GLFW_PRESS) return;
  if (ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureKeyboard) return;
  if (key == GLFW_KEY_S) g_app->screenshot_requested = true;
  if (key == GLFW_KEY_R) g_app->reset_requested = true;
  if (key == GLFW_KEY_SPACE) g_app->playing = !g_app->playing;
}

void scroll_callback(GLFWwindow*, double, double dy) {
  if (!g_app || (ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureMouse)) return;
  g_app->orbit.distance = std::clamp(g_app->orbit.distance * float(std::pow(0.9, dy)), 40.f, 3000.f);
}

render::Image read_framebuffer(int w, int h) {
  render::Image img(w, h, 3);
  std::vector<uint8_t> raw(size_t(w) * h * 3);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, raw.data());
  for (int y = 0; y < h; ++y) std::memcpy(&img.pixels[size_t(y) * w * 3], &raw[size_t(h - 1 - y) * w * 3], size_t(w) * 3);
  return img;
}

// A GLFW window with an OpenGL 3.3 core context, current, with Dear ImGui on
// it; null (and a message) when there is none.
GLFWwindow* open_window(App& app, const ViewerOptions& o) {
  if (!glfwInit()) {
    std::fprintf(stderr, "palpebra-viewer: cannot initialise GLFW (no display? try xvfb-run -a palpebra-viewer)\n");
    return nullptr;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, app.quality == render::Quality::high ? 4 : 0);  // --quality
  GLFWwindow* window = glfwCreateWindow(o.width, o.height, "palpebra-viewer", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr, "palpebra-viewer: cannot open a %dx%d window with an OpenGL 3.3 core context\n", o.width,
                 o.height);
    glfwTerminate();
    return nullptr;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(o.frames > 0 ? 0 : 1);
  g_app = &app;
  // Our callbacks first: ImGui chains to them.
  glfwSetKeyCallback(window, key_callback);
  glfwSetScrollCallback(window, scroll_callback);
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGui::GetIO().IniFilename = nullptr;  // deterministic layout, no imgui.ini written
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  return window;
}

void close_window(App& app, GLFWwindow* window) {
  app.panels.clear();  // renderers free their GL objects while the context lives
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
}

// The smoothed frame time.
struct FrameClock {
  double last_time = 0, frame_ms = 0, fps = 0;
  // Seconds since the last tick.
  double tick() {
    const double now = glfwGetTime();
    const double dt = now - last_time;
    last_time = now;
    frame_ms = 0.9 * frame_ms + 0.1 * dt * 1000;
    fps = frame_ms > 0 ? 1000 / frame_ms : 0;
    return dt;
  }
};

struct WindowSize {
  int fb_w = 0, fb_h = 0, win_w = 0, win_h = 0;  // framebuffer pixels; window (cursor) units
};

// Writes the window as a PNG: to --screenshot, or to the next
// palpebra-screenshot-NNN.png when S asked for it. A failure on the final
// frame is the viewer's exit code 1.
void take_screenshot(App& app, const ViewerOptions& o, const WindowSize& size, bool final_frame, int& rc) {
  std::string path = o.screenshot;
  if (app.screenshot_requested || path.empty()) {
    char name[64];
    std::snprintf(name, sizeof name, "palpebra-screenshot-%03d.png", app.screenshot_count++);
    path = name;
  }
  auto ok = render::write_png(read_framebuffer(size.fb_w, size.fb_h), path);
  app.message = ok ? "saved " + path : ok.error().message;
  if (!ok && final_frame) { std::fprintf(stderr, "palpebra-viewer: %s\n", ok.error().message.c_str()); rc = 1; }
  app.screenshot_requested = false;
}

// Poses and draws every panel for this frame's input.
void draw_frame(App& app, GLFWwindow* window, const WindowSize& size, double dt) {
  const ImGuiIO& io = ImGui::GetIO();
  double mx = 0, my = 0;
  glfwGetCursorPos(window, &mx, &my);
  orbit_with_mouse(app, window, mx, my, io.WantCaptureMouse);
  const PanelLayout layout = panel_layout(app, size.fb_w, size.fb_h);
  const render::Camera camera =
      render::orbit_camera(app.orbit.target, app.orbit.yaw, app.orbit.pitch, app.orbit.distance);
  const LidState state = frame_state(app, dt, camera, layout, mx, my, size.win_w, size.win_h, io.WantCaptureMouse);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, size.fb_w, size.fb_h);
  glClearColor(0.05f, 0.05f, 0.06f, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  draw_panels(app, state, camera, layout);
}

// One frame: input, pose and draw, the screenshot (before or after the
// controls, as --screenshot-ui says), the controls, swap. False on the last frame.
bool run_frame(App& app, GLFWwindow* window, const ViewerOptions& o, FrameClock& clock, int frame, int& rc) {
  glfwPollEvents();
  const double dt = clock.tick();
  WindowSize size;
  glfwGetFramebufferSize(window, &size.fb_w, &size.fb_h);
  glfwGetWindowSize(window, &size.win_w, &size.win_h);
  if (app.reset_requested) { reset_view(app, panel_aspect(app, size.fb_w, size.fb_h)); app.reset_requested = false; }

  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
  draw_frame(app, window, size, dt);
  const bool final_frame = o.frames > 0 && frame + 1 >= o.frames;
  const bool want_screenshot = app.screenshot_requested || (final_frame && !o.screenshot.empty());
  if (want_screenshot && !o.screenshot_ui) take_screenshot(app, o, size, final_frame, rc);

  draw_panel_labels(app, panel_layout(app, size.fb_w, size.fb_h), size.fb_w, size.fb_h, size.win_w, size.win_h);
  draw_control_panel(app, clock.frame_ms, clock.fps, size.fb_w, size.fb_h);
  ImGui::Render();
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (want_screenshot && o.screenshot_ui) take_screenshot(app, o, size, final_frame, rc);
  glfwSwapBuffers(window);
  return !final_frame;
}

}  // namespace

int main(int argc, char** argv) {
  App app;
  ViewerOptions options;
  if (std::optional<int> exit = parse_viewer_options(argc, argv, app, options)) return *exit;
  GLFWwindow* window = open_window(app, options);
  if (!window) return 1;
  int rc = 0;
  if (auto ok = load_head(app, app.head_spec, panel_aspect(app, options.width, options.height)); !ok) {
    std::fprintf(stderr, "palpebra-viewer: %s\n", ok.error().message.c_str());
    rc = 1;
  }
  std::snprintf(app.head_path, sizeof app.head_path, "%s", app.head_spec.c_str());
  FrameClock clock;
  clock.last_time = glfwGetTime();
  for (int frame = 0; rc == 0 && !glfwWindowShouldClose(window); ++frame)
    if (!run_frame(app, window, options, clock, frame, rc)) break;
  close_window(app, window);
  return rc;
}
