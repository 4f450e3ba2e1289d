// palpebra-viewer: interactive view of a head whose eyes follow the mouse.
//
//   palpebra-viewer [--head builtin|FILE] [--units mm|cm|m] [--rig FILE] [--method M] [--split 1|2|4]
//                   [--size WxH] [--frames N --screenshot FILE]
//
// Mouse: left-drag orbits, right-drag pans, wheel zooms; the eyes look at the
// cursor (a point on a plane ~400 mm in front of the face, with vergence).
// Keys: S screenshot, R reset, Space plays a scripted look-around sweep.
#include <CLI/CLI.hpp>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "look_around.hpp"
#include "mouse_gaze.hpp"
#include "palpebra/eyes/eye_pose.hpp"
#include "palpebra/eyes/gaze.hpp"
#include "palpebra/expressions/expression_text.hpp"
#include "palpebra/io/head_source.hpp"
#include "palpebra/lids/eyelid_engine.hpp"
#include "palpebra/lids/lid_method.hpp"
#include "palpebra/render/image.hpp"
#include "palpebra/render/renderer.hpp"

using namespace palpebra;

namespace {

const std::array<LidMethod, 4> kMethods = all_lid_methods();
const char* kPresets[] = {"thesis", "physiological"};

// One panel of the (split) view: a method's engine, its posed mesh, its renderer.
struct Panel {
  LidMethod method = LidMethod::eyeball_only;
  std::optional<EyelidEngine> engine;
  std::string status;  // why the method is unavailable, if it is
  Mesh mesh;
  std::unique_ptr<render::Renderer> renderer;
};

struct OrbitState {
  float yaw = 0, pitch = 0, distance = 0;
  Vec3 target = Vec3::Zero();
};

struct App {
  Head head;
  std::string head_spec = "builtin", units;
  // --rig FILE (from `palpebra rig --out`) for the --head it was given with;
  // another head loaded from the panel is rigged on the fly.
  std::string rig, rig_head;
  std::vector<Panel> panels;
  int split = 1;
  int method_index = 3;
  int preset_index = 0;
  bool follow_mouse = true;
  bool playing = false;
  double play_time = 0;
  float yaw = 0, pitch = 0, blink = 0;
  // FACS action units (docs/expressions.md): [au][side], and the emotion buttons' intensity.
  std::array<std::array<float, 2>, kActionUnitCount> au{}, au_start{};  // now; as --au / --emotion gave them (R resets to it)
  bool au_per_side = false;
  float emotion_intensity = 1;
  bool expression_panel_open = false;  // open at start when --au / --emotion gave one
  OrbitState orbit, orbit_home;
  float iris_colour[3] = {0.33f, 0.47f, 0.60f};
  float lid_shadow = 1;
  std::string message;
  char head_path[512] = "";
  bool dragging_left = false, dragging_right = false;
  double last_x = 0, last_y = 0;
  bool screenshot_requested = false;
  int screenshot_count = 0;
  bool reset_requested = false;
};

App* g_app = nullptr;

// The panels' width / height for a window of w x h pixels.
float panel_aspect(const App& app, int w, int h) {
  const int cols = app.split == 4 ? 2 : app.split, rows = app.split == 4 ? 2 : 1;
  return h > 0 && w > 0 ? float(w) / float(cols) / (float(h) / float(rows)) : 16.f / 9.f;
}

void reset_view(App& app, float aspect) {
  const Vec3 mid = 0.5f * (app.head.rig.eyes[0].eyeball.centre + app.head.rig.eyes[1].eyeball.centre);
  auto cam = render::named_camera("face", app.head.mesh, app.head.rig, aspect);
  app.orbit.target = cam ? cam->target : mid;
  app.orbit.distance = cam ? (cam->position - cam->target).norm() : 500;
  app.orbit.yaw = 0;
  app.orbit.pitch = 0;
  app.orbit_home = app.orbit;
  app.yaw = app.pitch = app.blink = 0;
  app.au = app.au_start;
  app.playing = false;
}

Result<void> build_panels(App& app) {
  app.panels.clear();
  std::vector<LidMethod> methods;
  if (app.split == 1) methods = {kMethods[app.method_index]};
  else if (app.split == 2) methods = {LidMethod::eyeball_only, kMethods[app.method_index]};
  else methods.assign(kMethods.begin(), kMethods.end());
  for (LidMethod m : methods) {
    Panel p;
    p.method = m;
    p.mesh = app.head.mesh;
    if (p.mesh.normals.size() != p.mesh.positions.size()) compute_normals(p.mesh);
    auto engine = EyelidEngine::create(app.head, m);
    if (engine) p.engine.emplace(std::move(engine.value()));
    else p.status = engine.error().message;
    render::RendererOptions options;
    auto r = render::Renderer::create_in_current_context(64, 64, options);
    if (!r) return r.error();
    p.renderer = std::move(r.value());
    if (auto ok = p.renderer->set_mesh(p.mesh, app.head.rig); !ok) return ok.error();
    app.panels.push_back(std::move(p));
  }
  return {};
}

Result<void> load_head(App& app, const std::string& spec, float aspect) {
  io::HeadSource source{spec.empty() ? std::string("builtin") : spec, app.units, ""};
  if (!app.rig.empty() && spec == app.rig_head) source.rig = app.rig;
  auto head = io::load_head(source);
  if (!head) return head.error();
  std::printf("palpebra-viewer: head %s, %s\n", source.head.c_str(),
              source.rig.empty() ? (io::is_builtin_head(source.head) ? "its own rig" : "rigged on the fly")
                                 : ("rig from " + source.rig).c_str());
  app.head = std::move(head.value());
  app.head_spec = spec;
  reset_view(app, aspect);
  return build_panels(app);
}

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

bool parse_size(const std::string& s, int& w, int& h) {
  return std::sscanf(s.c_str(), "%dx%d", &w, &h) == 2 && w > 0 && h > 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"palpebra-viewer: eyes and lids that follow the mouse"};
  App app;
  std::string method_name = "palpebra", size = "1280x720", screenshot;
  int frames = 0;
  cli.add_option("--head", app.head_spec, "builtin, or a head mesh file (OBJ/glTF)");
  cli.add_option("--units", app.units, "units of the head file: mm, cm or m")->check(CLI::IsMember({"mm", "cm", "m"}));
  cli.add_option("--rig", app.rig, "rig file written by `palpebra rig` for --head (default: rig the head on the fly)");
  cli.add_option("--method", method_name, "lid method: " + lid_method_list());
  cli.add_option("--split", app.split, "1, 2 or 4 panels side by side (gaze-locked)")->check(CLI::IsMember({1, 2, 4}));
  cli.add_option("--size", size, "window size WxH");
  cli.add_option("--frames", frames, "run this many frames, then exit (with --screenshot)")->check(CLI::NonNegativeNumber);
  cli.add_option("--screenshot", screenshot, "PNG written after --frames frames");
  bool screenshot_ui = false;
  cli.add_flag("--screenshot-ui", screenshot_ui, "include the control panel in screenshots");
  std::string au_text, emotion_text;
  cli.add_option("--au", au_text, "start with these action units, e.g. 1:0.5,5L:1 (supported: " + supported_action_units() + ")");
  cli.add_option("--emotion", emotion_text, "start with a basic emotion NAME[:intensity] (" + supported_emotions() + ")");
  CLI11_PARSE(cli, argc, argv);
  app.rig_head = app.head_spec;
  {
    Expression start;
    if (!emotion_text.empty()) {
      auto e = parse_emotion(emotion_text);
      if (!e) {
        std::fprintf(stderr, "palpebra-viewer: --emotion: %s\n", e.error().message.c_str());
        return 2;
      }
      start = *e;
    }
    if (!au_text.empty()) {
      auto a = parse_action_units(au_text);
      if (!a) {
        std::fprintf(stderr, "palpebra-viewer: --au: %s\n", a.error().message.c_str());
        return 2;
      }
      start = combine_expressions(start, *a);
    }
    for (size_t i = 0; i < kActionUnitCount; ++i)
      for (size_t sd = 0; sd < 2; ++sd) app.au[i][sd] = app.au_start[i][sd] = float(start.intensity[i][sd]);
    app.expression_panel_open = !start.is_zero();
    app.au_per_side = false;
    for (size_t i = 0; i < kActionUnitCount; ++i) app.au_per_side |= app.au[i][0] != app.au[i][1];
  }
  int width = 0, height = 0;
  if (!parse_size(size, width, height)) {
    std::fprintf(stderr, "palpebra-viewer: --size '%s': expected WxH, e.g. 1280x720\n", size.c_str());
    return 2;
  }
  auto method = lid_method_from_name(method_name);
  if (!method) {
    std::fprintf(stderr, "palpebra-viewer: --method '%s': expected one of %s\n", method_name.c_str(),
                 lid_method_list().c_str());
    return 2;
  }
  app.method_index = int(std::find(kMethods.begin(), kMethods.end(), *method) - kMethods.begin());
  if (!screenshot.empty() && frames == 0) frames = 1;

