// The baseline build of the evaluator's kernels (dense_kernels.h): the compiler's default
// instruction set, no fused multiply-add.
#include "dense_kernels.h"

#define OASIS_KERNEL_NAMESPACE baseline
#define OASIS_KERNEL_NAME "baseline"
#define OASIS_FUSED_MULTIPLY_ADD(a, b, c) ((a) * (b) + (c))
#define OASIS_FUSED_MULTIPLY_ADD4(a, b, c) ((a) * (b) + (c))
#include "dense_kernels_body.inc"
