// The OpenGL 3.3 core renderer: its programs, the mesh's upload and partial
// updates, the shaded and mask passes. What set_mesh builds is one concept per
// file: vertex_buffer (interleaved vertices, partial runs), part_draws (the
// element buffer by part, each part's shading), lash_cards, eye_shading,
// corneal_cap, globe_interior, pupil_plug (shape_buffer holds those three) and
// lid_margins.
#include "palpebra/render/renderer.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "corneal_cap.hpp"
#include "eye_shading.hpp"
#include "framebuffer.hpp"
#include "gl_program.hpp"
#include "globe_interior.hpp"
#include "lash_cards.hpp"
#include "lid_margins.hpp"
#include "palpebra/eyes/eye_pose.hpp"
#include "palpebra/render/gl_context.hpp"
#include "palpebra/render/mask_label.hpp"
#include "part_draws.hpp"
#include "pupil_plug.hpp"
#include "shaders.hpp"
#include "shape_buffer.hpp"
#include "vertex_buffer.hpp"

namespace palpebra::render {
namespace {

Vec3 srgb_to_linear(const Vec3& c) {
  return Vec3(std::pow(c.x(), 2.2f), std::pow(c.y(), 2.2f), std::pow(c.z(), 2.2f));
}

}  // namespace

struct Renderer::Impl {
  std::array<GLuint, shaders::shade_kind_count> mesh_programs{};
  GLuint mask_program = 0, background_program = 0;
  GLuint vao = 0, vbo = 0, ebo = 0, empty_vao = 0;
  Framebuffer msaa, resolved, mask;
  int samples = 4;
  size_t vertex_count = 0;
  std::vector<PartDraw> parts;
  std::array<EyeShade, 2> eyes;
  HeadRig rig;
  bool has_mesh = false;
  std::vector<float> staging;
  std::vector<uint32_t> sorted_scratch;  // update_vertices' copy of a list that came unsorted
  std::vector<Vec3> normals;  // as uploaded by set_mesh: used when an update's mesh has none
  LidMarginSamples margins;
  // The eye-local shapes (shape_buffer.hpp), each posed by a per-eye model matrix.
  GLuint cap_vao = 0, cap_vbo = 0, cap_ebo = 0;
  // Synthetic corneas for eyes without a cornea part (corneal_cap.hpp).
  std::array<bool, 2> synthetic_cornea{};
  std::array<ShapeRange, 2> cornea_cap{};
  // A dark sphere inside each globe (globe_interior.hpp).
  std::array<ShapeRange, 2> interior{};
  std::array<float, 2> interior_radius{};
  // A black disc closing a whole-globe iris's own pupil hole (pupil_plug.hpp).
  std::array<ShapeRange, 2> plug{};
  std::array<PupilPlug, 2> plug_size{};

  GLint loc(GLuint program, const char* name) const { return glGetUniformLocation(program, name); }

