// The viewer's control window and panel labels (Dear ImGui; viewer_app.hpp).
#include <imgui.h>

#include <algorithm>
#include <cstdio>

#include "palpebra/expressions/emotion.hpp"
#include "palpebra/expressions/expression_text.hpp"
#include "viewer_app.hpp"

namespace palpebra::viewer {
namespace {

const char* kPresets[] = {"thesis", "physiological"};

// The gaze sliders, and the blink.
void gaze_controls(App& app) {
  ImGui::Checkbox("eyes follow the mouse", &app.follow_mouse);
  bool gaze_edited = ImGui::SliderFloat("yaw (deg)", &app.yaw, -45, 45);
  gaze_edited |= ImGui::SliderFloat("pitch (deg)", &app.pitch, -45, 35);
  if (gaze_edited) app.follow_mouse = false;  // the sliders take over the gaze
  ImGui::SliderFloat("blink", &app.blink, 0, 1);
}

// The emotion buttons and one slider per action unit (per side when apart).
void expression_controls(App& app) {
  if (!ImGui::CollapsingHeader("expression (FACS action units)",
                               app.expression_panel_open ? ImGuiTreeNodeFlags_DefaultOpen : 0))
    return;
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

// Method, split, calibration preset, look and head; true when the panels must be rebuilt.
bool scene_controls(App& app, int fb_w, int fb_h) {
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
  return rebuild;
}

}  // namespace

void draw_panel_labels(const App& app, const PanelLayout& layout, int fb_w, int fb_h, int win_w, int win_h) {
  for (size_t i = 0; i < app.panels.size() && app.panels.size() > 1; ++i) {
    const int c = int(i) % layout.cols, r = int(i) / layout.cols;
    const float sx = float(win_w) / float(std::max(fb_w, 1)), sy = float(win_h) / float(std::max(fb_h, 1));
    const char* label = lid_method_name(app.panels[i].method);
    const float tw = ImGui::CalcTextSize(label).x;
    ImGui::GetForegroundDrawList()->AddText(ImVec2((c + 0.5f) * layout.width * sx - 0.5f * tw, r * layout.height * sy + 8),
                                            IM_COL32(240, 240, 240, 255), label);
  }
}

void draw_control_panel(App& app, double frame_ms, double fps, int fb_w, int fb_h) {
  ImGui::SetNextWindowPos(ImVec2(10, 10), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(400, 0), ImGuiCond_FirstUseEver);
  ImGui::Begin("palpebra");
  ImGui::Text("%.2f ms/frame  %.1f fps", frame_ms, fps);
  gaze_controls(app);
  expression_controls(app);
  if (scene_controls(app, fb_w, fb_h)) {
    if (auto ok = build_panels(app); !ok) app.message = ok.error().message;
  }
  for (const Panel& p : app.panels)
    if (!p.status.empty()) ImGui::TextWrapped("%s: %s (showing eyes only)", lid_method_name(p.method), p.status.c_str());
  ImGui::Text("Space: %s look-around  S: screenshot  R: reset", app.playing ? "stop" : "play");
  if (!app.message.empty()) ImGui::TextWrapped("%s", app.message.c_str());
  ImGui::End();
}

}  // namespace palpebra::viewer
