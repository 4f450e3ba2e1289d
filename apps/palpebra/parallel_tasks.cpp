#include "parallel_tasks.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>

namespace palpebra::cli {

void run_parallel_tasks(size_t n, const std::function<void(size_t)>& task) {
  tbb::parallel_for(
      tbb::blocked_range<size_t>(0, n, 1),
      [&](const tbb::blocked_range<size_t>& r) {
        for (size_t i = r.begin(); i != r.end(); ++i) task(i);
      },
      tbb::simple_partitioner());
}

}  // namespace palpebra::cli