  // set_mesh's steps.
  size_t upload_mesh(const Mesh& mesh);
  void set_eye_shading(const Mesh& mesh);
  void build_eye_shapes(const Mesh& mesh);
};

namespace {
// Eye-local frame to head frame: +Z along the eye's current axis, +Y its up.
Eigen::Matrix4f eye_model(const EyeShade& es) {
  Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
  const Vec3 x = es.up.cross(es.axis).normalized(), y = es.axis.cross(x).normalized();
  model.block<3, 1>(0, 0) = x;
  model.block<3, 1>(0, 1) = y;
  model.block<3, 1>(0, 2) = es.axis;
  model.block<3, 1>(0, 3) = es.centre;
  return model;
}

// Draws the dark globe interiors, and the plugs of whole-globe irises' pupil
// holes, with `program` (which has u_model).
void draw_interiors(Renderer::Impl& m, GLuint program) {
  glBindVertexArray(m.cap_vao);
  for (int e = 0; e < 2; ++e) {
    const ShapeRange& r = m.interior[e];
    if (r.count == 0) continue;
    Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
    model.block<3, 3>(0, 0) *= m.interior_radius[e];
    model.block<3, 1>(0, 3) = m.eyes[e].centre;
    glUniformMatrix4fv(glGetUniformLocation(program, "u_model"), 1, GL_FALSE, model.data());
    glDrawElementsBaseVertex(GL_TRIANGLES, r.count, GL_UNSIGNED_INT, reinterpret_cast<void*>(size_t(r.first) * 4),
                             r.base);
  }
  for (int e = 0; e < 2; ++e) {
    const ShapeRange& r = m.plug[e];
    if (r.count == 0) continue;
    Eigen::Matrix4f model = eye_model(m.eyes[e]);
    model.block<3, 1>(0, 0) *= m.plug_size[e].radius;
    model.block<3, 1>(0, 1) *= m.plug_size[e].radius;
    model.block<3, 1>(0, 3) += m.plug_size[e].depth * m.eyes[e].axis;
    glUniformMatrix4fv(glGetUniformLocation(program, "u_model"), 1, GL_FALSE, model.data());
    glDrawElementsBaseVertex(GL_TRIANGLES, r.count, GL_UNSIGNED_INT, reinterpret_cast<void*>(size_t(r.first) * 4),
                             r.base);
  }
  glBindVertexArray(m.vao);
}
}  // namespace

Result<std::unique_ptr<Renderer>> Renderer::create_headless(int width, int height, const RendererOptions& options) {
  auto ctx = GlContext::create_headless();
  if (!ctx) return ctx.error();
  auto r = std::unique_ptr<Renderer>(new Renderer());
  r->context_ = std::move(ctx.value());
  if (auto ok = r->init(width, height, options); !ok) return ok.error();
  return r;
}

Result<std::unique_ptr<Renderer>> Renderer::create_in_current_context(int width, int height,
                                                                      const RendererOptions& options) {
  auto r = std::unique_ptr<Renderer>(new Renderer());
  if (auto ok = r->init(width, height, options); !ok) return ok.error();
  return r;
}

Result<void> Renderer::init(int width, int height, const RendererOptions& options) {
  const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  if (!version) return Error{"renderer: no current OpenGL context (glGetString(GL_VERSION) is null)"};
  GLint major = 0, minor = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  if (major * 10 + minor < 33)
    return Error{std::string("renderer: OpenGL 3.3 core is needed, the context is ") + version};
  impl_ = std::make_unique<Impl>();
  look_ = options.look;
  GLint max_samples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  impl_->samples = std::clamp(options.msaa_samples, 1, std::max(1, max_samples));
  for (int k = 0; k < shaders::shade_kind_count; ++k) {
    const std::string fs = "#version 330 core\n#define KIND " + std::to_string(k) + "\n" + shaders::mesh_fragment;
    auto mp = link_program(shaders::mesh_vertex, fs.c_str(), ("mesh kind " + std::to_string(k)).c_str());
    if (!mp) return mp.error();
    impl_->mesh_programs[size_t(k)] = *mp;
  }
  auto kp = link_program(shaders::mesh_vertex, shaders::mask_fragment, "mask");
  if (!kp) return kp.error();
  impl_->mask_program = *kp;
  auto bp = link_program(shaders::background_vertex, shaders::background_fragment, "background");
  if (!bp) return bp.error();
  impl_->background_program = *bp;
  glGenVertexArrays(1, &impl_->vao);
  glGenVertexArrays(1, &impl_->empty_vao);
  glGenBuffers(1, &impl_->vbo);
  glGenBuffers(1, &impl_->ebo);
  glGenVertexArrays(1, &impl_->cap_vao);
  glGenBuffers(1, &impl_->cap_vbo);
  glGenBuffers(1, &impl_->cap_ebo);
  return resize(width, height);
}

Renderer::~Renderer() {
  if (!impl_) return;
  if (context_) (void)context_->make_current();
  impl_->msaa.destroy();
  impl_->resolved.destroy();
  impl_->mask.destroy();
  glDeleteBuffers(1, &impl_->vbo);
  glDeleteBuffers(1, &impl_->ebo);
  glDeleteVertexArrays(1, &impl_->vao);
  glDeleteVertexArrays(1, &impl_->empty_vao);
  glDeleteBuffers(1, &impl_->cap_vbo);
  glDeleteBuffers(1, &impl_->cap_ebo);
  glDeleteVertexArrays(1, &impl_->cap_vao);
  for (GLuint p : impl_->mesh_programs) glDeleteProgram(p);
  glDeleteProgram(impl_->mask_program);
  glDeleteProgram(impl_->background_program);
  impl_.reset();
}

Result<void> Renderer::resize(int width, int height) {
  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (width < 1 || height < 1 || width > max_size || height > max_size)
    return Error{"renderer: image size " + std::to_string(width) + "x" + std::to_string(height) +
                 " must be between 1x1 and " + std::to_string(max_size) + "x" + std::to_string(max_size)};
  width_ = width;
  height_ = height;
  if (impl_->samples > 1) {
    if (auto r = impl_->msaa.create(width, height, impl_->samples, GL_RGBA8); !r) return r;
  }
  if (auto r = impl_->resolved.create(width, height, 1, GL_RGBA8); !r) return r;
  if (auto r = impl_->mask.create(width, height, 1, GL_R8); !r) return r;
  return {};
}

std::string Renderer::gl_description() const {
  const char* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  const char* v = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  return std::string(r ? r : "?") + ", OpenGL " + (v ? v : "?") + (context_ ? ", " + context_->platform() : "");
}

Result<void> Renderer::set_mesh(const Mesh& input, const HeadRig& rig) {
  if (const Result<void> ok = validate_mesh(input); !ok) return Error{"renderer: invalid mesh: " + ok.error().message};
  if (input.triangles.empty()) return Error{"renderer: the mesh has no triangles"};
  const Mesh* mesh = &input;
  Mesh with_normals;
  if (input.normals.size() != input.positions.size()) {
    with_normals = input;
    compute_normals(with_normals);
    mesh = &with_normals;
  }
  Impl& m = *impl_;
  m.rig = rig;
  m.vertex_count = mesh->vertex_count();
  m.normals = mesh->normals;
  const size_t bytes = m.upload_mesh(*mesh);
  m.set_eye_shading(*mesh);
  mark_lash_cards(*mesh, m.parts);
  m.build_eye_shapes(*mesh);
  sample_lid_margins(*mesh, m.rig, m.margins);
  m.has_mesh = true;
  upload_ = {m.vertex_count, 1, bytes};
  return {};
}

// The vertex buffer (interleaved position, normal, uv) and the element buffer,
// one draw range per part. Returns the vertex buffer's size in bytes.
size_t Renderer::Impl::upload_mesh(const Mesh& mesh) {
  const std::vector<float> data = interleave_vertices(mesh);
  PartRanges ranges = group_triangles_by_part(mesh);
  parts = std::move(ranges.parts);
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(), GL_DYNAMIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(ranges.indices.size() * sizeof(uint32_t)), ranges.indices.data(),
               GL_STATIC_DRAW);
  describe_vertex_layout();
  glBindVertexArray(0);
  return data.size() * sizeof(float);
}

