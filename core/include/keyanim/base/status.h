// Status and Result<T>: keyanim's error type. No exception crosses a library
// boundary; every fallible function returns one of these, and the message names
// the input (a file, a joint, a frame) and the problem in one line, e.g.
//   "horse.glb: truncated at byte 1200 (file is 1200 of 353020 bytes)".
#pragma once

#include <cassert>
#include <optional>
#include <string>
#include <utility>

namespace keyanim {

enum class StatusCode {
  kOk = 0,
  kInvalidArgument,  // bad option or parameter value
  kNotFound,         // a file, joint, animation or frame that does not exist
  kDataLoss,         // a file that exists but cannot be parsed (truncated, corrupt)
  kFailedPrecondition,  // valid input the algorithm cannot use (no skin, singular keys)
  kIoError,          // cannot write an output
  kInternal,
};

class [[nodiscard]] Status {
 public:
  Status() = default;  // OK
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}

  static Status Ok() { return Status(); }
  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }

  // Prefixes the message with context ("horse.glb: " + message); OK stays OK.
  Status WithContext(const std::string& context) const {
    if (ok()) return *this;
    return Status(code_, context + ": " + message_);
  }

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

inline Status InvalidArgument(std::string m) { return {StatusCode::kInvalidArgument, std::move(m)}; }
inline Status NotFound(std::string m) { return {StatusCode::kNotFound, std::move(m)}; }
inline Status DataLoss(std::string m) { return {StatusCode::kDataLoss, std::move(m)}; }
inline Status FailedPrecondition(std::string m) {
  return {StatusCode::kFailedPrecondition, std::move(m)};
}
inline Status IoError(std::string m) { return {StatusCode::kIoError, std::move(m)}; }
inline Status Internal(std::string m) { return {StatusCode::kInternal, std::move(m)}; }

// A value or the Status that explains why there is none.
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : value_(std::move(value)) {}  // NOLINT: implicit by design
  Result(Status status) : status_(std::move(status)) {  // NOLINT
    assert(!status_.ok() && "Result constructed from an OK status without a value");
    if (status_.ok()) status_ = Internal("Result built from OK status without a value");
  }

  bool ok() const { return status_.ok(); }
  const Status& status() const { return status_; }
  const T& value() const& { assert(ok()); return *value_; }
  T& value() & { assert(ok()); return *value_; }
  T&& value() && { assert(ok()); return std::move(*value_); }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

 private:
  Status status_;
  std::optional<T> value_;
};

}  // namespace keyanim

// Returns early from the enclosing function when `expr` is not OK.
#define KEYANIM_RETURN_IF_ERROR(expr)          \
  do {                                         \
    ::keyanim::Status _ka_status = (expr);     \
    if (!_ka_status.ok()) return _ka_status;   \
  } while (0)

#define KEYANIM_CONCAT_INNER(a, b) a##b
#define KEYANIM_CONCAT(a, b) KEYANIM_CONCAT_INNER(a, b)
// KEYANIM_ASSIGN_OR_RETURN(auto x, F()); declares x from a Result or returns its status.
#define KEYANIM_ASSIGN_OR_RETURN(decl, expr)                              \
  auto KEYANIM_CONCAT(_ka_result_, __LINE__) = (expr);                    \
  if (!KEYANIM_CONCAT(_ka_result_, __LINE__).ok())                        \
    return KEYANIM_CONCAT(_ka_result_, __LINE__).status();                \
  decl = std::move(KEYANIM_CONCAT(_ka_result_, __LINE__)).value()
