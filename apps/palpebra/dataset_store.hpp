// The files of a `palpebra dataset` folder: the manifest, the per-sample
// records (written last and atomically, listing the sample's files with their
// sizes and SHA-256), completeness on re-runs and `--verify` (docs/dataset.md).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "palpebra/error.hpp"

namespace palpebra::cli {

inline constexpr const char* kDatasetFormat = "palpebra-dataset/1";

// "samples/00000012" (relative to the dataset folder), without an extension.
std::string sample_stem(uint64_t index);

// A file of a sample: its path relative to the dataset folder, its role, its bytes.
struct SampleFile {
  std::string path, role;
  std::string bytes;
};

// Writes the files (atomically, each), then the record with a "files" list of
// {path, role, bytes, sha256}, last and atomically, at `<stem>.json`.
Result<void> write_sample(const std::filesystem::path& dir, uint64_t index, const std::vector<SampleFile>& files,
                          nlohmann::ordered_json record);

// Whether sample `index` is complete: its record parses, names this index and
// every file it lists exists with the listed size and SHA-256.
bool sample_complete(const std::filesystem::path& dir, uint64_t index);
// What is wrong with sample `index` (empty: complete); has_record says whether
// its record exists at all (else the sample is missing rather than damaged).
std::vector<std::string> check_sample(const std::filesystem::path& dir, uint64_t index, bool& has_record);

// Removes temporary files that a killed writer left for the samples `owned` says are this shard's.
void remove_stale_temporaries(const std::filesystem::path& dir, const std::function<bool(uint64_t)>& owned);

// Writes the manifest, or checks that the one already there is the same
// (a folder is one dataset); errors name the file and the first field that differs.
Result<void> write_or_check_manifest(const std::filesystem::path& dir, const nlohmann::ordered_json& manifest);

struct VerifyReport {
  uint64_t complete = 0;
  std::vector<std::string> missing;  // "samples/00000003: no record"
  std::vector<std::string> damaged;  // "samples/00000005.png: sha256 differs from the record"
};
// Checks every record of the dataset in `dir` against its files.
Result<VerifyReport> verify_dataset(const std::filesystem::path& dir);

}  // namespace palpebra::cli