// Per-eye shading constants from the rig and the mesh as given (eye_shading.hpp).
void Renderer::Impl::set_eye_shading(const Mesh& mesh) {
  const std::array<EyeShading, 2> shading = measure_eye_shading(mesh, rig);
  for (int e = 0; e < 2; ++e) {
    eyes[e] = shading[e].shade;
    plug_size[e] = shading[e].plug;
  }
}

// The eye-local shapes, in one buffer: the synthetic corneal caps of eyes
// without a cornea part, then per eye its dark interior and its pupil plug
// (when its iris is a whole globe with a pupil hole).
void Renderer::Impl::build_eye_shapes(const Mesh& mesh) {
  ShapeBuffer shapes;
  for (int e = 0; e < 2; ++e) {
    const Eyeball& b = rig.eyes[e].eyeball;
    synthetic_cornea[e] = needs_synthetic_cornea(mesh, b, eyes[e].centre, eyes[1 - e].centre);
    cornea_cap[e] = synthetic_cornea[e] ? append_corneal_cap(shapes, b, eyes[e].iris_radius) : shapes.start();
  }
  for (int e = 0; e < 2; ++e) {
    interior_radius[e] = globe_interior_radius(mesh, rig.eyes[e].eyeball);
    interior[e] = append_globe_interior(shapes);
    plug[e] = plug_size[e].radius > 0 ? append_pupil_plug(shapes) : shapes.start();
  }
  upload_shapes(shapes, cap_vao, cap_vbo, cap_ebo);
}

