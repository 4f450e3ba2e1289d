#include "dataset_rate.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>

#include "dataset_job.hpp"

namespace palpebra::cli {

namespace {
double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
double wall_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
}  // namespace

Result<DatasetRate> measure_dataset_rate(const std::string& head, const std::string& size, const std::string& camera,
                                         int images) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("palpebra_bench_dataset_" + std::to_string(::getpid()));
  std::error_code ec;
  DatasetOptions o;
  o.head.head = head;
  o.size = size;
  o.camera = camera;
  o.seed = 1;
  // Warm-up and the timed run: `images` more samples than the warm-up's 2.
  double cpu[2] = {}, wall[2] = {};
  for (int pass = 0; pass < 2; ++pass) {
    fs::remove_all(dir, ec);
    o.count = uint64_t(pass == 0 ? 2 : 2 + images);
    o.out = (dir / "set").string();
    const double c0 = process_cpu_s(), w0 = wall_s();
    Result<DatasetJobStats> r = run_dataset_job(o);
    if (!r) {
      fs::remove_all(dir, ec);
      return r.error();
    }
    cpu[pass] = process_cpu_s() - c0;
    wall[pass] = wall_s() - w0;
  }
  fs::remove_all(dir, ec);
  DatasetRate rate;
  rate.head = head;
  rate.size = size;
  rate.camera = camera;
  rate.images = images;
  rate.cpu_s_per_image = std::max(1e-9, (cpu[1] - cpu[0]) / images);
  rate.wall_s_per_image = std::max(1e-9, (wall[1] - wall[0]) / images);
  return rate;
}

}  // namespace palpebra::cli
