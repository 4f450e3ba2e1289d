// palpebra/error.hpp: errors as values.
//
// Every public function that can fail on its input returns Result<T>: either a
// value or an Error whose message names the file, line or field and says what
// was expected. Nothing in palpebra aborts on bad input.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace palpebra {

struct Error {
  std::string message;  // "file.obj:12: expected 3 coordinates after 'v', got 2"
};

template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}
  Result(Error error) : v_(std::move(error)) {}

  bool ok() const { return std::holds_alternative<T>(v_); }
  explicit operator bool() const { return ok(); }

  T& value() & { return std::get<T>(v_); }
  const T& value() const& { return std::get<T>(v_); }
  T&& value() && { return std::get<T>(std::move(v_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  const Error& error() const { return std::get<Error>(v_); }

 private:
  std::variant<T, Error> v_;
};

// Result<void>: success or an Error.
template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(Error error) : e_(std::move(error)) {}
  bool ok() const { return !e_.has_value(); }
  explicit operator bool() const { return ok(); }
  const Error& error() const { return *e_; }

 private:
  std::optional<Error> e_;
};

// The error's message, or "" when `r` succeeded (for messages and tests).
template <class T>
std::string error_message(const Result<T>& r) {
  return r ? std::string() : r.error().message;
}

// Implementations may throw Failure internally and convert it to an Error at the
// public boundary; it never escapes a public function.
struct Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace palpebra
