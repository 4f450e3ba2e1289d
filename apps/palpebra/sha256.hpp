// SHA-256 of bytes (OpenSSL's libcrypto), as 64 lowercase hex digits: the
// dataset records' file hashes (FIPS 180-4).
#pragma once

#include <string>
#include <string_view>

namespace palpebra::cli {

std::string sha256_hex(std::string_view bytes);

}  // namespace palpebra::cli
