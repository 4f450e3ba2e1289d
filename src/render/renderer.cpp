// The OpenGL 3.3 core renderer: mesh upload, partial updates, shaded and mask passes.
#include "palpebra/render/renderer.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <limits>

#include "palpebra/eyes/eye_pose.hpp"
#include "palpebra/head/iris_aperture.hpp"
#include "palpebra/render/gl_context.hpp"
#include "palpebra/render/mask_label.hpp"
#include "shaders.hpp"

namespace palpebra::render {
namespace {

constexpr int kFloatsPerVertex = 8;  // position, normal, uv

Result<GLuint> compile(GLenum type, const char* source, const char* name) {
  GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    glDeleteShader(s);
    return Error{std::string("renderer: shader '") + name + "' does not compile: " + log};
  }
  return s;
}

Result<GLuint> link(const char* vs, const char* fs, const char* name) {
  auto v = compile(GL_VERTEX_SHADER, vs, name);
  if (!v) return v.error();
  auto f = compile(GL_FRAGMENT_SHADER, fs, name);
  if (!f) return f.error();
  GLuint p = glCreateProgram();
  glAttachShader(p, *v);
  glAttachShader(p, *f);
  glLinkProgram(p);
  glDeleteShader(*v);
  glDeleteShader(*f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[4096] = {};
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    glDeleteProgram(p);
    return Error{std::string("renderer: program '") + name + "' does not link: " + log};
  }
  return p;
}

Vec3 srgb_to_linear(const Vec3& c) {
  return Vec3(std::pow(c.x(), 2.2f), std::pow(c.y(), 2.2f), std::pow(c.z(), 2.2f));
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// How a part is drawn.
enum class Role { opaque, transparent, hidden };

struct PartDraw {
  uint32_t first = 0;  // first index in the element buffer
  uint32_t count = 0;  // index count
  int shade = shaders::shade_other;
  MaskLabel label = MaskLabel::other;
  Role role = Role::opaque;
};

PartDraw classify(const Part& part) {
  PartDraw d;
  const std::string n = lower(part.name);
  auto has = [&](const char* s) { return n.find(s) != std::string::npos; };
  d.label = mask_label_of(part.kind);
  switch (part.kind) {
    case PartKind::skin: d.shade = shaders::shade_skin; break;
    case PartKind::sclera: d.shade = shaders::shade_sclera; break;
    case PartKind::iris: d.shade = shaders::shade_iris; break;
    case PartKind::pupil: d.shade = shaders::shade_pupil; break;
    case PartKind::cornea: d.shade = shaders::shade_cornea; d.role = Role::transparent; break;
    case PartKind::lid_margin: d.shade = shaders::shade_lid_margin; break;
    case PartKind::lashes: d.shade = shaders::shade_lashes; break;
    case PartKind::teeth: d.shade = shaders::shade_other; break;
    case PartKind::other:
      d.shade = shaders::shade_other;
      // Scanned heads carry helper shells around the eye: occlusion and blend
      // shells are textured shadows we replace with our own; hide them. Tear
      // films are drawn as a clear wet layer.
      if (has("occlusion") || has("blend") || has("shadow")) d.role = Role::hidden;
      if (has("lacrimal") || has("tear") || has("fluid") || has("wet")) {
        d.shade = shaders::shade_wet_film;
        d.role = Role::transparent;
      }
      break;
  }
  return d;
}

struct Framebuffer {
  GLuint fbo = 0, colour = 0, depth = 0;
  void destroy() {
    if (fbo) glDeleteFramebuffers(1, &fbo);
    if (colour) glDeleteRenderbuffers(1, &colour);
    if (depth) glDeleteRenderbuffers(1, &depth);
    fbo = colour = depth = 0;
  }
  Result<void> create(int w, int h, int samples, GLenum format) {
    destroy();
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glGenRenderbuffers(1, &colour);
    glBindRenderbuffer(GL_RENDERBUFFER, colour);
    if (samples > 1) glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, w, h);
    else glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour);
    glGenRenderbuffers(1, &depth);
    glBindRenderbuffer(GL_RENDERBUFFER, depth);
    if (samples > 1) glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, w, h);
    else glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE)
      return Error{"renderer: offscreen framebuffer " + std::to_string(w) + "x" + std::to_string(h) + " with " +
                   std::to_string(samples) + " samples is incomplete (status 0x" + std::to_string(status) + ")"};
    return {};
  }
};

