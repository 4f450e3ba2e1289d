// The demo's video (demo_video.hpp).
#include "demo_video.hpp"

#include <sys/resource.h>

#include <chrono>
#include <optional>

#include "demo_frame.hpp"
#include "process_cpu.hpp"
#include "progress_bar.hpp"

namespace palpebra::cli {

render::VideoOptions demo_video_options(double fps) {
  render::VideoOptions vo;
  const render::FrameRate rate = render::rational_frame_rate(fps);
  vo.fps = rate.num;
  vo.fps_den = rate.den;
  vo.preset = "veryfast";
  vo.crf = 20;
  return vo;
}

Result<long> write_demo_video(const std::string& path, const Head& head, const EyelidEngine& engine,
                              const Animation& anim, const DemoScript& script, const RenderOptions& ro,
                              long max_frames, bool progress, DemoVideoTiming* timing) {
  Result<std::unique_ptr<render::Renderer>> r = make_renderer(ro);
  if (!r) return r.error();
  const DemoLayout layout = demo_layout((*r)->width(), (*r)->height());
  if (layout.width < 320 || layout.height < 180)
    return Error{"--size " + ro.size + ": the demo's layout needs at least 320x180 pixels"};
  Result<std::array<render::View, 3>> views = demo_views(head, layout);
  if (!views) return views.error();
  Result<std::unique_ptr<render::VideoWriter>> video =
      render::VideoWriter::open(path, layout.width, layout.height, demo_video_options(anim.fps));
  if (!video) return video.error();
  const long n = max_frames >= 0 ? std::min<long>(max_frames, long(anim.frames.size())) : long(anim.frames.size());
  Mesh posed = head.mesh;
  std::optional<ProgressBar> bar;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  double c0 = 0;
  if (progress) bar.emplace(n, "video " + path);
  for (long f = 0; f < n; ++f) {
    const FrameState& frame = anim.frames[size_t(f)];
    Result<render::Image> img =
        render_demo_frame(**r, engine, frame, demo_mode_at(script, frame.t_s), posed, f == 0, layout, *views);
    if (!img) return img.error();
    if (Result<void> w = (*video)->write(*img); !w) return w.error();
    if (bar) bar->update(f + 1);
    if (f == 0) {
      t0 = std::chrono::steady_clock::now();
      c0 = cpu_seconds();
    }
  }
  if (Result<void> ok = (*video)->close(); !ok) return ok.error();
  if (timing) {
    timing->wall_s_after_first = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    timing->cpu_s_after_first = cpu_seconds() - c0;
  }
  if (bar) bar->finish();
  return n;
}

}  // namespace palpebra::cli
