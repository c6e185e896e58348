// The AVX2+FMA build of the evaluator's kernels (dense_kernels.h), compiled with -mavx2 -mfma
// (planning/CMakeLists.txt) and called only where the processor has both.
#include "dense_kernels.h"

#define OASIS_KERNEL_NAMESPACE avx2
#define OASIS_KERNEL_NAME "avx2+fma"
#define OASIS_FUSED_MULTIPLY_ADD(a, b, c) __builtin_fma((a), (b), (c))
#define OASIS_FUSED_MULTIPLY_ADD4(a, b, c) __builtin_ia32_vfmaddpd256((a), (b), (c))
#include "dense_kernels_body.inc"
