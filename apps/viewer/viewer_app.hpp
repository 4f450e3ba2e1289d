// apps/viewer/viewer_app.hpp: the viewer's state (head, panels, view, controls)
// and the steps its frame loop is made of (panels.cpp, frame_input.cpp,
// control_panel.cpp).
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "palpebra/expressions/expression_state.hpp"
#include "palpebra/head/head_rig.hpp"
#include "palpebra/lids/eyelid_engine.hpp"
#include "palpebra/lids/lid_method.hpp"
#include "palpebra/lids/lid_method_traits.hpp"
#include "palpebra/render/camera.hpp"
#include "palpebra/render/renderer.hpp"

struct GLFWwindow;

namespace palpebra::viewer {

inline constexpr std::array<LidMethod, 4> kMethods = all_lid_methods();

// One panel of the (split) view: a method's engine, its posed mesh, its renderer.
struct Panel {
  LidMethod method = LidMethod::eyeball_only;
  std::optional<EyelidEngine> engine;
  std::string status;  // why the method is unavailable, if it is
  Mesh mesh;
  std::vector<uint32_t> eye_vertices;  // both eyeballs', sorted: what moves when the engine is unavailable
  std::unique_ptr<render::Renderer> renderer;
};

struct OrbitState {
  float yaw = 0, pitch = 0, distance = 0;
  Vec3 target = Vec3::Zero();
};

struct App {
  Head head;
  std::string head_spec = "default", units;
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

// Where the panels lie in the framebuffer: side by side (2x2 for four).
struct PanelLayout {
  int cols = 1, rows = 1;
  int width = 1, height = 1;  // one panel's size in framebuffer pixels
  float aspect() const { return float(width) / float(height); }
};
PanelLayout panel_layout(const App& app, int framebuffer_width, int framebuffer_height);

// --- panels.cpp
// The panels' width / height for a window of w x h pixels.
float panel_aspect(const App& app, int w, int h);
// The camera home (the face camera), gaze, blink and expression back to the start.
void reset_view(App& app, float aspect);
// One panel per method the split shows, each with its engine and renderer.
Result<void> build_panels(App& app);
// Loads `spec` (builtin or a file; app.rig when it is app.rig_head) and rebuilds the panels.
Result<void> load_head(App& app, const std::string& spec, float aspect);
// Poses each panel for `state` and draws it into its viewport of `layout`.
void draw_panels(App& app, const LidState& state, const render::Camera& camera, const PanelLayout& layout);

// --- frame_input.cpp
// The cursor's drags: left orbits, right pans.
void orbit_with_mouse(App& app, GLFWwindow* window, double mx, double my, bool ui_wants_mouse);
// This frame's state: the look-around sweep when playing, else the gaze at the
// cursor or from the sliders; blink and action units from the controls.
LidState frame_state(App& app, double dt, const render::Camera& camera, const PanelLayout& layout, double mx,
                     double my, int win_w, int win_h, bool ui_wants_mouse);

// --- control_panel.cpp
// Each panel's method name over it (split views).
void draw_panel_labels(const App& app, const PanelLayout& layout, int fb_w, int fb_h, int win_w, int win_h);
// The control window; it may rebuild the panels or load another head.
void draw_control_panel(App& app, double frame_ms, double fps, int fb_w, int fb_h);

}  // namespace palpebra::viewer
