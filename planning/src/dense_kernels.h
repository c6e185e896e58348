// The reduced evaluator's inner loop as raw column-major kernels (internal to oasis::planning).
//
// A candidate's Woodbury update spends its time in three small dense products (n = 6(|T| + 2)
// rows, q = the step's measurement rank). They are built twice from one source
// (dense_kernels_body.inc): for the baseline instruction set and, on x86-64, for AVX2 with FMA;
// SelectedDenseKernels() picks the second when the processor has it. No Eigen type crosses this
// interface: the AVX2 build must not instantiate templates (Eigen's, the standard library's) that
// the linker could merge with the baseline build's, which Ceres and the rest of oasis use.
//
// Both builds fuse multiply-adds only where the source says so (-ffp-contract=off). SubtractGram
// computes P's lower triangle and mirrors it, so P stays exactly symmetric.
#pragma once

namespace oasis::planning_internal {

struct DenseKernels {
  const char* name;  // "baseline" or "avx2+fma"
  // C (m × q, leading dimension ldc) += A (m × k, lda) · B (k × q, ldb).
  void (*multiply_add)(long m, long k, long q, const double* A, long lda, const double* B,
                       long ldb, double* C, long ldc);
  // X (s × r, ldx) ← L⁻¹ X and ← L⁻ᵀ X, L (s × s, ldl) lower triangular with a nonzero diagonal.
  void (*solve_lower)(long s, long r, const double* L, long ldl, double* X, long ldx);
  void (*solve_lower_transposed)(long s, long r, const double* L, long ldl, double* X, long ldx);
  // X (m × q, ldx) ← X L⁻ᵀ, L (q × q, ldl) lower triangular with a nonzero diagonal.
  void (*solve_lower_transposed_right)(long m, long q, const double* L, long ldl, double* X,
                                       long ldx);
  // P (m × m, ldp, symmetric) −= K Kᵀ, K (m × q, ldk): the lower triangle, then mirrored.
  void (*subtract_gram)(long m, long q, const double* K, long ldk, double* P, long ldp);
};

const DenseKernels& BaselineDenseKernels();
// The AVX2+FMA build, or nullptr where it is not built or the processor lacks AVX2 or FMA.
const DenseKernels* Avx2DenseKernels();
// Avx2DenseKernels() when available, else BaselineDenseKernels(); chosen once.
const DenseKernels& SelectedDenseKernels();

}  // namespace oasis::planning_internal
