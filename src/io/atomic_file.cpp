// Write-to-temporary-then-rename, so no reader ever sees a partial file.
#include "palpebra/io/atomic_file.hpp"

#include <fstream>
#include <system_error>
#include <unistd.h>

namespace palpebra::io {

namespace fs = std::filesystem;

Result<void> write_file_atomically(const fs::path& path, const std::function<Result<void>(std::ostream&)>& write) {
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    return Error{path.string() + ": cannot write: folder '" + dir.string() + "' does not exist"};
  // Built by appending: GCC 12 warns a false -Wrestrict on "." + std::string&& (its PR 105651).
  std::string tmp_name = ".";
  tmp_name += path.filename().string();
  tmp_name += ".tmp";
  tmp_name += std::to_string(::getpid());
  const fs::path tmp = dir / tmp_name;
  Result<void> result;
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) return Error{path.string() + ": cannot open a temporary file in '" + dir.string() + "' for writing"};
    result = write(out);
    out.flush();
    if (result.ok() && !out) result = Error{path.string() + ": write failed (disk full or I/O error)"};
  }
  if (!result.ok()) {
    fs::remove(tmp, ec);
    return result;
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    return Error{path.string() + ": cannot move the finished file into place: " + ec.message()};
  }
  return {};
}

Result<void> write_bytes_atomically(const fs::path& path, std::string_view bytes) {
  return write_file_atomically(path, [&](std::ostream& out) -> Result<void> {
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return {};
  });
}

}  // namespace palpebra::io
