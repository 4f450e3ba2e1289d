// The viewer's panels: one per method shown, each posed and drawn (viewer_app.hpp).
#include <cstdio>

#include "palpebra/io/head_source.hpp"
#include "palpebra/render/frame_upload.hpp"
#include "viewer_app.hpp"

namespace palpebra::viewer {

PanelLayout panel_layout(const App& app, int fb_w, int fb_h) {
  PanelLayout l;
  l.cols = app.split == 4 ? 2 : app.split;
  l.rows = app.split == 4 ? 2 : 1;
  l.width = std::max(fb_w / std::max(l.cols, 1), 1);
  l.height = std::max(fb_h / l.rows, 1);
  return l;
}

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
    else {
      p.status = engine.error().message;
      p.eye_vertices = render::eyeball_vertices(app.head.rig);
    }
    const render::RendererOptions options = render::renderer_options(app.quality);
    auto r = render::Renderer::create_in_current_context(64, 64, options);
    if (!r) return r.error();
    p.renderer = std::move(r.value());
    if (auto ok = p.renderer->set_mesh(p.mesh, app.head.rig); !ok) return ok.error();
    app.panels.push_back(std::move(p));
  }
  return {};
}

Result<void> load_head(App& app, const std::string& spec, float aspect) {
  io::HeadSource source{spec.empty() ? std::string("default") : spec, app.units, ""};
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

void draw_panels(App& app, const LidState& state, const render::Camera& camera, const PanelLayout& layout) {
  for (size_t i = 0; i < app.panels.size(); ++i) {
    Panel& p = app.panels[i];
    render::Look look = p.renderer->look();
    look.iris_colour = Vec3(app.iris_colour[0], app.iris_colour[1], app.iris_colour[2]);
    look.lid_shadow = app.lid_shadow;
    p.renderer->set_look(look);
    if (p.engine) (void)render::upload_frame(*p.renderer, *p.engine, state, p.mesh);
    else (void)render::upload_eyes_frame(*p.renderer, app.head, state.gaze, p.mesh, p.eye_vertices);  // static lids
    const int c = int(i) % layout.cols, r = int(i) / layout.cols;
    p.renderer->draw(camera, render::Viewport{c * layout.width, (layout.rows - 1 - r) * layout.height, layout.width,
                                              layout.height});
  }
}

}  // namespace palpebra::viewer