Result<void> Renderer::update_vertices(const Mesh& mesh, std::span<const uint32_t> changed) {
  Impl& m = *impl_;
  if (!m.has_mesh) return Error{"renderer: update_vertices before set_mesh"};
  if (mesh.vertex_count() != m.vertex_count)
    return Error{"renderer: update_vertices got a mesh of " + std::to_string(mesh.vertex_count()) +
                 " vertices, set_mesh had " + std::to_string(m.vertex_count)};
  // The lists callers keep (EyelidEngine::touched_vertices) are sorted once,
  // when they are made: only a list that is not ascending without repeats is
  // sorted here, into a reused copy.
  std::span<const uint32_t> sorted = changed;
  if (std::adjacent_find(changed.begin(), changed.end(), std::greater_equal<uint32_t>()) != changed.end()) {
    m.sorted_scratch.assign(changed.begin(), changed.end());
    std::sort(m.sorted_scratch.begin(), m.sorted_scratch.end());
    m.sorted_scratch.erase(std::unique(m.sorted_scratch.begin(), m.sorted_scratch.end()), m.sorted_scratch.end());
    sorted = m.sorted_scratch;
  }
  if (!sorted.empty() && sorted.back() >= m.vertex_count)
    return Error{"renderer: update_vertices: vertex " + std::to_string(sorted.back()) + " out of range (mesh has " +
                 std::to_string(m.vertex_count) + ")"};
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  upload_ = upload_vertex_runs(mesh, sorted, m.normals, m.staging);
  sample_lid_margins(mesh, m.rig, m.margins);
  return {};
}

void Renderer::set_eye_gaze(const Gaze& gaze) {
  for (int e = 0; e < 2; ++e) {
    const Eyeball& b = impl_->rig.eyes[e].eyeball;
    const Quat q = eye_rotation(b, gaze.eye[e]);
    impl_->eyes[e].axis = (q * b.optical_axis.normalized()).normalized();
    impl_->eyes[e].up = (q * b.up.normalized()).normalized();
  }
}

