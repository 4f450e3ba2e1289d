#include "animation_job.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <tbb/enumerable_thread_specific.h>

#include "palpebra/eyes/eye_pose.hpp"
#include "palpebra/io/gltf_animation.hpp"
#include <cmath>
#include <cstdlib>

#include "palpebra/io/livelink_csv.hpp"
#include "palpebra/io/state_csv.hpp"
#include "palpebra/lids/lid_measurements.hpp"
#include "palpebra/lids/morph_basis.hpp"
#include "palpebra/render/video_writer.hpp"
#include "parallel_tasks.hpp"
#include "progress_bar.hpp"

namespace palpebra::cli {

namespace {

// The lid vertices: every vertex the engine moves that is not part of an eyeball
// (with the skin the expression muscles reach when the clip has expressions).
std::vector<uint32_t> lid_vertices(const Head& head, const EyelidEngine& engine, bool expressive) {
  std::vector<char> eyeball(head.mesh.positions.size(), 0);
  for (const EyeRig& e : head.rig.eyes)
    for (uint32_t v : e.eyeball.vertices) eyeball[v] = 1;
  std::vector<uint32_t> out;
  for (uint32_t v : expressive ? engine.touched_vertices() : engine.touched_without_expression())
    if (!eyeball[v]) out.push_back(v);
  return out;
}

void displacement(const Head& head, const EyelidEngine& engine, const LidState& s, const std::vector<uint32_t>& verts,
                  Mesh& scratch, std::span<Vec3> out) {
  engine.pose(s, scratch);
  for (size_t i = 0; i < verts.size(); ++i) out[i] = scratch.positions[verts[i]] - head.mesh.positions[verts[i]];
}

// What drives the lid deformation in a frame, for choosing the frames the
// basis is learnt from: per eye gaze, lid pitch (degrees) and blink (1 closed
// ~ 40 degrees of lid travel) and expression.
std::vector<double> frame_features(const FrameState& f) {
  std::vector<double> x;
  for (size_t e = 0; e < 2; ++e)
    x.insert(x.end(), {f.gaze.eye[e].yaw_deg, f.gaze.eye[e].pitch_deg, f.lid_pitch(Side(e), 0), f.lid_pitch(Side(e), 1),
                       40.0 * f.blink[e]});
  // Expression intensities (1 ~ 10 degrees of lid travel), so the samples cover
  // the expressive states too.
  for (const auto& au : f.expression.intensity)
    for (double w : au) x.push_back(10.0 * w);
  return x;
}

}  // namespace

Result<GlbReport> write_animation_glb(const std::string& path, const Head& head, const EyelidEngine& engine,
                                      const Animation& anim, const MorphTolerance& tolerance) {
  bool expressive = false;
  for (const FrameState& f : anim.frames) expressive = expressive || !f.expression.is_zero();
  const std::vector<uint32_t> verts = lid_vertices(head, engine, expressive);
  // Only positions are read back, so the scratch mesh has no normals and pose()
  // skips refreshing them (about a fifth of its time).
  Mesh rest_positions = head.mesh;
  rest_positions.normals.clear();
  Mesh scratch = rest_positions;
  // ARKit-style named targets, one eye at a time, the other at rest. The angles
  // are ARKit's full scale in io/livelink_csv.hpp (30°); "In" is toward the nose.
  std::vector<std::string> names;
  std::vector<std::vector<Vec3>> named;
  for (Side side : {Side::left, Side::right}) {
    const std::string suffix = side == Side::left ? "Left" : "Right";
    const double nose = side == Side::left ? -1 : 1;  // yaw sign toward the nose
    struct Shape {
      const char* name;
      double yaw, pitch, blink;
    } shapes[] = {{"eyeBlink", 0, 0, 1}, {"eyeLookUp", 0, 30, 0}, {"eyeLookDown", 0, -30, 0},
                  {"eyeLookIn", 30 * nose, 0, 0}, {"eyeLookOut", -30 * nose, 0, 0}};
    for (const Shape& sh : shapes) {
      LidState s;
      s.gaze[side] = {sh.yaw, sh.pitch};
      s.blink[size_t(side)] = sh.blink;
      std::vector<Vec3> d(verts.size());
      scratch = rest_positions;
      displacement(head, engine, s, verts, scratch, d);
      names.push_back(std::string(sh.name) + suffix);
      named.push_back(std::move(d));
    }
  }
  // Expression targets, ARKit-style names (docs/expressions.md), when the clip has expressions.
  if (expressive) {
    struct ExpressionShape {
      const char* name;
      ActionUnit au;
      bool per_side;
    } shapes[] = {{"browInnerUp", ActionUnit::au1, false}, {"browDown", ActionUnit::au4, true},
                  {"browOuterUp", ActionUnit::au2, true},  {"eyeWide", ActionUnit::au5, true},
                  {"eyeSquint", ActionUnit::au7, true},    {"cheekSquint", ActionUnit::au6, true},
                  {"noseSneer", ActionUnit::au9, true}};
    for (const ExpressionShape& sh : shapes)
      for (Side side : {Side::left, Side::right}) {
        if (!sh.per_side && side == Side::right) continue;
        LidState s;
        if (sh.per_side) s.expression.at(sh.au, side) = 1;
        else s.expression.set(sh.au, 1);
        std::vector<Vec3> d(verts.size());
        scratch = rest_positions;
        displacement(head, engine, s, verts, scratch, d);
        names.push_back(std::string(sh.name) + (sh.per_side ? (side == Side::left ? "Left" : "Right") : ""));
        named.push_back(std::move(d));
      }
  }
  // Every frame is posed once, on all cores, each thread into its own scratch
  // mesh (pose() is a pure function of the state).
  tbb::enumerable_thread_specific<Mesh> scratch_of_thread(rest_positions);
  const DisplacementSource source = [&](size_t f, std::span<Vec3> out) {
    displacement(head, engine, anim.frames[f], verts, scratch_of_thread.local(), out);
  };
  MorphExportOptions options;
  options.tolerance = tolerance;
  options.run = run_parallel_tasks;
  options.features.reserve(anim.frames.size());
  for (const FrameState& f : anim.frames) options.features.push_back(frame_features(f));
  const size_t named_count = names.size();
  MorphExport fitted =
      fit_morph_export(verts, std::move(names), std::move(named), anim.frames.size(), source, options);
  if (Result<void> ok = check_morph_fit(fitted.fit, options.tolerance, fitted.basis.deltas.size()); !ok)
    return Error{path + ": " + ok.error().message};
  io::AnimationClip clip;
  clip.fps = anim.fps;
  clip.basis = std::move(fitted.basis);
  clip.weights = std::move(fitted.fit.weights);
  for (const FrameState& f : anim.frames)
    clip.eye_rotations.push_back({eye_rotation(head.rig.eyes[0].eyeball, f.gaze.eye[0]),
                                  eye_rotation(head.rig.eyes[1].eyeball, f.gaze.eye[1])});
  if (Result<void> w = io::write_animated_glb(path, head, clip); !w) return w.error();
  GlbReport report;
  report.targets = clip.basis.deltas.size();
  report.named_targets = named_count;
  report.rms_mm = fitted.fit.rms_mm;
  report.max_mm = fitted.fit.max_mm;
  report.sampled_frames = fitted.sampled_frames;
  report.passes = fitted.passes;
  report.posed_frames = fitted.posed_frames;
  return report;
}

namespace {
// Renders every frame and hands it to `sink`.
Result<void> render_frames(const std::string& label, const Head& head, const EyelidEngine& engine, const Animation& anim,
                           render::Renderer& r, const RenderOptions& ro,
                           const std::function<Result<void>(const render::Image&)>& sink) {
  Mesh posed = head.mesh;
  ProgressBar bar(long(anim.frames.size()), label);
  for (size_t f = 0; f < anim.frames.size(); ++f) {
    Result<render::Image> img = render_state(r, head, engine, anim.frames[f], ro.camera, posed, f == 0);
    if (!img) return img.error();
    if (Result<void> w = sink(*img); !w) return w.error();
    bar.update(long(f + 1));
  }
  bar.finish();
  return {};
}
}  // namespace

Result<void> write_animation_video(const std::string& path, const Head& head, const EyelidEngine& engine,
                                   const Animation& anim, const RenderOptions& ro) {
  Result<std::unique_ptr<render::Renderer>> r = make_renderer(ro);
  if (!r) return r.error();
  render::VideoOptions vo;
  // The clip's own rate as ffmpeg's rational (29.97 -> 30000/1001), so the
  // video keeps the animation's timeline.
  const render::FrameRate rate = render::rational_frame_rate(anim.fps);
  vo.fps = rate.num;
  vo.fps_den = rate.den;
  Result<std::unique_ptr<render::VideoWriter>> video =
      render::VideoWriter::open(path, (*r)->width(), (*r)->height(), vo);
  if (!video) return video.error();
  Result<void> ok = render_frames("video " + path, head, engine, anim, **r, ro,
                                  [&](const render::Image& img) { return (*video)->write(img); });
  if (!ok) return ok;
  return (*video)->close();
}

Result<void> write_animation_frames(const std::string& directory, const Head& head, const EyelidEngine& engine,
                                    const Animation& anim, const RenderOptions& ro) {
  Result<std::unique_ptr<render::Renderer>> r = make_renderer(ro);
  if (!r) return r.error();
  Result<render::PngSequenceWriter> seq = render::PngSequenceWriter::open(directory);
  if (!seq) return seq.error();
  return render_frames("frames " + directory, head, engine, anim, **r, ro,
                       [&](const render::Image& img) { return seq->write(img); });
}

Result<void> write_animation_state_csv(const std::string& path, const Head& head, const EyelidEngine& engine,
                                       const Animation& anim) {
  // The rows are measured on all cores, each thread posing into its own
  // positions-only mesh (the measurements read positions), each row in its slot.
  Mesh rest_positions = head.mesh;
  rest_positions.normals.clear();
  tbb::enumerable_thread_specific<Mesh> posed_of_thread(rest_positions);
  std::vector<io::StateRow> rows(anim.frames.size());
  const std::vector<uint32_t> none;  // clearance is not part of the state CSV
  constexpr size_t kChunk = 32;
  run_parallel_tasks((rows.size() + kChunk - 1) / kChunk, [&](size_t t) {
    Mesh& posed = posed_of_thread.local();
    for (size_t i = t * kChunk; i < std::min(rows.size(), (t + 1) * kChunk); ++i) {
      const FrameState& f = anim.frames[i];
      engine.pose(f, posed);
      io::StateRow& row = rows[i];
      row.t_s = f.t_s;
      for (int e = 0; e < 2; ++e) {
        const EyeMeasurement m = measure_eye(head.mesh, posed, head.rig.eyes[size_t(e)], f.gaze.eye[size_t(e)], none);
        row.eyes[size_t(e)] = {f.gaze.eye[size_t(e)].yaw_deg, f.gaze.eye[size_t(e)].pitch_deg, f.blink[size_t(e)],
                               m.upper_lid_mm, m.lower_lid_mm, m.aperture_mm};
      }
      row.expression = f.expression;
      row.pupil_mm = f.pupil_mm;
      row.events = behaviour_event_names(f.events);
    }
  });
  return io::write_state_csv(path, rows);
}

Result<std::optional<double>> parse_light_option(const std::string& text) {
  if (text.empty()) return std::optional<double>();
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end == begin || *end != '\0' || !std::isfinite(v) || v < 1e-6 || v > 1e6)
    return Error{"--light '" + text + "': expected a luminance in [1e-06, 1e+06] cd/m^2 (e.g. 100 for a lit room)"};
  return std::optional<double>(v);
}

Result<void> write_animation_livelink(const std::string& path, const Animation& anim) {
  io::GazeRecording rec;
  rec.has_blink = true;
  for (const FrameState& f : anim.frames) rec.samples.push_back(io::GazeSample{f.t_s, f.gaze, f.blink});
  // Timecodes on Live Link Face's 60 fps base with sub-frame thousandths, whatever
  // the clip's rate: `animate --livelink` (default --livelink-fps 60) reads the
  // times back. Rotations in Live Link Face's own convention (pitch + down, yaw +
  // toward the subject's right), eyeLook* curves agreeing with them.
  return io::write_livelink_csv(path, rec);
}

}  // namespace palpebra::cli
