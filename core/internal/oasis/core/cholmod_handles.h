// Owning handles and error reporting for CHOLMOD's sparse and dense matrices (cholmod_l_* interface), shared by the
// implementations that call CHOLMOD directly. Include it from .cc files only: it pulls in
// SuiteSparse, which no public oasis header needs.
#pragma once

#include <cholmod.h>

#include <memory>
#include <string>

#include "oasis/base/status.h"

namespace oasis {

struct CholmodSparseDeleter {
  cholmod_common* common;
  void operator()(cholmod_sparse* matrix) const { cholmod_l_free_sparse(&matrix, common); }
};
struct CholmodDenseDeleter {
  cholmod_common* common;
  void operator()(cholmod_dense* matrix) const { cholmod_l_free_dense(&matrix, common); }
};
using CholmodSparsePtr = std::unique_ptr<cholmod_sparse, CholmodSparseDeleter>;
using CholmodDensePtr = std::unique_ptr<cholmod_dense, CholmodDenseDeleter>;

// NumericalFailure "CHOLMOD <step> failed with status <s> (out of memory)" for a failed call.
inline Status CholmodFailure(const std::string& step, const cholmod_common& common) {
  std::string message = "CHOLMOD " + step + " failed with status " + std::to_string(common.status);
  if (common.status == CHOLMOD_OUT_OF_MEMORY) message += " (out of memory)";
  if (common.status == CHOLMOD_TOO_LARGE) message += " (problem too large)";
  return NumericalFailureError(message);
}

}  // namespace oasis
