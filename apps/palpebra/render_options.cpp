#include "render_options.hpp"

#include <charconv>
#include <cmath>

#include "palpebra/render/camera.hpp"
#include "palpebra/render/frame_upload.hpp"

namespace palpebra::cli {

void add_render_options(CLI::App& sub, RenderOptions& o, const std::string& default_camera) {
  o.camera = default_camera;
  sub.add_option("--camera", o.camera, "named camera: face, eyes, left-eye, right-eye, three-quarter")->capture_default_str();
  sub.add_option("--size", o.size, "image size WxH in pixels")->capture_default_str();
  sub.add_option("--iris-colour", o.iris_colour, "iris mid tone R,G,B in [0, 1]");
  sub.add_option("--quality", o.quality,
                 "fast (no anti-aliasing, skin lit per vertex) or high (every shading term per pixel; 4x "
                 "anti-aliasing for stills)")
      ->capture_default_str()
      ->check(CLI::IsMember({"fast", "high"}));
}

Result<std::array<int, 2>> parse_size(const std::string& s) {
  const size_t x = s.find('x');
  int w = 0, h = 0;
  if (x != std::string::npos) {
    auto a = std::from_chars(s.data(), s.data() + x, w);
    auto b = std::from_chars(s.data() + x + 1, s.data() + s.size(), h);
    if (a.ec == std::errc() && a.ptr == s.data() + x && b.ec == std::errc() && b.ptr == s.data() + s.size() && w >= 16 &&
        h >= 16 && w <= 8192 && h <= 8192)
      return std::array<int, 2>{w, h};
  }
  return Error{"--size '" + s + "': expected WxH with each side 16 to 8192 pixels, e.g. 1280x720"};
}

Result<std::unique_ptr<render::Renderer>> make_renderer(const RenderOptions& o) {
  Result<std::array<int, 2>> size = parse_size(o.size);
  if (!size) return size.error();
  Result<render::Quality> quality = render::parse_quality(o.quality);
  if (!quality) return Error{"--" + quality.error().message};
  render::RendererOptions ro = render::renderer_options(*quality, o.still);
  if (!o.iris_colour.empty()) {
    float c[3];
    size_t start = 0;
    for (int i = 0; i < 3; ++i) {
      const size_t end = i < 2 ? o.iris_colour.find(',', start) : o.iris_colour.size();
      if (end == std::string::npos) return Error{"--iris-colour '" + o.iris_colour + "': expected R,G,B"};
      auto r = std::from_chars(o.iris_colour.data() + start, o.iris_colour.data() + end, c[i]);
      if (r.ec != std::errc() || r.ptr != o.iris_colour.data() + end || !(c[i] >= 0 && c[i] <= 1))
        return Error{"--iris-colour '" + o.iris_colour + "': expected three numbers in [0, 1]"};
      start = end + 1;
    }
    ro.look.iris_colour = Vec3(c[0], c[1], c[2]);
  }
  return render::Renderer::create_headless((*size)[0], (*size)[1], ro);
}

Result<render::Image> render_state(render::Renderer& r, const Head& head, const EyelidEngine& engine,
                                   const LidState& state, const std::string& camera, Mesh& posed, bool upload_all) {
  const render::Upload upload = upload_all ? render::Upload::whole_mesh : render::Upload::changed;
  if (Result<void> ok = render::upload_frame(r, engine, state, posed, upload); !ok) return ok.error();
  Result<render::Camera> cam = render::named_camera(camera, head.mesh, head.rig, float(r.width()) / float(r.height()));
  if (!cam) return cam.error();
  return r.render(*cam);
}

}  // namespace palpebra::cli
