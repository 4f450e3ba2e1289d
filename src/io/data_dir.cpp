// The shipped heads folder: PALPEBRA_DATA_DIR, beside the executable, or the source tree.
#include "palpebra/io/data_dir.hpp"

#include <cstdlib>
#include <system_error>

namespace palpebra::io {

namespace {

// The running executable's folder (Linux: /proc/self/exe), or empty.
std::filesystem::path executable_dir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}

}  // namespace

std::vector<std::filesystem::path> heads_dir_candidates() {
  if (const char* env = std::getenv("PALPEBRA_DATA_DIR"); env != nullptr && *env != '\0')
    return {std::filesystem::path(env) / "heads"};
  std::vector<std::filesystem::path> dirs;
  if (const std::filesystem::path exe = executable_dir(); !exe.empty())
    dirs.push_back((exe / ".." / "share" / "palpebra" / "heads").lexically_normal());
#ifdef PALPEBRA_SOURCE_HEADS_DIR
  dirs.emplace_back(PALPEBRA_SOURCE_HEADS_DIR);
#endif
  return dirs;
}

Result<std::filesystem::path> find_shipped_head(const std::string& file_name) {
  const std::vector<std::filesystem::path> dirs = heads_dir_candidates();
  std::string looked;
  for (const std::filesystem::path& d : dirs) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(d / file_name, ec)) return d / file_name;
    looked += (looked.empty() ? "" : ", ") + d.string();
  }
  const bool env = std::getenv("PALPEBRA_DATA_DIR") != nullptr && *std::getenv("PALPEBRA_DATA_DIR") != '\0';
  return Error{"the shipped head " + file_name + " was not found in " + (looked.empty() ? "no folder" : looked) +
               (env ? " (PALPEBRA_DATA_DIR is set: its heads/ folder only)"
                    : "; expected it in share/palpebra/heads beside the executable's folder, or set PALPEBRA_DATA_DIR "
                      "to a folder whose heads/ holds it")};
}

}  // namespace palpebra::io
