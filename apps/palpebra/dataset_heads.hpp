// The heads of `palpebra dataset`: --head H, or --heads FILE (one head per line:
// PATH UNITS [RIG], `#` comments; PATH may be `builtin` or `default`, which need
// no units), each loaded, rigged and its engine calibrated once, when a sample
// first needs it (the rig and the engine are reused by every later sample).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "head_source.hpp"
#include "palpebra/dataset/eye_landmarks.hpp"
#include "palpebra/error.hpp"
#include "palpebra/lids/eyelid_engine.hpp"

namespace palpebra::cli {

struct DatasetHead {
  HeadOptions source;
  std::string name;  // as given: "builtin", "default" or the path
};

// Reads a --heads file. Errors name the file and line and what was expected.
Result<std::vector<DatasetHead>> read_heads_file(const std::string& path);

// A head ready to pose: the mesh and rig, the palpebra engine, the label context.
struct LoadedHead {
  Head head;
  std::unique_ptr<EyelidEngine> engine;
  dataset::EyeLabelContext labels;
};

class HeadCache {
 public:
  explicit HeadCache(std::vector<DatasetHead> heads) : heads_(std::move(heads)), loaded_(heads_.size()) {}
  size_t size() const { return heads_.size(); }
  const DatasetHead& entry(size_t i) const { return heads_[i]; }
  // Loads head i on first use; errors name the head.
  Result<LoadedHead*> get(size_t i);

 private:
  std::vector<DatasetHead> heads_;
  std::vector<std::unique_ptr<LoadedHead>> loaded_;
};

}  // namespace palpebra::cli
