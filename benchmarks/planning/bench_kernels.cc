// bench_kernels: the reduced evaluator's Woodbury update, kernel by kernel, in each build of the
// kernels (baseline, and AVX2+FMA where the processor has it) against Eigen's products, with
// Google Benchmark. The state has n = 6(|T| + 2) rows for |T| keyframes; the step's measurement
// rank is q = 6 (odometry) or 11 (odometry and a registration).
//
//   OPENBLAS_NUM_THREADS=1 build/bin/bench_kernels [--benchmark_filter=gram]
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <string>

#include "dense_kernels.h"

namespace {

using oasis::planning_internal::DenseKernels;

struct Operands {
  Eigen::MatrixXd P, V, G, L;
  Operands(long n, long q) {
    const Eigen::MatrixXd A = Eigen::MatrixXd::Random(n, n);
    P = A * A.transpose() + n * Eigen::MatrixXd::Identity(n, n);
    V = Eigen::MatrixXd::Random(n, q);
    G = Eigen::MatrixXd::Zero(n, q);
    const Eigen::MatrixXd B = Eigen::MatrixXd::Random(q, q);
    L = (B * B.transpose() + q * Eigen::MatrixXd::Identity(q, q)).llt().matrixL();
  }
};

// G += P V: the update's gain product.
void MultiplyAdd(benchmark::State& state, const DenseKernels* kernels) {
  const long n = state.range(0), q = state.range(1);
  Operands o(n, q);
  for (auto _ : state) {
    if (kernels != nullptr) {
      kernels->multiply_add(n, n, q, o.P.data(), n, o.V.data(), n, o.G.data(), n);
    } else {
      o.G.noalias() += o.P * o.V;
    }
    benchmark::DoNotOptimize(o.G.data());
  }
  state.SetItemsProcessed(state.iterations() * n * n * q);
}

// X ← X L⁻ᵀ: the gain's whitening.
void SolveRight(benchmark::State& state, const DenseKernels* kernels) {
  const long n = state.range(0), q = state.range(1);
  Operands o(n, q);
  for (auto _ : state) {
    Eigen::MatrixXd X = o.V;
    if (kernels != nullptr) {
      kernels->solve_lower_transposed_right(n, q, o.L.data(), q, X.data(), n);
    } else {
      o.L.triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(X);
    }
    benchmark::DoNotOptimize(X.data());
  }
  state.SetItemsProcessed(state.iterations() * n * q * q / 2);
}

// P −= K Kᵀ: the covariance update itself.
void SubtractGram(benchmark::State& state, const DenseKernels* kernels) {
  const long n = state.range(0), q = state.range(1);
  Operands o(n, q);
  const Eigen::MatrixXd K = 1e-3 * o.V;
  for (auto _ : state) {
    if (kernels != nullptr) {
      kernels->subtract_gram(n, q, K.data(), n, o.P.data(), n);
    } else {
      o.P.selfadjointView<Eigen::Lower>().rankUpdate(K, -1.0);
      o.P.triangularView<Eigen::StrictlyUpper>() = o.P.transpose();
    }
    benchmark::DoNotOptimize(o.P.data());
  }
  state.SetItemsProcessed(state.iterations() * n * n * q / 2);
}

void Register(const std::string& build, const DenseKernels* kernels) {
  for (auto [name, function] : {std::pair{"multiply_add", &MultiplyAdd},
                                std::pair{"solve_lower_transposed_right", &SolveRight},
                                std::pair{"subtract_gram", &SubtractGram}}) {
    auto* benchmark = benchmark::RegisterBenchmark((build + "/" + name).c_str(), function, kernels);
    for (long keyframes : {2, 4, 8}) {
      for (long q : {6, 11}) benchmark->Args({6 * (keyframes + 2), q});
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  Register("eigen", nullptr);
  Register("baseline", &oasis::planning_internal::BaselineDenseKernels());
  if (const DenseKernels* avx2 = oasis::planning_internal::Avx2DenseKernels()) Register("avx2", avx2);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