void Renderer::draw_scene(const Camera& camera, float aspect) {
  Impl& m = *impl_;
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glDisable(GL_BLEND);
  glUseProgram(m.background_program);
  glUniform3fv(m.loc(m.background_program, "u_top"), 1, look_.background_top.data());
  glUniform3fv(m.loc(m.background_program, "u_bottom"), 1, look_.background_bottom.data());
  glBindVertexArray(m.empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  if (!m.has_mesh) return;

  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  const Eigen::Matrix4f vp = camera.projection(aspect) * camera.view();
  // Lights in the camera's frame so every view is lit alike: a warm key from
  // above-left of the camera, a cool fill from the other side, a rim from behind.
  const Vec3 fwd = (camera.target - camera.position).normalized();
  const Vec3 right = fwd.cross(camera.up).normalized();
  const Vec3 up = right.cross(fwd).normalized();
  const Vec3 to_cam = -fwd;
  std::array<Vec3, 3> dirs = {(to_cam * 1.0f + up * 0.75f - right * 0.55f).normalized(),
                              (to_cam * 1.0f + up * 0.1f + right * 0.9f).normalized(),
                              (-to_cam * 0.9f + up * 0.6f + right * 0.3f).normalized()};
  std::array<Vec3, 3> cols = {Vec3(1.05f, 0.98f, 0.90f), Vec3(0.30f, 0.33f, 0.38f), Vec3(0.35f, 0.35f, 0.38f)};
  const Vec3 skin = srgb_to_linear(look_.skin_colour), iris = srgb_to_linear(look_.iris_colour);
  std::array<Vec3, 2> centre, axis, eye_up;
  std::array<float, 2> radius, limbus, iris_r, pupil_r;
  for (int e = 0; e < 2; ++e) {
    centre[e] = m.eyes[e].centre;
    axis[e] = m.eyes[e].axis;
    eye_up[e] = m.eyes[e].up;
    radius[e] = m.eyes[e].radius;
    limbus[e] = m.eyes[e].limbus_radius;
    iris_r[e] = m.eyes[e].iris_radius;
    pupil_r[e] = m.eyes[e].pupil_radius;
  }
  // Each part kind has its own program; set the shared uniforms of the
  // programs this frame uses.
  std::array<bool, shaders::shade_kind_count> ready{};
  const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
  auto use = [&](int shade) {
    const GLuint p = m.mesh_programs[size_t(shade)];
    glUseProgram(p);
    if (ready[size_t(shade)]) return;
    ready[size_t(shade)] = true;
    glUniformMatrix4fv(m.loc(p, "u_view_proj"), 1, GL_FALSE, vp.data());
    glUniformMatrix4fv(m.loc(p, "u_model"), 1, GL_FALSE, identity.data());
    glUniform3fv(m.loc(p, "u_camera"), 1, camera.position.data());
    glUniform3fv(m.loc(p, "u_light_dir"), 3, dirs[0].data());
    glUniform3fv(m.loc(p, "u_light_col"), 3, cols[0].data());
    glUniform3fv(m.loc(p, "u_skin_colour"), 1, skin.data());
    glUniform3fv(m.loc(p, "u_iris_colour"), 1, iris.data());
    glUniform1f(m.loc(p, "u_lid_shadow"), look_.lid_shadow);
    glUniform3fv(m.loc(p, "u_eye_centre"), 2, centre[0].data());
    glUniform3fv(m.loc(p, "u_eye_axis"), 2, axis[0].data());
    glUniform3fv(m.loc(p, "u_eye_up"), 2, eye_up[0].data());
    glUniform1fv(m.loc(p, "u_eye_radius"), 2, radius.data());
    glUniform1fv(m.loc(p, "u_limbus_radius"), 2, limbus.data());
    glUniform1fv(m.loc(p, "u_iris_radius"), 2, iris_r.data());
    glUniform1fv(m.loc(p, "u_pupil_radius"), 2, pupil_r.data());
    glUniform1i(m.loc(p, "u_margin_count"), m.margins.count);
    glUniform3fv(m.loc(p, "u_upper"), 2 * shaders::kMarginSamples, m.margins.upper[0].data());
    glUniform3fv(m.loc(p, "u_lower"), 2 * shaders::kMarginSamples, m.margins.lower[0].data());
  };
  glBindVertexArray(m.vao);
  for (const PartDraw& d : m.parts) {
    if (d.role != Role::opaque || d.count == 0) continue;
    use(d.shade);
    glDrawElements(GL_TRIANGLES, GLsizei(d.count), GL_UNSIGNED_INT, reinterpret_cast<void*>(size_t(d.first) * 4));
  }
  use(shaders::shade_pupil);
  draw_interiors(m, m.mesh_programs[shaders::shade_pupil]);
  glUniformMatrix4fv(m.loc(m.mesh_programs[shaders::shade_pupil], "u_model"), 1, GL_FALSE, identity.data());
  // Clear layers last, blended (premultiplied alpha), without writing depth.
  glEnable(GL_BLEND);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  glDepthFunc(GL_LEQUAL);
  // back to front by layer: tear films, corneas, then lash cards in front
  for (int layer : {int(shaders::shade_wet_film), int(shaders::shade_cornea), int(shaders::shade_lash_card)}) {
    glBindVertexArray(m.vao);
    for (const PartDraw& d : m.parts) {
      if (d.role != Role::transparent || d.count == 0 || d.shade != layer) continue;
      use(d.shade);
      glDrawElements(GL_TRIANGLES, GLsizei(d.count), GL_UNSIGNED_INT, reinterpret_cast<void*>(size_t(d.first) * 4));
    }
    if (layer != shaders::shade_cornea) continue;
    for (int e = 0; e < 2; ++e) {
      const ShapeRange& cap = m.cornea_cap[e];
      if (!m.synthetic_cornea[e] || cap.count == 0) continue;
      use(shaders::shade_cornea);
      const Eigen::Matrix4f model = eye_model(m.eyes[e]);
      const GLuint p = m.mesh_programs[shaders::shade_cornea];
      glUniformMatrix4fv(m.loc(p, "u_model"), 1, GL_FALSE, model.data());
      glBindVertexArray(m.cap_vao);
      glDrawElementsBaseVertex(GL_TRIANGLES, cap.count, GL_UNSIGNED_INT, reinterpret_cast<void*>(size_t(cap.first) * 4),
                               cap.base);
      glUniformMatrix4fv(m.loc(p, "u_model"), 1, GL_FALSE, identity.data());
    }
  }
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glBindVertexArray(0);
}

Image Renderer::render(const Camera& camera) {
  if (context_) (void)context_->make_current();
  Impl& m = *impl_;
  const GLuint target = m.samples > 1 ? m.msaa.fbo : m.resolved.fbo;
  glBindFramebuffer(GL_FRAMEBUFFER, target);
  glViewport(0, 0, width_, height_);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  draw_scene(camera, float(width_) / float(height_));
  if (m.samples > 1) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m.msaa.fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m.resolved.fbo);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return read_back(m.resolved.fbo, width_, height_, GL_RGB, 3);
}

