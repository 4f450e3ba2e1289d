#include "dataset_store.hpp"

#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>

#include "palpebra/io/atomic_file.hpp"
#include "sha256.hpp"

namespace palpebra::cli {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

std::string sample_stem(uint64_t index) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "samples/%08llu", static_cast<unsigned long long>(index));
  return buf;
}

namespace {

bool read_text(const fs::path& p, std::string& out) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  out = ss.str();
  return bool(in) || in.eof();
}

Result<ordered_json> read_json(const fs::path& p) {
  std::string text;
  if (!read_text(p, text)) return Error{p.string() + ": cannot read"};
  ordered_json j = ordered_json::parse(text, nullptr, false);
  if (j.is_discarded()) return Error{p.string() + ": not valid JSON"};
  return j;
}

}  // namespace

Result<void> write_sample(const fs::path& dir, uint64_t index, const std::vector<SampleFile>& files,
                          ordered_json record) {
  ordered_json list = ordered_json::array();
  for (const SampleFile& f : files) {
    const fs::path p = dir / f.path;
    std::error_code ec;
    fs::create_directories(p.parent_path(), ec);
    if (ec) return Error{p.parent_path().string() + ": cannot create the folder: " + ec.message()};
    if (Result<void> w = io::write_bytes_atomically(p, f.bytes); !w) return w;
    list.push_back({{"path", f.path}, {"role", f.role}, {"bytes", f.bytes.size()}, {"sha256", sha256_hex(f.bytes)}});
  }
  record["files"] = list;
  return io::write_bytes_atomically(dir / (sample_stem(index) + ".json"), record.dump() + "\n");
}

bool sample_complete(const fs::path& dir, uint64_t index) {
  bool has_record = false;
  return check_sample(dir, index, has_record).empty() && has_record;
}

std::vector<std::string> check_sample(const fs::path& dir, uint64_t index, bool& has_record) {
  std::vector<std::string> problems;
  const std::string stem = sample_stem(index);
  const fs::path rec = dir / (stem + ".json");
  std::error_code ec;
  has_record = fs::exists(rec, ec);
  if (!has_record) return {stem + ": no record"};
  Result<ordered_json> j = read_json(rec);
  if (!j || !j->is_object() || j->value("format", "") != kDatasetFormat || !j->contains("files") ||
      !(*j)["files"].is_array() || j->value("index", uint64_t(-1)) != index)
    return {stem + ".json: not a valid record for sample " + std::to_string(index)};
  for (const auto& f : (*j)["files"]) {
    if (!f.is_object() || !f.contains("path") || !f["path"].is_string() || !f.contains("bytes") ||
        !f["bytes"].is_number_unsigned() || !f.contains("sha256") || !f["sha256"].is_string()) {
      problems.push_back(stem + ".json: a file entry without path, bytes and sha256");
      continue;
    }
    const std::string path = f["path"].get<std::string>();
    std::string bytes;
    if (!fs::is_regular_file(dir / path, ec) || !read_text(dir / path, bytes))
      problems.push_back(path + ": missing (listed by " + stem + ".json)");
    else if (bytes.size() != f["bytes"].get<uint64_t>())
      problems.push_back(path + ": " + std::to_string(bytes.size()) + " bytes, the record says " +
                         std::to_string(f["bytes"].get<uint64_t>()));
    else if (sha256_hex(bytes) != f["sha256"].get<std::string>())
      problems.push_back(path + ": sha256 differs from the record");
  }
  return problems;
}

void remove_stale_temporaries(const fs::path& dir, const std::function<bool(uint64_t)>& owned) {
  std::error_code ec;
  const fs::path samples = dir / "samples";
  if (!fs::is_directory(samples, ec)) return;
  // A temporary is ".<name>.tmp<pid>"; <name> starts with the sample's 8-digit index.
  auto index_of = [](const std::string& name, uint64_t& index) {
    if (name.size() < 9 || name[0] != '.' || name.find(".tmp") == std::string::npos) return false;
    index = 0;
    for (size_t i = 1; i < 9; ++i) {
      if (name[i] < '0' || name[i] > '9') return false;
      index = index * 10 + uint64_t(name[i] - '0');
    }
    return true;
  };
  std::vector<fs::path> doomed;
  for (const fs::directory_entry& e : fs::directory_iterator(samples, ec)) {
    const std::string name = e.path().filename().string();
    uint64_t index = 0;
    if (e.is_directory(ec) && name.size() == 8 && name.find_first_not_of("0123456789") == std::string::npos) {
      index = std::stoull(name);
      if (!owned(index)) continue;
      for (const fs::directory_entry& f : fs::directory_iterator(e.path(), ec)) {
        const std::string fname = f.path().filename().string();
        if (!fname.empty() && fname[0] == '.' && fname.find(".tmp") != std::string::npos) doomed.push_back(f.path());
      }
    } else if (index_of(name, index) && owned(index)) {
      doomed.push_back(e.path());
    }
  }
  for (const fs::path& p : doomed) fs::remove(p, ec);
}

Result<void> write_or_check_manifest(const fs::path& dir, const ordered_json& manifest) {
  const fs::path p = dir / "dataset.json";
  std::error_code ec;
  if (fs::exists(p, ec)) {
    Result<ordered_json> old = read_json(p);
    if (!old) return old.error();
    if (*old == manifest) return {};
    for (auto it = manifest.begin(); it != manifest.end(); ++it)
      if (!old->contains(it.key()) || (*old)[it.key()] != it.value())
        return Error{p.string() + ": the folder holds a dataset made with other options (field '" + it.key() +
                     "' is " + (old->contains(it.key()) ? (*old)[it.key()].dump() : "missing") + ", this run's is " +
                     it.value().dump() + "); use another --out"};
    return Error{p.string() + ": the folder holds a dataset made with other options; use another --out"};
  }
  return io::write_bytes_atomically(p, manifest.dump(1) + "\n");
}

Result<VerifyReport> verify_dataset(const fs::path& dir) {
  Result<ordered_json> manifest = read_json(dir / "dataset.json");
  if (!manifest) return Error{manifest.error().message + " (not a palpebra dataset folder?)"};
  if (!manifest->is_object() || manifest->value("format", "") != kDatasetFormat || !manifest->contains("count") ||
      !(*manifest)["count"].is_number_unsigned())
    return Error{(dir / "dataset.json").string() + ": expected format '" + kDatasetFormat + "' and a count"};
  const uint64_t count = (*manifest)["count"].get<uint64_t>();
  VerifyReport report;
  std::error_code ec;
  for (uint64_t i = 0; i < count; ++i) {
    bool has_record = false;
    std::vector<std::string> problems = check_sample(dir, i, has_record);
    if (!has_record) report.missing.insert(report.missing.end(), problems.begin(), problems.end());
    else if (!problems.empty()) report.damaged.insert(report.damaged.end(), problems.begin(), problems.end());
    else ++report.complete;
  }
  return report;
}

}  // namespace palpebra::cli
