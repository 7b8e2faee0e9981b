#pragma once
// Result types for IO and parsing: a value or a message a user can act on.

#include <optional>
#include <string>
#include <utility>

namespace lps {

// Bad input is the user's to fix (exit code 2); internal errors are ours (exit code 1).
enum class ErrorKind { kBadInput, kInternal };

struct Error {
  std::string message;
  ErrorKind kind = ErrorKind::kBadInput;
};

// Success or an Error, for operations without a value.
class Status {
 public:
  Status() = default;
  Status(Error error) : error_(std::move(error)) {}  // NOLINT: implicit by design
  static Status ok() { return Status(); }

  bool isOk() const { return !error_.has_value(); }
  explicit operator bool() const { return isOk(); }
  const Error& error() const { return *error_; }
  const std::string& message() const { return error_->message; }

 private:
  std::optional<Error> error_;
};

// A value of type T or an Error.
template <class T>
class Result {
 public:
  Result(T value) : value_(std::move(value)) {}      // NOLINT: implicit by design
  Result(Error error) : error_(std::move(error)) {}  // NOLINT: implicit by design

  bool isOk() const { return value_.has_value(); }
  explicit operator bool() const { return isOk(); }
  const T& value() const& { return *value_; }
  T& value() & { return *value_; }
  T&& value() && { return std::move(*value_); }
  const T& operator*() const& { return *value_; }
  T& operator*() & { return *value_; }
  const T* operator->() const { return &*value_; }
  T* operator->() { return &*value_; }
  const Error& error() const { return *error_; }
  const std::string& message() const { return error_->message; }
  Status status() const { return isOk() ? Status() : Status(*error_); }

 private:
  std::optional<T> value_;
  std::optional<Error> error_;
};

inline Error badInput(std::string message) {
  return Error{std::move(message), ErrorKind::kBadInput};
}
inline Error internalError(std::string message) {
  return Error{std::move(message), ErrorKind::kInternal};
}

}  // namespace lps