  if (!glfwInit()) {
    std::fprintf(stderr, "palpebra-viewer: cannot initialise GLFW (no display? try xvfb-run -a palpebra-viewer)\n");
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 4);
  GLFWwindow* window = glfwCreateWindow(width, height, "palpebra-viewer", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr, "palpebra-viewer: cannot open a %dx%d window with an OpenGL 3.3 core context\n", width, height);
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(frames > 0 ? 0 : 1);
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

  int rc = 0;
  if (auto ok = load_head(app, app.head_spec, panel_aspect(app, width, height)); !ok) {
    std::fprintf(stderr, "palpebra-viewer: %s\n", ok.error().message.c_str());
    rc = 1;
  }
  std::snprintf(app.head_path, sizeof app.head_path, "%s", app.head_spec.c_str());
  double last_time = glfwGetTime(), frame_ms = 0, fps = 0;
  int frame = 0;
  while (rc == 0 && !glfwWindowShouldClose(window)) {
    glfwPollEvents();
    const double now = glfwGetTime();
    const double dt = now - last_time;
    last_time = now;
    frame_ms = 0.9 * frame_ms + 0.1 * dt * 1000;
    fps = frame_ms > 0 ? 1000 / frame_ms : 0;
    int fb_w = 0, fb_h = 0, win_w = 0, win_h = 0;
    glfwGetFramebufferSize(window, &fb_w, &fb_h);
    glfwGetWindowSize(window, &win_w, &win_h);
    if (app.reset_requested) { reset_view(app, panel_aspect(app, fb_w, fb_h)); app.reset_requested = false; }

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    const ImGuiIO& io = ImGui::GetIO();

    // --- mouse: orbit (left), pan (right)
    double mx = 0, my = 0;
    glfwGetCursorPos(window, &mx, &my);
    if (!io.WantCaptureMouse) {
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

    // --- layout: panels side by side (2x2 for four)
    const int cols = app.split == 4 ? 2 : app.split, rows = app.split == 4 ? 2 : 1;
    const int pw = std::max(fb_w / std::max(cols, 1), 1), ph = std::max(fb_h / rows, 1);
    const float aspect = float(pw) / float(ph);
    const render::Camera camera =
        render::orbit_camera(app.orbit.target, app.orbit.yaw, app.orbit.pitch, app.orbit.distance);

    // --- gaze: playback sweep, mouse, or sliders
    LidState state;
    if (app.playing) {
      app.play_time += dt;
      state = viewer::look_around_sweep(app.play_time);
    } else if (app.follow_mouse && !io.WantCaptureMouse && win_w > 0 && win_h > 0) {
      // the cursor in its panel's normalised coordinates (panels share the camera)
      const double px = std::fmod(mx / win_w * cols, 1.0), py = std::fmod(my / win_h * rows, 1.0);
      const Vec3 mid = 0.5f * (app.head.rig.eyes[0].eyeball.centre + app.head.rig.eyes[1].eyeball.centre);
      const Vec3 fwd = (app.head.rig.eyes[0].eyeball.primary_direction + app.head.rig.eyes[1].eyeball.primary_direction).normalized();
      const Vec3 target = viewer::cursor_look_target(camera, aspect, float(px * 2 - 1), float(1 - py * 2), mid, fwd);
      state.gaze = clamp_gaze(look_at(app.head.rig.eyeballs(), target), GazeLimits{}, nullptr);
      app.yaw = float(0.5 * (state.gaze.eye[0].yaw_deg + state.gaze.eye[1].yaw_deg));
      app.pitch = float(0.5 * (state.gaze.eye[0].pitch_deg + state.gaze.eye[1].pitch_deg));
    } else {
      state.gaze = Gaze::both(app.yaw, app.pitch);
    }
    if (!app.playing) state.blink = {app.blink, app.blink};
    for (size_t i = 0; i < kActionUnitCount; ++i)
      for (size_t sd = 0; sd < 2; ++sd) state.expression.intensity[i][sd] = std::clamp(double(app.au[i][sd]), 0.0, 1.0);

    // --- pose and draw each panel
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, fb_w, fb_h);
    glClearColor(0.05f, 0.05f, 0.06f, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (size_t i = 0; i < app.panels.size(); ++i) {
      Panel& p = app.panels[i];
      render::Look look = p.renderer->look();
      look.iris_colour = Vec3(app.iris_colour[0], app.iris_colour[1], app.iris_colour[2]);
      look.lid_shadow = app.lid_shadow;
      p.renderer->set_look(look);
      if (p.engine) {
        p.engine->pose(state, p.mesh);
        (void)p.renderer->update_vertices(p.mesh, p.engine->touched_vertices());
      } else {  // method not available yet: show the eyes moving with static lids
        pose_eyeballs(app.head.mesh, app.head.rig.eyeballs(), state.gaze, p.mesh);
        std::vector<uint32_t> eyes = app.head.rig.eyes[0].eyeball.vertices;
        eyes.insert(eyes.end(), app.head.rig.eyes[1].eyeball.vertices.begin(), app.head.rig.eyes[1].eyeball.vertices.end());
        (void)p.renderer->update_vertices(p.mesh, eyes);
      }
      p.renderer->set_eye_gaze(state.gaze);
      const int c = int(i) % cols, r = int(i) / cols;
      p.renderer->draw(camera, render::Viewport{c * pw, (rows - 1 - r) * ph, pw, ph});
    }
    const bool final_frame = frames > 0 && frame + 1 >= frames;
    auto take_screenshot = [&] {
      std::string path = screenshot;
      if (app.screenshot_requested || path.empty()) {
        char name[64];
        std::snprintf(name, sizeof name, "palpebra-screenshot-%03d.png", app.screenshot_count++);
        path = name;
      }
      auto ok = render::write_png(read_framebuffer(fb_w, fb_h), path);
      app.message = ok ? "saved " + path : ok.error().message;
      if (!ok && final_frame) { std::fprintf(stderr, "palpebra-viewer: %s\n", ok.error().message.c_str()); rc = 1; }
      app.screenshot_requested = false;
    };
    const bool want_screenshot = app.screenshot_requested || (final_frame && !screenshot.empty());
    if (want_screenshot && !screenshot_ui) take_screenshot();

    // --- panel labels and the control window
    for (size_t i = 0; i < app.panels.size() && app.panels.size() > 1; ++i) {
      const int c = int(i) % cols, r = int(i) / cols;
      const float sx = float(win_w) / float(std::max(fb_w, 1)), sy = float(win_h) / float(std::max(fb_h, 1));
      const char* label = lid_method_name(app.panels[i].method);
      const float tw = ImGui::CalcTextSize(label).x;
      ImGui::GetForegroundDrawList()->AddText(ImVec2((c + 0.5f) * pw * sx - 0.5f * tw, r * ph * sy + 8),
                                              IM_COL32(240, 240, 240, 255), label);
    }
    ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(400, 0), ImGuiCond_FirstUseEver);
    ImGui::Begin("palpebra");
    ImGui::Text("%.2f ms/frame  %.1f fps", frame_ms, fps);
    ImGui::Checkbox("eyes follow the mouse", &app.follow_mouse);
    bool gaze_edited = ImGui::SliderFloat("yaw (deg)", &app.yaw, -45, 45);
    gaze_edited |= ImGui::SliderFloat("pitch (deg)", &app.pitch, -45, 35);
    if (gaze_edited) app.follow_mouse = false;  // the sliders take over the gaze
    ImGui::SliderFloat("blink", &app.blink, 0, 1);
    if (ImGui::CollapsingHeader("expression (FACS action units)",
                                app.expression_panel_open ? ImGuiTreeNodeFlags_DefaultOpen : 0)) {
      ImGui::SliderFloat("emotion intensity", &app.emotion_intensity, 0, 1);
      int b = 0;
      for (Emotion em : kAllEmotions) {
        if (b++ % 3) ImGui::SameLine();
        if (ImGui::Button(emotion_name(em))) {
          const Expression x = emotion_expression(em, std::clamp(double(app.emotion_intensity), 0.0, 1.0)).value();
          for (size_t i = 0; i < kActionUnitCount; ++i)
            for (size_t sd = 0; sd < 2; ++sd) app.au[i][sd] = float(x.intensity[i][sd]);
        }
      }
      if (ImGui::Button("neutral")) app.au = {};
      ImGui::SameLine();
      ImGui::Checkbox("left / right apart", &app.au_per_side);
      for (ActionUnit a : kAllActionUnits) {
        char label[64];
        std::snprintf(label, sizeof label, "AU%d %s", action_unit_number(a), action_unit_name(a));
        auto& v = app.au[size_t(a)];
        if (app.au_per_side) ImGui::SliderFloat2(label, v.data(), 0, 1);
        else if (ImGui::SliderFloat(label, &v[0], 0, 1)) v[1] = v[0];
      }
    }
    const char* method_names[4];
    for (int i = 0; i < 4; ++i) method_names[i] = lid_method_name(kMethods[i]);
    bool rebuild = ImGui::Combo("method", &app.method_index, method_names, 4);
    int split_choice = app.split == 1 ? 0 : app.split == 2 ? 1 : 2;
    if (ImGui::Combo("split view", &split_choice, "single\0two methods\0four methods\0")) {
      app.split = split_choice == 0 ? 1 : split_choice == 1 ? 2 : 4;
      rebuild = true;
      reset_view(app, panel_aspect(app, fb_w, fb_h));
    }
    // TODO(lead): pass the preset to the lid engine's calibration once it exists.
    ImGui::Combo("calibration", &app.preset_index, kPresets, 2);
    ImGui::ColorEdit3("iris", app.iris_colour);
    ImGui::SliderFloat("lid shadow", &app.lid_shadow, 0, 1.5f);
    ImGui::InputText("head", app.head_path, sizeof app.head_path);
    ImGui::SameLine();
    if (ImGui::Button("load")) {
      if (auto ok = load_head(app, app.head_path, panel_aspect(app, fb_w, fb_h)); !ok) app.message = ok.error().message;
      else app.message = "loaded " + app.head_spec;
    }
    if (rebuild) {
      if (auto ok = build_panels(app); !ok) app.message = ok.error().message;
    }
    for (const Panel& p : app.panels)
      if (!p.status.empty()) ImGui::TextWrapped("%s: %s (showing eyes only)", lid_method_name(p.method), p.status.c_str());
    ImGui::Text("Space: %s look-around  S: screenshot  R: reset", app.playing ? "stop" : "play");
    if (!app.message.empty()) ImGui::TextWrapped("%s", app.message.c_str());
    ImGui::End();
    ImGui::Render();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (want_screenshot && screenshot_ui) take_screenshot();
    glfwSwapBuffers(window);
    ++frame;
    if (final_frame) break;
  }
  app.panels.clear();  // renderers free their GL objects while the context lives
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return rc;
}
