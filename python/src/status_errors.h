// A non-OK Status as the Python exception a caller expects: InvalidArgument → ValueError,
// NotFound → KeyError, anything else → RuntimeError, each with the Status message.
#pragma once

#include <pybind11/pybind11.h>

#include <stdexcept>
#include <utility>

#include "oasis/base/status.h"

namespace oasis::python {

[[noreturn]] inline void ThrowStatus(const Status& status) {
  switch (status.code()) {
    case StatusCode::kInvalidArgument:
      throw pybind11::value_error(status.message());
    case StatusCode::kNotFound:
      throw pybind11::key_error(status.message());
    default:
      throw std::runtime_error(status.message());
  }
}

inline void ThrowIfError(const Status& status) {
  if (!status.ok()) ThrowStatus(status);
}

template <typename T>
T ValueOrThrow(StatusOr<T> value) {
  if (!value.ok()) ThrowStatus(value.status());
  return std::move(value).value();
}

}  // namespace oasis::python
