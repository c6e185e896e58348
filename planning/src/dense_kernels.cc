#include "dense_kernels.h"

namespace oasis::planning_internal {
namespace baseline {
extern const DenseKernels kKernels;
}
#if OASIS_HAVE_AVX2_KERNELS
namespace avx2 {
extern const DenseKernels kKernels;
}
#endif

const DenseKernels& BaselineDenseKernels() { return baseline::kKernels; }

const DenseKernels* Avx2DenseKernels() {
#if OASIS_HAVE_AVX2_KERNELS
  static const bool supported = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return supported ? &avx2::kKernels : nullptr;
#else
  return nullptr;
#endif
}

const DenseKernels& SelectedDenseKernels() {
  static const DenseKernels& selected =
      Avx2DenseKernels() != nullptr ? *Avx2DenseKernels() : BaselineDenseKernels();
  return selected;
}

}  // namespace oasis::planning_internal
