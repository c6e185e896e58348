// Status and StatusOr<T>: how oasis reports errors in caller input without aborting or throwing.
//
// Every library entry point that can fail on caller input returns a Status (or a StatusOr<T>
// carrying the value on success). Messages name the offending line, node, edge or field and the
// value, e.g. "line 118: EDGE_SE3:QUAT 7 9: information matrix is not positive definite".
#pragma once

#include <optional>
#include <string>
#include <utility>

namespace oasis {

enum class StatusCode {
  kOk,
  kInvalidArgument,     // the caller's input is malformed or out of range
  kNotFound,            // a named node, edge, file or plugin does not exist
  kAlreadyExists,       // a node or plugin with that id/name is already present
  kFailedPrecondition,  // the object is not in a state that allows the call (no gauge, not set up)
  kNumericalFailure,    // a factorization or solve failed (singular or indefinite system)
  kUnavailable,         // an external resource (file, shared library) could not be used
  kInternal,            // a broken internal invariant; please report
};

const char* ToString(StatusCode code);

class [[nodiscard]] Status {
 public:
  Status() = default;  // OK
  Status(StatusCode code, std::string message) : code_(code), message_(std::move(message)) {}

  static Status Ok() { return Status(); }

  bool ok() const { return code_ == StatusCode::kOk; }
  StatusCode code() const { return code_; }
  const std::string& message() const { return message_; }

  // "OK" or "INVALID_ARGUMENT: <message>".
  std::string ToString() const;

  // Returns a copy whose message is "<context>: <message>" (OK stays OK).
  Status WithContext(const std::string& context) const;

 private:
  StatusCode code_ = StatusCode::kOk;
  std::string message_;
};

inline Status InvalidArgumentError(std::string message) {
  return Status(StatusCode::kInvalidArgument, std::move(message));
}
inline Status NotFoundError(std::string message) {
  return Status(StatusCode::kNotFound, std::move(message));
}
inline Status AlreadyExistsError(std::string message) {
  return Status(StatusCode::kAlreadyExists, std::move(message));
}
inline Status FailedPreconditionError(std::string message) {
  return Status(StatusCode::kFailedPrecondition, std::move(message));
}
inline Status NumericalFailureError(std::string message) {
  return Status(StatusCode::kNumericalFailure, std::move(message));
}
inline Status UnavailableError(std::string message) {
  return Status(StatusCode::kUnavailable, std::move(message));
}
inline Status InternalError(std::string message) {
  return Status(StatusCode::kInternal, std::move(message));
}

// A value or the Status explaining why there is none. Accessing value() of an error is an
// internal invariant violation (checked with assert in debug builds); test ok() first.
template <typename T>
class [[nodiscard]] StatusOr {
 public:
  StatusOr(const T& value) : value_(value) {}                 // NOLINT: implicit by design
  StatusOr(T&& value) : value_(std::move(value)) {}           // NOLINT: implicit by design
  StatusOr(Status status) : status_(std::move(status)) {      // NOLINT: implicit by design
    if (status_.ok()) status_ = InternalError("StatusOr constructed from an OK status");
  }

  bool ok() const { return status_.ok(); }
  const Status& status() const { return status_; }

  const T& value() const& { return *value_; }
  T& value() & { return *value_; }
  T&& value() && { return std::move(*value_); }
  const T& operator*() const& { return *value_; }
  T& operator*() & { return *value_; }
  const T* operator->() const { return &*value_; }
  T* operator->() { return &*value_; }

 private:
  Status status_;
  std::optional<T> value_;
};

}  // namespace oasis

#define OASIS_STATUS_CONCAT_INNER(a, b) a##b
#define OASIS_STATUS_CONCAT(a, b) OASIS_STATUS_CONCAT_INNER(a, b)

// Returns the Status from the enclosing function if `expr` is not OK.
#define OASIS_RETURN_IF_ERROR(expr)                  \
  do {                                               \
    ::oasis::Status oasis_status_ = (expr);          \
    if (!oasis_status_.ok()) return oasis_status_;   \
  } while (false)

// `OASIS_ASSIGN_OR_RETURN(auto x, MakeX());` declares x from a StatusOr or returns its error.
#define OASIS_ASSIGN_OR_RETURN(lhs, expr) \
  OASIS_ASSIGN_OR_RETURN_IMPL(OASIS_STATUS_CONCAT(oasis_statusor_, __LINE__), lhs, expr)
#define OASIS_ASSIGN_OR_RETURN_IMPL(tmp, lhs, expr) \
  auto tmp = (expr);                                \
  if (!tmp.ok()) return tmp.status();               \
  lhs = std::move(tmp).value()
