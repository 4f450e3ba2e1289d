// Whole-file reading with error messages that name the file.
#include "read_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

namespace palpebra::io::detail {

Result<std::string> read_file_bytes(const std::filesystem::path& path, size_t max_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return Error{path.string() + ": cannot open: it is a folder, expected a file"};
  errno = 0;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) {
    const int e = errno;
    std::string why = e == ENOENT ? "No such file" : std::strerror(e);
    return Error{path.string() + ": cannot open: " + why};
  }
  auto too_big = [&](size_t size) {
    return Error{path.string() + ": " +
                 over_limit("the file has " + std::to_string(size) + " bytes or more", "file_bytes", max_bytes)};
  };
  std::string bytes;
  if (std::filesystem::is_regular_file(path, ec)) {
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec && size > max_bytes) return too_big(size);
    if (!ec) bytes.reserve(size);
  }
  char buf[1 << 16];
  size_t n;
  while ((n = std::fread(buf, 1, sizeof buf, f.get())) > 0) {
    if (bytes.size() + n > max_bytes) return too_big(bytes.size() + n);  // a pipe, or a file that grew
    bytes.append(buf, n);
  }
  if (std::ferror(f.get())) return Error{path.string() + ": read error: " + std::strerror(errno)};
  return bytes;
}

std::string quote(std::string_view text, size_t max) {
  std::string out = "'";
  static const char* hex = "0123456789abcdef";
  for (size_t i = 0; i < text.size(); ++i) {
    if (i == max) {
      out += "...";
      break;
    }
    unsigned char c = static_cast<unsigned char>(text[i]);
    if (c < 0x20 || c >= 0x7f || c == '\'') {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "'";
}

}  // namespace palpebra::io::detail