Image Renderer::render_mask(const Camera& camera) {
  if (context_) (void)context_->make_current();
  Impl& m = *impl_;
  glBindFramebuffer(GL_FRAMEBUFFER, m.mask.fbo);
  glViewport(0, 0, width_, height_);
  glClearColor(0, 0, 0, 0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  if (m.has_mesh) {
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glUseProgram(m.mask_program);
    const Eigen::Matrix4f vp = camera.projection(float(width_) / float(height_)) * camera.view();
    const GLuint kp = m.mask_program;
    glUniformMatrix4fv(m.loc(kp, "u_view_proj"), 1, GL_FALSE, vp.data());
    const Eigen::Matrix4f identity = Eigen::Matrix4f::Identity();
    glUniformMatrix4fv(m.loc(kp, "u_model"), 1, GL_FALSE, identity.data());
    std::array<Vec3, 2> centre{m.eyes[0].centre, m.eyes[1].centre}, axis{m.eyes[0].axis, m.eyes[1].axis};
    std::array<float, 2> iris_r{m.eyes[0].iris_radius, m.eyes[1].iris_radius};
    std::array<float, 2> pupil_r{m.eyes[0].pupil_radius, m.eyes[1].pupil_radius};
    glUniform3fv(m.loc(kp, "u_eye_centre"), 2, centre[0].data());
    glUniform3fv(m.loc(kp, "u_eye_axis"), 2, axis[0].data());
    glUniform1fv(m.loc(kp, "u_iris_radius"), 2, iris_r.data());
    glUniform1fv(m.loc(kp, "u_pupil_radius"), 2, pupil_r.data());
    const GLint label = m.loc(m.mask_program, "u_label");
    glBindVertexArray(m.vao);
    for (const PartDraw& d : m.parts) {
      if (d.role != Role::opaque || d.count == 0) continue;  // cornea and films are see-through
      glUniform1i(label, int(d.label));
      glDrawElements(GL_TRIANGLES, GLsizei(d.count), GL_UNSIGNED_INT, reinterpret_cast<void*>(size_t(d.first) * 4));
    }
    glUniform1i(label, int(MaskLabel::pupil));  // seen through a hole in the eye: the pupil
    draw_interiors(m, kp);
    glBindVertexArray(0);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return read_back(m.mask.fbo, width_, height_, GL_RED, 1);
}

void Renderer::draw(const Camera& camera, const Viewport& viewport) {
  glViewport(viewport.x, viewport.y, viewport.width, viewport.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(viewport.x, viewport.y, viewport.width, viewport.height);
  glClear(GL_DEPTH_BUFFER_BIT);
  draw_scene(camera, float(viewport.width) / float(std::max(viewport.height, 1)));
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace palpebra::render