struct EyeShade {
  Vec3 centre = Vec3::Zero();
  float radius = 12;
  Vec3 axis = Vec3::UnitZ();
  Vec3 up = Vec3::UnitY();
  float limbus_radius = 5.75f, iris_radius = 6.0f, pupil_radius = 1.75f;
};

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
  std::vector<Vec3> normals;  // as uploaded by set_mesh: used when an update's mesh has none
  std::array<Vec3, 2 * shaders::kMarginSamples> upper{}, lower{};
  int margin_count = 0;
  // Synthetic corneas for heads without a cornea part (eye-local caps, posed
  // by a per-eye model matrix).
  GLuint cap_vao = 0, cap_vbo = 0, cap_ebo = 0;
  std::array<GLsizei, 2> cap_count{};
  std::array<GLint, 2> cap_base{};
  std::array<bool, 2> synthetic_cornea{};
  std::array<GLsizei, 2> cap_first_index{};
  // A dark sphere inside each globe: whatever is seen through a hole in the
  // eye's surfaces (scanned irises with an open pupil) is the dark interior.
  std::array<GLsizei, 2> interior_first{}, interior_count{};
  std::array<GLint, 2> interior_base{};
  std::array<float, 2> interior_radius{};
  // A black disc closing a whole-globe iris's own pupil hole (eye-local, +Z the
  // iris axis), the size of the drawn pupil, so the scan's hole never shows
  // beside it nor the globe's inside through it.
  std::array<GLsizei, 2> plug_first{}, plug_count{};
  std::array<GLint, 2> plug_base{};
  std::array<float, 2> plug_depth{}, plug_radius{};

  GLint loc(GLuint program, const char* name) const { return glGetUniformLocation(program, name); }

  void refresh_margins(const Mesh& mesh) {
    margin_count = 0;
    for (const EyeRig& e : rig.eyes)
      if (e.upper_margin.size() < 2 || e.lower_margin.size() < 2) return;
    const int k = shaders::kMarginSamples;
    auto sample = [&](const std::vector<uint32_t>& m, std::array<Vec3, 2 * shaders::kMarginSamples>& out, int eye) {
      for (int i = 0; i < k; ++i) {
        const float s = float(i) / float(k - 1) * float(m.size() - 1);
        const size_t a = std::min(static_cast<size_t>(s), m.size() - 2);
        const float t = s - float(a);
        out[eye * k + i] = (1 - t) * mesh.positions[m[a]] + t * mesh.positions[m[a + 1]];
      }
    };
    for (int e = 0; e < 2; ++e) {
      for (uint32_t v : rig.eyes[e].upper_margin) if (v >= mesh.vertex_count()) return;
      for (uint32_t v : rig.eyes[e].lower_margin) if (v >= mesh.vertex_count()) return;
      sample(rig.eyes[e].upper_margin, upper, e);
      sample(rig.eyes[e].lower_margin, lower, e);
    }
    margin_count = k;
  }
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
    if (m.interior_count[e] == 0) continue;
    Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
    model.block<3, 3>(0, 0) *= m.interior_radius[e];
    model.block<3, 1>(0, 3) = m.eyes[e].centre;
    glUniformMatrix4fv(glGetUniformLocation(program, "u_model"), 1, GL_FALSE, model.data());
    glDrawElementsBaseVertex(GL_TRIANGLES, m.interior_count[e], GL_UNSIGNED_INT,
                             reinterpret_cast<void*>(size_t(m.interior_first[e]) * 4), m.interior_base[e]);
  }
  for (int e = 0; e < 2; ++e) {
    if (m.plug_count[e] == 0) continue;
    Eigen::Matrix4f model = eye_model(m.eyes[e]);
    model.block<3, 1>(0, 0) *= m.plug_radius[e];
    model.block<3, 1>(0, 1) *= m.plug_radius[e];
    model.block<3, 1>(0, 3) += m.plug_depth[e] * m.eyes[e].axis;
    glUniformMatrix4fv(glGetUniformLocation(program, "u_model"), 1, GL_FALSE, model.data());
    glDrawElementsBaseVertex(GL_TRIANGLES, m.plug_count[e], GL_UNSIGNED_INT,
                             reinterpret_cast<void*>(size_t(m.plug_first[e]) * 4), m.plug_base[e]);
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
    auto mp = link(shaders::mesh_vertex, fs.c_str(), ("mesh kind " + std::to_string(k)).c_str());
    if (!mp) return mp.error();
    impl_->mesh_programs[size_t(k)] = *mp;
  }
  auto kp = link(shaders::mesh_vertex, shaders::mask_fragment, "mask");
  if (!kp) return kp.error();
  impl_->mask_program = *kp;
  auto bp = link(shaders::background_vertex, shaders::background_fragment, "background");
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
  // Vertex buffer: interleaved position, normal, uv.
  std::vector<float> data(m.vertex_count * kFloatsPerVertex, 0.f);
  const bool uvs = mesh->uvs.size() == m.vertex_count;
  for (size_t i = 0; i < m.vertex_count; ++i) {
    float* d = &data[i * kFloatsPerVertex];
    for (int k = 0; k < 3; ++k) d[k] = mesh->positions[i][k];
    for (int k = 0; k < 3; ++k) d[3 + k] = mesh->normals[i][k];
    if (uvs) { d[6] = mesh->uvs[i].x(); d[7] = mesh->uvs[i].y(); }
  }
  // Index buffer: triangles grouped by part, one draw range per part.
  const size_t part_count = std::max<size_t>(mesh->parts.size(), 1);
  std::vector<std::vector<uint32_t>> by_part(part_count);
  for (size_t t = 0; t < mesh->triangle_count(); ++t) {
    const uint16_t p = std::min<uint16_t>(mesh->part_of(t), static_cast<uint16_t>(part_count - 1));
    by_part[p].insert(by_part[p].end(), mesh->triangles[t].begin(), mesh->triangles[t].end());
  }
  std::vector<uint32_t> indices;
  m.parts.clear();
  for (size_t p = 0; p < part_count; ++p) {
    PartDraw d = mesh->parts.empty() ? classify(Part{"mesh", PartKind::skin}) : classify(mesh->parts[p]);
    d.first = static_cast<uint32_t>(indices.size());
    d.count = static_cast<uint32_t>(by_part[p].size());
    indices.insert(indices.end(), by_part[p].begin(), by_part[p].end());
    m.parts.push_back(d);
  }
  glBindVertexArray(m.vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(), GL_DYNAMIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices.size() * sizeof(uint32_t)), indices.data(), GL_STATIC_DRAW);
  const GLsizei stride = kFloatsPerVertex * sizeof(float);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(0));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(3 * sizeof(float)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(6 * sizeof(float)));
  glBindVertexArray(0);

  // Per-eye shading constants from the rig and the rest mesh: iris and pupil
  // radii are the largest distance of their vertices from the line of sight.
  for (int e = 0; e < 2; ++e) {
    const Eyeball& b = rig.eyes[e].eyeball;
    EyeShade& s = m.eyes[e];
    s.centre = b.centre;
    s.radius = b.radius_mm;
    s.axis = b.optical_axis.normalized();
    s.up = b.up.normalized();
    s.limbus_radius = 0.5f * b.cornea_diameter_mm;
    s.iris_radius = s.limbus_radius;
    s.pupil_radius = 0.3f * s.limbus_radius;
  }
  // The mesh may come posed: take each eye's current axis from the centroid of
  // its iris and pupil vertices, and measure the radii about that axis.
  auto eye_vertices = [&](PartKind kind, int eye) {
    std::vector<uint32_t> out;
    const Vec3& c = m.eyes[eye].centre;
    const Vec3& other = m.eyes[1 - eye].centre;
    for (uint32_t v : mesh->vertices_of_kind(kind))
      if ((mesh->positions[v] - c).norm() <= (mesh->positions[v] - other).norm()) out.push_back(v);
    return out;
  };
  for (int e = 0; e < 2; ++e) {
    EyeShade& s = m.eyes[e];
    const std::vector<uint32_t> iris = eye_vertices(PartKind::iris, e), pupil = eye_vertices(PartKind::pupil, e);
    Vec3 sum = Vec3::Zero();
    for (uint32_t v : iris) sum += mesh->positions[v] - s.centre;
    for (uint32_t v : pupil) sum += mesh->positions[v] - s.centre;
    const size_t count = iris.size() + pupil.size();
    // A whole-globe iris part has its centroid near the centre: its axis is that
    // of its front, measured on the mesh as given (posed or not), and its pupil
    // is the aperture in that front (iris_aperture.hpp), so the drawn pupil
    // covers the scan's own pupil hole however the eye is turned.
    // (It wraps around the centre: the mean unit direction to its vertices is
    // short, as eyeball_detection.hpp tells a whole shell.)
    Vec3 wrap = Vec3::Zero();
    for (uint32_t v : iris) wrap += (mesh->positions[v] - s.centre).normalized();
    const bool whole_globe_iris =
        !iris.empty() ? wrap.norm() < 0.5f * float(iris.size()) : !(count > 0 && sum.norm() / float(count) > 0.3f * s.radius);
    IrisAperture aperture;
    if (whole_globe_iris && !iris.empty()) aperture = measure_iris_aperture(*mesh, rig.eyes[e].eyeball);
    const Vec3 axis = !whole_globe_iris ? Vec3(sum.normalized()) : aperture.found ? aperture.axis : s.axis;
    if (axis != s.axis) {
      const Quat q = Quat::FromTwoVectors(s.axis, axis);
      s.axis = axis;
      s.up = (q * s.up).normalized();
    }
    auto radius = [&](const std::vector<uint32_t>& vs) {
      float r = 0;
      for (uint32_t v : vs) {
        const Vec3 rel = mesh->positions[v] - s.centre;
        if (rel.dot(s.axis) > 0) r = std::max(r, (rel - rel.dot(s.axis) * s.axis).norm());
      }
      return std::round(r * 100) / 100;  // to 0.01 mm: the same whether the mesh came posed or at rest
    };
    // An iris part wider than 0.7 globe radii is a whole textured inner globe:
    // keep the limbus from the rig for its iris.
    if (float r = radius(iris); r > 1.f && r < 0.7f * s.radius) s.iris_radius = r;
    m.plug_radius[e] = 0;
    if (float r = radius(pupil); r > 0.3f) s.pupil_radius = r;
    else if (aperture.pupil_radius_mm > 0.3f) {
      s.pupil_radius = std::round(aperture.pupil_radius_mm * 100) / 100;
      // Just behind the hole's rim and a little wider than it: the iris's front
      // hides the plug's edge, and rays through the hole at any angle meet it.
      m.plug_radius[e] = s.pupil_radius + 0.3f;
      m.plug_depth[e] = std::round(aperture.pupil_depth_mm * 100) / 100 - 0.05f;
    } else s.pupil_radius = 0.29f * s.iris_radius;  // iris parts that carry the pupil in a texture
  }
  // Lashes: thin geometric strands are drawn as they are; wide cards (scanned
  // heads texture their lashes onto strips) get procedural strands.
  for (size_t p = 0; p < m.parts.size() && !mesh->parts.empty(); ++p) {
    if (mesh->parts[p].kind != PartKind::lashes) continue;
    std::vector<float> shortest;
    for (size_t t = 0; t < mesh->triangle_count(); ++t) {
      if (mesh->part_of(t) != p) continue;
      const Triangle& tri = mesh->triangles[t];
      float e = std::numeric_limits<float>::max();
      for (int k = 0; k < 3; ++k) e = std::min(e, (mesh->positions[tri[k]] - mesh->positions[tri[(k + 1) % 3]]).norm());
      shortest.push_back(e);
    }
    if (shortest.empty()) continue;
    std::nth_element(shortest.begin(), shortest.begin() + shortest.size() / 2, shortest.end());
    if (shortest[shortest.size() / 2] > 0.25f) {
      m.parts[p].shade = shaders::shade_lash_card;
      m.parts[p].role = Role::transparent;
    }
  }
  // Eyes without a cornea part get a synthetic corneal cap from the eyeball's
  // parameters, so every head has its highlight and its clear dome.
  std::vector<float> cap_data;
  std::vector<uint32_t> cap_indices;
  for (int e = 0; e < 2; ++e) {
    bool has = false;
    const Vec3& c = m.eyes[e].centre;
    const Vec3& other = m.eyes[1 - e].centre;
    for (uint32_t v : mesh->vertices_of_kind(PartKind::cornea))
      if ((mesh->positions[v] - c).norm() <= (mesh->positions[v] - other).norm()) { has = true; break; }
    m.synthetic_cornea[e] = !has && rig.eyes[e].eyeball.radius_mm > 1;
    m.cap_base[e] = GLint(cap_data.size() / kFloatsPerVertex);
    m.cap_count[e] = 0;
    if (!m.synthetic_cornea[e]) continue;
    const Eyeball& b = rig.eyes[e].eyeball;
    const float cr = b.cornea_radius_mm, off = b.apex_distance_mm() - cr;
    const float half = std::max(0.5f * b.cornea_diameter_mm, m.eyes[e].iris_radius + 0.2f);
    const float cap = std::asin(std::min(half / cr, 1.0f));
    const int rings = 12, segs = 48;
    const uint32_t base = uint32_t(cap_data.size() / kFloatsPerVertex) - uint32_t(m.cap_base[e]);
    for (int i = 0; i <= rings; ++i)
      for (int j = 0; j <= segs; ++j) {
        const float t = cap * float(i) / rings, ph = 2 * float(kPi) * float(j) / segs;
        const Vec3 n(std::sin(t) * std::cos(ph), std::sin(t) * std::sin(ph), std::cos(t));
        const Vec3 p = Vec3(0, 0, off) + cr * n;
        cap_data.insert(cap_data.end(), {p.x(), p.y(), p.z(), n.x(), n.y(), n.z(), float(j) / segs, float(i) / rings});
      }
    for (int i = 0; i < rings; ++i)
      for (int j = 0; j < segs; ++j) {
        const uint32_t a = base + uint32_t(i * (segs + 1) + j), d = a + segs + 1;
        cap_indices.insert(cap_indices.end(), {a, d, d + 1, a, d + 1, a + 1});
        m.cap_count[e] += 6;
      }
  }
  const GLsizei caps_end = GLsizei(cap_indices.size());
  for (int e = 0; e < 2; ++e) {
    const Eyeball& b = rig.eyes[e].eyeball;
    float rmin = b.radius_mm;
    for (uint32_t v : b.vertices)
      if (v < mesh->vertex_count()) rmin = std::min(rmin, (mesh->positions[v] - b.centre).norm());
    m.interior_radius[e] = 0.75f * rmin;
    m.interior_base[e] = GLint(cap_data.size() / kFloatsPerVertex);
    m.interior_first[e] = GLsizei(cap_indices.size());
    const int rings = 12, segs = 24;
    for (int i = 0; i <= rings; ++i)
      for (int j = 0; j <= segs; ++j) {
        const float t = float(kPi) * float(i) / rings, ph = 2 * float(kPi) * float(j) / segs;
        const Vec3 n(std::sin(t) * std::cos(ph), std::sin(t) * std::sin(ph), std::cos(t));
        cap_data.insert(cap_data.end(), {n.x(), n.y(), n.z(), n.x(), n.y(), n.z(), 0.f, 0.f});
      }
    for (int i = 0; i < rings; ++i)
      for (int j = 0; j < segs; ++j) {
        const uint32_t a = uint32_t(i * (segs + 1) + j), d = a + segs + 1;
        cap_indices.insert(cap_indices.end(), {a, d, d + 1, a, d + 1, a + 1});
      }
    m.interior_count[e] = GLsizei(cap_indices.size()) - m.interior_first[e];
    // The pupil plug: a unit disc at z = 0 facing +Z, scaled and placed per frame.
    m.plug_base[e] = GLint(cap_data.size() / kFloatsPerVertex);
    m.plug_first[e] = GLsizei(cap_indices.size());
    m.plug_count[e] = 0;
    if (m.plug_radius[e] <= 0) continue;
    const int plug_segs = 48;
    cap_data.insert(cap_data.end(), {0.f, 0.f, 0.f, 0.f, 0.f, 1.f, 0.5f, 0.5f});
    for (int j = 0; j < plug_segs; ++j) {
      const float ph = 2 * float(kPi) * float(j) / plug_segs;
      cap_data.insert(cap_data.end(), {std::cos(ph), std::sin(ph), 0.f, 0.f, 0.f, 1.f, 0.f, 0.f});
    }
    for (int j = 0; j < plug_segs; ++j)
      cap_indices.insert(cap_indices.end(), {0u, uint32_t(1 + j), uint32_t(1 + (j + 1) % plug_segs)});
    m.plug_count[e] = GLsizei(cap_indices.size()) - m.plug_first[e];
  }
  (void)caps_end;
  glBindVertexArray(m.cap_vao);
  glBindBuffer(GL_ARRAY_BUFFER, m.cap_vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(cap_data.size() * sizeof(float)), cap_data.data(), GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.cap_ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(cap_indices.size() * sizeof(uint32_t)), cap_indices.data(), GL_STATIC_DRAW);
  for (GLuint a = 0; a < 3; ++a) glEnableVertexAttribArray(a);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(0));
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(3 * sizeof(float)));
  glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(6 * sizeof(float)));
  glBindVertexArray(0);
  m.cap_first_index = {0, GLsizei(m.cap_count[0])};

  m.refresh_margins(*mesh);
  m.has_mesh = true;
  upload_ = {m.vertex_count, 1, data.size() * sizeof(float)};
  return {};
}

