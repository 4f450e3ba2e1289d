#include "dataset_job.hpp"

#include <sys/resource.h>

#include <charconv>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "dataset_frame.hpp"
#include "process_cpu.hpp"
#include "dataset_heads.hpp"
#include "dataset_store.hpp"
#include "palpebra/behaviour/behaviour_engine.hpp"
#include "palpebra/dataset/sample_seed.hpp"
#include "palpebra/render/camera.hpp"
#include "palpebra/render/mask_label.hpp"
#include "render_options.hpp"

namespace palpebra::cli {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

namespace {

double process_cpu_s() { return cpu_seconds_of(RUSAGE_SELF); }
double wall_s() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

Result<std::array<uint64_t, 2>> parse_shard(const std::string& s) {
  const size_t slash = s.find('/');
  uint64_t i = 0, n = 0;
  if (slash != std::string::npos) {
    auto a = std::from_chars(s.data(), s.data() + slash, i);
    auto b = std::from_chars(s.data() + slash + 1, s.data() + s.size(), n);
    if (a.ec == std::errc() && a.ptr == s.data() + slash && b.ec == std::errc() && b.ptr == s.data() + s.size() &&
        n >= 1 && i < n)
      return std::array<uint64_t, 2>{i, n};
  }
  return Error{"--shard '" + s + "': expected I/N with 0 <= I < N, e.g. 0/4"};
}

ordered_json manifest_of(const DatasetOptions& o, const HeadCache& heads, const std::array<int, 2>& size) {
  ordered_json m;
  m["format"] = kDatasetFormat;
  m["count"] = o.count;
  m["seed"] = o.seed;
  m["width_px"] = size[0];
  m["height_px"] = size[1];
  m["camera"] = o.camera;
  m["method"] = "palpebra";
  m["msaa"] = o.msaa;
  if (o.sequence_s > 0) m["sequence"] = {{"seconds", o.sequence_s}, {"fps", o.fps}};
  else m["sequence"] = nullptr;
  ordered_json hs = ordered_json::array();
  for (size_t i = 0; i < heads.size(); ++i) hs.push_back(heads.entry(i).name);
  m["heads"] = hs;
  ordered_json labels = ordered_json::object();
  for (int l = 0; l <= int(render::MaskLabel::canthal); ++l) labels[render::mask_label_name(render::MaskLabel(l))] = l;
  m["mask_labels"] = labels;
  m["units"] = {{"length", "mm"}, {"angle", "deg"}, {"image", "px"}, {"time", "s"}};
  return m;
}

ordered_json sample_header(const DatasetOptions& o, const dataset::SampleVariation& v, const HeadCache& heads,
                           const char* kind) {
  ordered_json r;
  r["format"] = kDatasetFormat;
  r["index"] = v.index;
  r["seed"] = o.seed;
  r["kind"] = kind;
  r["head"] = {{"index", v.head}, {"name", heads.entry(size_t(v.head)).name}};
  r["method"] = "palpebra";
  r["variation"] = variation_json(v);
  return r;
}

Result<void> make_still(const DatasetOptions& o, const fs::path& dir, FrameRenderer& frames, HeadCache& heads,
                        const dataset::SampleVariation& v) {
  Result<LidState> state = frames.still_state(v);
  if (!state) return state.error();
  Result<DatasetFrame> f = frames.render(v, *state, {v.pupil_diameter_mm, v.pupil_diameter_mm});
  if (!f) return f.error();
  const std::string stem = sample_stem(v.index);
  ordered_json r = sample_header(o, v, heads, "image");
  for (auto it = f->labels.begin(); it != f->labels.end(); ++it) r[it.key()] = it.value();
  std::vector<SampleFile> files = {{stem + ".png", "image", std::move(f->image_png)},
                                   {stem + ".mask.png", "mask", std::move(f->mask_png)}};
  return write_sample(dir, v.index, files, std::move(r));
}

// A clip: the behaviour engine (idle gaze with saccades on the main sequence,
// blinks, lid saccades, pupil) seeded by the sample, a frame record per frame.
Result<void> make_clip(const DatasetOptions& o, const fs::path& dir, FrameRenderer& frames, HeadCache& heads,
                       const dataset::SampleVariation& v) {
  Result<LoadedHead*> h = heads.get(size_t(v.head));
  if (!h) return h.error();
  BehaviourSpec spec;
  spec.duration_s = o.sequence_s;
  spec.fps = o.fps;
  spec.seed = dataset::sample_stream(o.seed, v.index, dataset::SamplePurpose::behaviour).next_u32();
  spec.mode = GazeMode::listening;
  // The light level whose steady pupil (Watson & Yellott's unified formula,
  // pupil.hpp) is the sample's drawn diameter: the clip's pupil starts there,
  // then follows the light reflex, the near response and hippus.
  {
    double lo = -4, hi = 6;  // log10 cd/m^2; the diameter falls as the light rises
    for (int it = 0; it < 60; ++it) {
      const double mid = 0.5 * (lo + hi);
      (unified_pupil_mm(std::pow(10.0, mid), spec.pupil.field_deg, spec.pupil.age_years) > v.pupil_diameter_mm ? lo : hi) = mid;
    }
    spec.pupil.light_cd_m2 = std::pow(10.0, 0.5 * (lo + hi));
  }
  Result<BehaviourEngine> engine = BehaviourEngine::create(spec, (*h)->head.rig.eyeballs());
  if (!engine) return engine.error();
  const std::string stem = sample_stem(v.index);
  std::vector<SampleFile> files;
  ordered_json frame_list = ordered_json::array();
  for (int n = 0; !engine->done(); ++n) {
    const FrameState fs_ = engine->step();
    LidState s = fs_;  // a FrameState is the LidState it carries
    s.expression = combine_expressions(s.expression, v.expression);
    if (Result<LidState> ok = validate_lid_state(s); !ok) return ok.error();
    Result<DatasetFrame> f = frames.render(v, s, fs_.pupil_mm);
    if (!f) return f.error();
    char name[32];
    std::snprintf(name, sizeof name, "/%05d", n);
    const std::string fstem = stem + name;
    ordered_json fr;
    fr["format"] = kDatasetFormat;
    fr["index"] = v.index;
    fr["frame"] = n;
    fr["t_s"] = rounded(fs_.t_s, 6);
    fr["events"] = behaviour_event_names(fs_.events);
    fr["image"] = fstem + ".png";
    fr["mask"] = fstem + ".mask.png";
    for (auto it = f->labels.begin(); it != f->labels.end(); ++it) fr[it.key()] = it.value();
    files.push_back({fstem + ".png", "image", std::move(f->image_png)});
    files.push_back({fstem + ".mask.png", "mask", std::move(f->mask_png)});
    files.push_back({fstem + ".json", "frame_record", fr.dump() + "\n"});
    frame_list.push_back({{"frame", n}, {"t_s", rounded(fs_.t_s, 6)}, {"record", fstem + ".json"}});
  }
  ordered_json r = sample_header(o, v, heads, "clip");
  r["fps"] = o.fps;
  r["seconds"] = o.sequence_s;
  r["behaviour_seed"] = spec.seed;
  r["light_cd_m2"] = rounded(spec.pupil.light_cd_m2, 6);
  r["frames"] = frame_list;
  return write_sample(dir, v.index, files, std::move(r));
}

}  // namespace

Result<DatasetJobStats> run_dataset_job(const DatasetOptions& o) {
  if (o.out.empty()) return Error{"--out DIR is required (or --verify DIR)"};
  if (o.count == 0) return Error{"--count: expected a number of samples >= 1"};
  if (o.sequence_s < 0) return Error{"--sequence: expected a duration in seconds > 0"};
  Result<std::array<int, 2>> size = parse_size(o.size);
  if (!size) return Error{size.error().message};
  Result<std::array<uint64_t, 2>> shard = parse_shard(o.shard);
  if (!shard) return Error{shard.error().message};
  std::vector<DatasetHead> list;
  if (!o.heads_file.empty()) {
    Result<std::vector<DatasetHead>> read = read_heads_file(o.heads_file);
    if (!read) return Error{read.error().message};
    list = std::move(*read);
  } else {
    list.push_back({o.head, o.head.head});
  }
  HeadCache heads(std::move(list));
  {
    bool known = false;
    for (const std::string& n : render::camera_names()) known = known || n == o.camera;
    if (!known || o.camera == "three-quarter")
      return Error{"--camera '" + o.camera + "': expected left-eye, eyes or face"};
  }
  // Every head loads and rigs before anything is written: a bad head leaves no output.
  for (size_t h = 0; h < heads.size(); ++h)
    if (Result<LoadedHead*> loaded = heads.get(h); !loaded) return loaded.error();
  const fs::path dir(o.out);
  std::error_code ec;
  fs::create_directories(dir / "samples", ec);
  if (ec) return Error{o.out + ": cannot create the output folder: " + ec.message()};
  if (Result<void> m = write_or_check_manifest(dir, manifest_of(o, heads, *size)); !m) return Error{m.error().message};
  const uint64_t I = (*shard)[0], N = (*shard)[1];
  auto owned = [&](uint64_t i) { return i % N == I && i < o.count; };
  remove_stale_temporaries(dir, owned);

  std::unique_ptr<render::Renderer> renderer;
  std::unique_ptr<FrameRenderer> frames;
  DatasetJobStats stats;
  uint64_t& made = stats.made;
  uint64_t& skipped = stats.skipped;
  double cpu0 = 0, wall0 = 0;
  for (uint64_t i = I; i < o.count; i += N) {
    if (sample_complete(dir, i)) {
      ++skipped;
      continue;
    }
    if (!renderer) {
      render::RendererOptions ro;
      ro.msaa_samples = o.msaa;
      Result<std::unique_ptr<render::Renderer>> r = render::Renderer::create_headless((*size)[0], (*size)[1], ro);
      if (!r) return Error{r.error().message};
      renderer = std::move(*r);
      frames = std::make_unique<FrameRenderer>(*renderer, heads, o.camera);
    }
    const dataset::SampleVariation v = dataset::draw_sample_variation(o.seed, i, int(heads.size()));
    Result<void> ok = o.sequence_s > 0 ? make_clip(o, dir, *frames, heads, v) : make_still(o, dir, *frames, heads, v);
    if (!ok) return Error{"sample " + std::to_string(i) + ": " + ok.error().message};
    ++made;
    if (made == 1) {
      cpu0 = process_cpu_s();
      wall0 = wall_s();
    } else {
      stats.timed = made - 1;
      stats.timed_cpu_s = process_cpu_s() - cpu0;
      stats.timed_wall_s = wall_s() - wall0;
    }
  }
  return stats;
}

}  // namespace palpebra::cli
