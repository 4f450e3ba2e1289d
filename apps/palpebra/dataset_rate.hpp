// `palpebra bench`'s dataset rate: images per second per core of `palpebra
// dataset` (image, mask, labels, record, hashes, files), on this renderer.
#pragma once

#include <string>

#include "palpebra/error.hpp"

namespace palpebra::cli {

struct DatasetRate {
  std::string head, size, camera;
  int images = 0;              // timed (after the head is loaded and rigged)
  double cpu_s_per_image = 0;  // the process's CPU time (all threads, llvmpipe's too)
  double wall_s_per_image = 0;
  double images_per_s_per_core() const { return cpu_s_per_image > 0 ? 1.0 / cpu_s_per_image : 0; }
};

// Makes 1 + `images` samples into a scratch folder and times the last
// `images` (the first pays for the head's loading, rigging and calibration,
// and the GL context).
Result<DatasetRate> measure_dataset_rate(const std::string& head, const std::string& size, const std::string& camera,
                                         int images);

}  // namespace palpebra::cli
