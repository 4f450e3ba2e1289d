// palpebra/render/renderer.hpp: the one OpenGL 3.3 core renderer of palpebra.
//
// The same Renderer draws headless (its own EGL context, into a multisampled
// framebuffer that is resolved and read back) and into a window's default
// framebuffer (the viewer creates the GLFW context, then a Renderer in it).
// Context creation is separate from drawing: see create_headless and
// create_in_current_context.
//
// The mesh is uploaded once by set_mesh (one vertex buffer, one index range per
// part); update_vertices then sends only the vertices that changed (lid region,
// eyeballs) with glBufferSubData over contiguous runs. Positions are taken as
// given (the caller poses eyes and lids into the Mesh); set_eye_gaze only tells
// the shaders where each eye looks, for the iris pattern and the limbal ring.
//
// Shading: skin with wrap lighting (per-channel, red scatters further) and a
// subtle specular; a wet, specular line where skin touches the globe (lid margin
// and tear meniscus); sclera off-white with limbal and corner darkening; a
// procedural fibrous iris (colour parameter) from the position about each eye's
// line of sight; a black pupil; a clear cornea with Fresnel reflection and a
// highlight, drawn last and blended; soft shadow of the upper lid on the globe
// (from the upper and lower margins given by the rig). Output is deterministic.
// A scan's iris that is a whole inner globe (ICT-FaceKit) takes its axis and
// pupil from the aperture in its front (head/iris_aperture.hpp), measured on
// the mesh as given; a black disc, turned with the eye, closes that aperture so
// the drawn pupil and the scan's own pupil hole are one, at any gaze. The mask
// labels the drawn pupil pupil.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "palpebra/error.hpp"
#include "palpebra/eyes/gaze.hpp"
#include "palpebra/geometry/mesh.hpp"
#include "palpebra/head/head_rig.hpp"
#include "palpebra/render/camera.hpp"
#include "palpebra/render/image.hpp"
#include "palpebra/render/lighting.hpp"

