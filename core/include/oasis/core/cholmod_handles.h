// Owning handles for CHOLMOD's sparse and dense matrices (cholmod_l_* interface), shared by the
// implementations that call CHOLMOD directly. Include it from .cc files only: it pulls in
// SuiteSparse, which no public oasis header needs.
#pragma once

#include <cholmod.h>

#include <memory>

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

}  // namespace oasis