Result<void> Renderer::update_vertices(const Mesh& mesh, std::span<const uint32_t> changed) {
  Impl& m = *impl_;
  if (!m.has_mesh) return Error{"renderer: update_vertices before set_mesh"};
  if (mesh.vertex_count() != m.vertex_count)
    return Error{"renderer: update_vertices got a mesh of " + std::to_string(mesh.vertex_count()) +
                 " vertices, set_mesh had " + std::to_string(m.vertex_count)};
  const bool normals = mesh.normals.size() == mesh.positions.size();
  std::vector<uint32_t> sorted(changed.begin(), changed.end());
  std::sort(sorted.begin(), sorted.end());
  sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
  if (!sorted.empty() && sorted.back() >= m.vertex_count)
    return Error{"renderer: update_vertices: vertex " + std::to_string(sorted.back()) + " out of range (mesh has " +
                 std::to_string(m.vertex_count) + ")"};
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  upload_ = {};
  const size_t stride = kFloatsPerVertex * sizeof(float);
  size_t i = 0;
  while (i < sorted.size()) {
    size_t j = i + 1;
    while (j < sorted.size() && sorted[j] == sorted[j - 1] + 1) ++j;
    const uint32_t first = sorted[i];
    const size_t n = j - i;
    // Positions and normals only: UVs never change after set_mesh, but they sit
    // inside the run, so the run re-sends them from the staging copy.
    m.staging.resize(n * kFloatsPerVertex);
    for (size_t k = 0; k < n; ++k) {
      const uint32_t v = first + static_cast<uint32_t>(k);
      float* d = &m.staging[k * kFloatsPerVertex];
      for (int c = 0; c < 3; ++c) d[c] = mesh.positions[v][c];
      const Vec3& n = normals ? mesh.normals[v] : m.normals[v];
      for (int c = 0; c < 3; ++c) d[3 + c] = n[c];
      if (mesh.uvs.size() == mesh.positions.size()) { d[6] = mesh.uvs[v].x(); d[7] = mesh.uvs[v].y(); }
      else { d[6] = d[7] = 0; }
    }
    glBufferSubData(GL_ARRAY_BUFFER, GLintptr(first * stride), GLsizeiptr(n * stride), m.staging.data());
    upload_.vertices += n;
    upload_.runs += 1;
    upload_.bytes += n * stride;
    i = j;
  }
  m.refresh_margins(mesh);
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
    glUniform1i(m.loc(p, "u_margin_count"), m.margin_count);
    glUniform3fv(m.loc(p, "u_upper"), 2 * shaders::kMarginSamples, m.upper[0].data());
    glUniform3fv(m.loc(p, "u_lower"), 2 * shaders::kMarginSamples, m.lower[0].data());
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
      if (!m.synthetic_cornea[e] || m.cap_count[e] == 0) continue;
      use(shaders::shade_cornea);
      const EyeShade& es = m.eyes[e];
      Eigen::Matrix4f model = Eigen::Matrix4f::Identity();
      const Vec3 x = es.up.cross(es.axis).normalized(), y = es.axis.cross(x).normalized();
      model.block<3, 1>(0, 0) = x;
      model.block<3, 1>(0, 1) = y;
      model.block<3, 1>(0, 2) = es.axis;
      model.block<3, 1>(0, 3) = es.centre;
      const GLuint p = m.mesh_programs[shaders::shade_cornea];
      glUniformMatrix4fv(m.loc(p, "u_model"), 1, GL_FALSE, model.data());
      glBindVertexArray(m.cap_vao);
      glDrawElementsBaseVertex(GL_TRIANGLES, m.cap_count[e], GL_UNSIGNED_INT,
                               reinterpret_cast<void*>(size_t(m.cap_first_index[e]) * 4), m.cap_base[e]);
      glUniformMatrix4fv(m.loc(p, "u_model"), 1, GL_FALSE, identity.data());
    }
  }
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glBindVertexArray(0);
}

namespace {
Image read_back(GLuint fbo, int w, int h, GLenum format, int channels) {
  Image img(w, h, channels);
  std::vector<uint8_t> raw(size_t(w) * h * channels);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, format, GL_UNSIGNED_BYTE, raw.data());
  const size_t row = size_t(w) * channels;
  for (int y = 0; y < h; ++y) std::memcpy(&img.pixels[size_t(y) * row], &raw[size_t(h - 1 - y) * row], row);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  return img;
}
}  // namespace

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
