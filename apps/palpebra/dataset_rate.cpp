#include "dataset_rate.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "dataset_job.hpp"

namespace palpebra::cli {

Result<DatasetRate> measure_dataset_rate(const std::string& head, const std::string& size, const std::string& camera,
                                         int images) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("palpebra_bench_dataset_" + std::to_string(::getpid()));
  std::error_code ec;
  fs::remove_all(dir, ec);
  DatasetOptions o;
  o.head.head = head;
  o.size = size;
  o.camera = camera;
  o.seed = 1;
  o.count = uint64_t(1 + images);  // the first pays for the head and the GL context, untimed
  o.out = dir.string();
  Result<DatasetJobStats> r = run_dataset_job(o);
  fs::remove_all(dir, ec);
  if (!r) return r.error();
  DatasetRate rate;
  rate.head = head;
  rate.size = size;
  rate.camera = camera;
  rate.images = int(r->timed);
  rate.cpu_s_per_image = std::max(1e-9, r->timed_cpu_s / double(std::max<uint64_t>(1, r->timed)));
  rate.wall_s_per_image = std::max(1e-9, r->timed_wall_s / double(std::max<uint64_t>(1, r->timed)));
  return rate;
}

}  // namespace palpebra::cli
