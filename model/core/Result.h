#pragma once
// Result types for IO and parsing: a value or a message a user can act on.

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace lps {

// Bad input is the user's to fix (exit code 2); internal errors are ours (exit code 1).
enum class ErrorKind { kBadInput, kInternal };

struct Error {
  std::string message;
  ErrorKind kind = ErrorKind::kBadInput;
};

namespace detail {
// Reading the wrong side of a Status or Result is a programming error; throwing names it
// instead of reading an empty optional (undefined behaviour).
[[noreturn]] inline void throwWrongAccess(const std::string& what) { throw std::logic_error(what); }
}  // namespace detail

// Success or an Error, for operations without a value. Ignoring one is a compile warning.
class [[nodiscard]] Status {
 public:
  Status() = default;
  Status(Error error) : error_(std::move(error)) {}  // NOLINT: implicit by design
  static Status ok() { return Status(); }

  bool isOk() const { return !error_.has_value(); }
  explicit operator bool() const { return isOk(); }
  const Error& error() const { return checkedError(); }
  const std::string& message() const { return checkedError().message; }

 private:
  const Error& checkedError() const {
    if (!error_) detail::throwWrongAccess("Status::error() read on success");
    return *error_;
  }
  std::optional<Error> error_;
};

// A value of type T or an Error. Ignoring one is a compile warning.
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : value_(std::move(value)) {}      // NOLINT: implicit by design
  Result(Error error) : error_(std::move(error)) {}  // NOLINT: implicit by design

  bool isOk() const { return value_.has_value(); }
  explicit operator bool() const { return isOk(); }
  const T& value() const& { return checkedValue(); }
  T& value() & { return checkedValue(); }
  T&& value() && { return std::move(checkedValue()); }
  const T& operator*() const& { return checkedValue(); }
  T& operator*() & { return checkedValue(); }
  const T* operator->() const { return &checkedValue(); }
  T* operator->() { return &checkedValue(); }
  const Error& error() const { return checkedError(); }
  const std::string& message() const { return checkedError().message; }
  Status status() const { return isOk() ? Status() : Status(*error_); }

 private:
  const T& checkedValue() const {
    if (!value_) detail::throwWrongAccess("Result::value() read on an error: " + error_->message);
    return *value_;
  }
  T& checkedValue() { return const_cast<T&>(std::as_const(*this).checkedValue()); }
  const Error& checkedError() const {
    if (!error_) detail::throwWrongAccess("Result::error() read on success");
    return *error_;
  }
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
