#include "dataset_heads.hpp"

#include <fstream>
#include <sstream>

#include "calibration_options.hpp"

namespace palpebra::cli {

Result<std::vector<DatasetHead>> read_heads_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Error{path + ": cannot open the heads file"};
  std::vector<DatasetHead> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (const size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream ss(line);
    std::vector<std::string> tokens;
    for (std::string t; ss >> t;) tokens.push_back(t);
    if (tokens.empty()) continue;
    const std::string where = path + ":" + std::to_string(n) + ": ";
    DatasetHead h;
    h.name = tokens[0];
    h.source.head = tokens[0];
    const bool named = io::is_builtin_head(tokens[0]) || io::is_default_head(tokens[0]);
    if (tokens.size() > 3 || (!named && tokens.size() < 2))
      return Error{where + "expected 'PATH UNITS [RIG]' (units mm, cm or m), got '" + line + "'"};
    if (tokens.size() >= 2) {
      if (tokens[1] != "mm" && tokens[1] != "cm" && tokens[1] != "m")
        return Error{where + "units '" + tokens[1] + "': expected mm, cm or m"};
      if (!named) h.source.units = tokens[1];
    }
    if (tokens.size() == 3) h.source.rig = tokens[2];
    out.push_back(h);
  }
  if (out.empty()) return Error{path + ": no heads listed (expected lines of 'PATH UNITS [RIG]')"};
  return out;
}

Result<LoadedHead*> HeadCache::get(size_t i) {
  if (i >= heads_.size()) return Error{"head " + std::to_string(i) + " out of range"};
  if (!loaded_[i]) {
    auto h = std::make_unique<LoadedHead>();
    Result<Head> head = load_head(heads_[i].source);
    if (!head) return Error{"head '" + heads_[i].name + "': " + head.error().message};
    h->head = std::move(*head);
    Result<EyelidEngine> engine = make_engine(h->head, LidMethod::palpebra, "");
    if (!engine) return Error{"head '" + heads_[i].name + "': " + engine.error().message};
    h->engine = std::make_unique<EyelidEngine>(std::move(*engine));
    h->labels = dataset::make_eye_label_context(h->head.mesh, h->head.rig);
    loaded_[i] = std::move(h);
  }
  return loaded_[i].get();
}

}  // namespace palpebra::cli