namespace palpebra::render {

class GlContext;

// How things look. Colours are sRGB in [0, 1].
struct Look {
  Vec3 iris_colour{0.33f, 0.47f, 0.60f};   // the iris's mid tone (blue-grey by default)
  Vec3 skin_colour{0.86f, 0.66f, 0.57f};
  Vec3 background_top{0.16f, 0.17f, 0.19f};
  Vec3 background_bottom{0.06f, 0.06f, 0.07f};
  float lid_shadow = 1.0f;                 // 0 turns the lid shadow off, 1 is the default strength
};

// How much each frame may cost (`--quality fast|high`; docs/rendering.md has
// the costs measured on llvmpipe):
//   fast  the viewer's default: no multisampling; the skin lit per vertex
//         (one wrapped key light, fill and rim as Lambert terms); the eyes per
//         fragment without the sclera's vessels and with two iris octaves
//   high  demo's, animate's and render's default: every term per fragment;
//         4x multisampling for stills, none for video frames (on llvmpipe
//         4x multisampling costs about 4x a frame)
enum class Quality { fast, high };
// "fast" / "high"; parse_quality gives an Error naming the text for anything else.
const char* quality_name(Quality quality);
Result<Quality> parse_quality(std::string_view text);

struct RendererOptions {
  int msaa_samples = 4;  // 1 disables multisampling
  Look look;
  Quality quality = Quality::high;  // the shading terms (msaa_samples stays as set)
};
// The options of a quality level: its shading, and its multisampling for a
// still image (`still`) or for frames of a video or a window.
RendererOptions renderer_options(Quality quality, bool still = false);

// Where on the current framebuffer draw() paints (pixels, origin bottom-left as in GL).
struct Viewport {
  int x = 0, y = 0, width = 0, height = 0;
};

// What the last update_vertices sent, for tests and benchmarks.
// One eye as the renderer draws it (set_mesh measures it, set_eye_gaze turns it):
// the globe's centre and radius, its current optical axis and up, the limbus,
// iris and pupil radii about that axis (mm, head frame), and the smallest pupil
// radius it can draw (set_pupil_diameters' floor).
struct DrawnEye {
  Vec3 centre = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ(), up = Vec3::UnitY();
  float radius = 12, limbus_radius = 5.75f, iris_radius = 6, pupil_radius = 1.75f, min_pupil_radius = 0.5f;
};

// One camera drawn into one rectangle of an image (render_views).
struct View {
  Camera camera;
  Viewport viewport;
};

struct UploadStats {
  size_t vertices = 0;  // vertices sent
  size_t runs = 0;      // glBufferSubData calls
  size_t bytes = 0;
};

class Renderer {
 public:
  // A renderer with its own headless EGL context (see gl_context.hpp) and an
  // offscreen framebuffer of width x height pixels.
  static Result<std::unique_ptr<Renderer>> create_headless(int width, int height, const RendererOptions& options = {});
  // A renderer in the OpenGL (3.3 core or later) context current on this thread,
  // e.g. a GLFW window's. render()/render_mask() use offscreen framebuffers of
  // width x height; draw() paints into whatever framebuffer is bound.
  static Result<std::unique_ptr<Renderer>> create_in_current_context(int width, int height,
                                                                     const RendererOptions& options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Uploads the mesh (positions, normals, UVs; per-part index ranges) and the rig
  // (eye centres and radii, lid margins). Missing normals are computed. Parts
  // named like occlusion/blend shells are hidden; lacrimal/tear parts are drawn
  // as a thin wet film. Errors when the mesh is invalid or has no triangles.
  Result<void> set_mesh(const Mesh& mesh, const HeadRig& rig);
  // Sends positions and normals of `changed` vertices of `mesh` (same topology as
  // set_mesh's) in contiguous runs; indices out of range are an Error. A mesh
  // without normals keeps set_mesh's normals for those vertices. `changed` may
  // come in any order; a list already ascending without repeats (sorted once
  // when it is made, as EyelidEngine::touched_vertices is) is sent as it is,
  // without a copy or a sort. frame_upload.hpp poses, uploads and sets the
  // gaze in one call.
  Result<void> update_vertices(const Mesh& mesh, std::span<const uint32_t> changed);
  // Each eye's line of sight, for the iris pattern, limbus and highlights.
  void set_eye_gaze(const Gaze& gaze);
  // Each eye's pupil diameter (mm; left then right), e.g. FrameState::pupil_mm
  // from the pupil model: the drawn pupil and the mask's pupil take it,
  // clamped to [1, iris diameter - 1 mm], and the iris's fibres stretch
  // between it and the limbus. A value <= 0 goes back to the pupil measured
  // on the mesh (set_mesh's default). A scan's own pupil hole wider than the
  // pupil is closed by iris (the plug is drawn as iris around the pupil).
  void set_pupil_diameters(const std::array<float, 2>& diameter_mm);
  void set_look(const Look& look) { look_ = look; }
  // The three lights for the next images (lighting.hpp); unset: the default rig.
  void set_lighting(const Lighting& lighting) { lighting_ = lighting; has_lighting_ = true; }
  void clear_lighting() { has_lighting_ = false; }
  // Both eyes as drawn now (index by Side).
  std::array<DrawnEye, 2> drawn_eyes() const;
  const Look& look() const { return look_; }

  // Renders offscreen (multisampled, resolved) and reads back an RGB image.
  Image render(const Camera& camera);
  // Renders the ID/mask pass: a 1-channel image of MaskLabel values (mask_label.hpp).
  Image render_mask(const Camera& camera);
  // Several views into one offscreen image (each its own rectangle, cleared
  // to the background, drawn with its camera's aspect), resolved and read back
  // once: cheaper than one render() per view. Pixels outside every view are black.
  Image render_views(std::span<const View> views);
  // Draws into the currently bound framebuffer's `viewport` (the viewer's window).
  void draw(const Camera& camera, const Viewport& viewport);
  // Draws into the offscreen framebuffer (multisampled and resolved as
  // render() does) and waits until the GPU is done, without reading back: a
  // viewer frame's drawing cost, for benchmarks.
  void draw_offscreen(const Camera& camera);
  Quality quality() const { return quality_; }

  // Changes the offscreen size.
  Result<void> resize(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }
  const UploadStats& last_upload() const { return upload_; }
  // GL_RENDERER and GL_VERSION strings ("llvmpipe ...", "4.5 (Core Profile) ...").
  std::string gl_description() const;

  struct Impl;

 private:
  Renderer() = default;
  Result<void> init(int width, int height, const RendererOptions& options);
  void draw_scene(const Camera& camera, float aspect);

  std::unique_ptr<GlContext> context_;
  std::unique_ptr<Impl> impl_;
  int width_ = 0, height_ = 0;
  Look look_;
  Lighting lighting_;
  bool has_lighting_ = false;
  Quality quality_ = Quality::high;
  UploadStats upload_;
};

}  // namespace palpebra::render
