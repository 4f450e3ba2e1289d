// The work of `palpebra dataset` (cmd_dataset.cpp parses the options; `palpebra
// bench` times the same work): the samples of one shard, each skipped when
// complete, else drawn from (seed, index), rendered, labelled and written
// (dataset_frame.hpp, dataset_store.hpp).
#pragma once

#include <cstdint>
#include <string>

#include "head_source.hpp"
#include "palpebra/error.hpp"

namespace palpebra::cli {

struct DatasetOptions {
  HeadOptions head;
  std::string heads_file;
  uint64_t count = 0;
  std::string size = "160x96";
  std::string camera = "left-eye";
  double sequence_s = 0;
  double fps = 30;
  uint64_t seed = 1;
  std::string shard = "0/1";
  std::string out;
  std::string verify;
  int msaa = 4;
};

struct DatasetJobStats {
  uint64_t made = 0, skipped = 0;  // samples written, samples already complete
  // The samples made after the first one (which pays for loading the head and
  // the GL context), and the process's CPU time (all threads) and wall time they took.
  uint64_t timed = 0;
  double timed_cpu_s = 0, timed_wall_s = 0;
};

// Runs one shard of the dataset `o` describes (o.verify unused). Errors name
// the option, file or sample.
Result<DatasetJobStats> run_dataset_job(const DatasetOptions& o);

}  // namespace palpebra::cli
