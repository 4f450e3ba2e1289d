// `palpebra dataset`: labelled synthetic eye images (or clips), deterministic by
// sample, sharded and restartable, and `--verify DIR` (docs/dataset.md).
#include <cstdio>

#include "commands.hpp"
#include "dataset_job.hpp"
#include "dataset_store.hpp"

namespace palpebra::cli {

namespace {

int fail(const std::string& m) {
  std::fprintf(stderr, "palpebra dataset: error: %s\n", m.c_str());
  return 1;
}

int run_verify(const std::string& dir) {
  Result<VerifyReport> r = verify_dataset(dir);
  if (!r) return fail(r.error().message);
  for (const std::string& m : r->missing) std::printf("missing %s\n", m.c_str());
  for (const std::string& d : r->damaged) std::printf("damaged %s\n", d.c_str());
  std::printf("%llu complete, %zu missing, %zu damaged\n", static_cast<unsigned long long>(r->complete),
              r->missing.size(), r->damaged.size());
  return r->missing.empty() && r->damaged.empty() ? 0 : 1;
}

int run_dataset(const DatasetOptions& o) {
  if (!o.verify.empty()) return run_verify(o.verify);
  Result<DatasetJobStats> stats = run_dataset_job(o);
  if (!stats) return fail(stats.error().message);
  std::fprintf(stderr, "palpebra dataset: shard %s: wrote %llu samples, %llu already complete, in %s\n", o.shard.c_str(),
               static_cast<unsigned long long>(stats->made), static_cast<unsigned long long>(stats->skipped),
               o.out.c_str());
  return 0;
}

}  // namespace

void add_dataset_command(CLI::App& app, Runner& run) {
  auto o = std::make_shared<DatasetOptions>();
  CLI::App* sub = app.add_subcommand(
      "dataset", "Render labelled synthetic eye images or clips (images, masks, JSON records), sharded and restartable");
  add_head_options(*sub, o->head);
  sub->add_option("--heads", o->heads_file, "file of heads, one a line: PATH UNITS [RIG] (builtin and default need no units)");
  sub->add_option("--count", o->count, "number of samples (with --sequence: clips)");
  sub->add_option("--size", o->size, "image size WxH in pixels")->capture_default_str();
  sub->add_option("--camera", o->camera, "named camera: left-eye, eyes or face")->capture_default_str();
  sub->add_option("--sequence", o->sequence_s, "each sample is a clip of SECONDS with the behaviour engine running")
      ->type_name("SECONDS");
  sub->add_option("--fps", o->fps, "frames per second of the clips")->capture_default_str()->check(CLI::Range(1.0, 240.0));
  sub->add_option("--seed", o->seed, "dataset seed: sample i depends only on (seed, i)")->capture_default_str();
  sub->add_option("--shard", o->shard, "this process's share I/N: samples i with i mod N = I")->capture_default_str();
  sub->add_option("--msaa", o->msaa, "multisamples per pixel of the images (1: none, faster; the masks never have any)")
      ->capture_default_str()
      ->check(CLI::Range(1, 16));
  sub->add_option("--out", o->out, "output folder (re-running skips complete samples)");
  sub->add_option("--verify", o->verify, "check every record of the dataset in DIR against its files")->type_name("DIR");
  sub->callback([o, &run] { run = [o] { return run_dataset(*o); }; });
}

}  // namespace palpebra::cli
