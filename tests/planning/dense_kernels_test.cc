// The evaluator's raw kernels (planning/src/dense_kernels.h, internal to oasis::planning) against
// Eigen's products and solves, for every build this machine can run, on ragged sizes and with
// leading dimensions larger than the rows.
#include "../../planning/src/dense_kernels.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cstdlib>
#include <string>
#include <vector>

namespace oasis::planning_internal {
namespace {

constexpr long kPadding = 3;  // rows of every leading dimension beyond the matrix's own

std::vector<const DenseKernels*> Builds() {
  std::vector<const DenseKernels*> builds = {&BaselineDenseKernels()};
  if (Avx2DenseKernels() != nullptr) builds.push_back(Avx2DenseKernels());
  return builds;
}

// A column-major matrix of `rows` with leading dimension rows + kPadding, random entries.
Eigen::MatrixXd Padded(long rows, long cols, unsigned seed) {
  std::srand(seed);
  return Eigen::MatrixXd::Random(rows + kPadding, cols);
}

TEST(DenseKernelsTest, TheAvx2BuildIsChosenWhereTheProcessorHasIt) {
#if defined(__x86_64__)
  // The build compiles it on x86-64 (planning/CMakeLists.txt): a processor with AVX2 and FMA
  // must get it, so a build that silently left it out fails here.
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) {
    ASSERT_NE(Avx2DenseKernels(), nullptr);
  }
#endif
  const std::string selected = SelectedDenseKernels().name;
  EXPECT_EQ(selected, Avx2DenseKernels() != nullptr ? "avx2+fma" : "baseline");
}

TEST(DenseKernelsTest, MultiplyAddEqualsEigensProduct) {
  for (const DenseKernels* kernels : Builds()) {
    for (long m : {1, 3, 4, 7, 8, 13, 30}) {
      for (long q : {1, 2, 3, 4, 5, 9}) {
        for (long k : {1, 6, 17}) {
        const Eigen::MatrixXd A = Padded(m, k, 1), B = Padded(k, q, 2);
        Eigen::MatrixXd C = Padded(m, q, 3);
        const Eigen::MatrixXd expected_padding = C.bottomRows(kPadding);
        const Eigen::MatrixXd expected = C.topRows(m) + A.topRows(m) * B.topRows(k);
        kernels->multiply_add(m, k, q, A.data(), A.rows(), B.data(), B.rows(), C.data(), C.rows());
        EXPECT_LT((C.topRows(m) - expected).cwiseAbs().maxCoeff(), 1e-13)
            << kernels->name << " m " << m << " k " << k << " q " << q;
        EXPECT_EQ(C.bottomRows(kPadding), expected_padding) << kernels->name;
        }
      }
    }
  }
}

TEST(DenseKernelsTest, SolveLowerTransposedRightEqualsEigensTriangularSolve) {
  for (const DenseKernels* kernels : Builds()) {
    for (long m : {1, 5, 8, 12, 31}) {
      for (long q : {1, 3, 8, 13}) {
        const Eigen::MatrixXd S = Eigen::MatrixXd::Random(q, q);
        const Eigen::MatrixXd spd = S * S.transpose() + Eigen::MatrixXd::Identity(q, q);
        const Eigen::LLT<Eigen::MatrixXd> llt(spd);
        const Eigen::MatrixXd L = llt.matrixLLT();  // lower triangle L, upper the input's
        Eigen::MatrixXd X = Padded(m, q, 4);
        const Eigen::MatrixXd expected_padding = X.bottomRows(kPadding);
        // X L⁻ᵀ = (L⁻¹ Xᵀ)ᵀ
        const Eigen::MatrixXd expected =
            llt.matrixL().solve(X.topRows(m).transpose()).transpose();
        kernels->solve_lower_transposed_right(m, q, L.data(), q, X.data(), X.rows());
        EXPECT_LT((X.topRows(m) - expected).cwiseAbs().maxCoeff(), 1e-12)
            << kernels->name << " m " << m << " q " << q;
        EXPECT_EQ(X.bottomRows(kPadding), expected_padding) << kernels->name;
      }
    }
  }
}

TEST(DenseKernelsTest, SolveLowerAndItsTransposeEqualEigensTriangularSolves) {
  for (const DenseKernels* kernels : Builds()) {
    for (long s : {1, 3, 6, 7, 12, 31}) {
      for (long r : {1, 6}) {
        const Eigen::MatrixXd S = Eigen::MatrixXd::Random(s, s);
        const Eigen::MatrixXd spd = S * S.transpose() + Eigen::MatrixXd::Identity(s, s);
        const Eigen::LLT<Eigen::MatrixXd> llt(spd);
        // L in the top rows of a taller matrix (leading dimension s + kPadding), as Augment
        // passes its growing prior factor; lower triangle L, upper the input's.
        Eigen::MatrixXd L = Eigen::MatrixXd::Constant(s + kPadding, s, 9.0);
        L.topRows(s) = llt.matrixLLT();
        const Eigen::MatrixXd X = Padded(s, r, 7);
        const Eigen::MatrixXd forward = llt.matrixL().solve(X.topRows(s));
        const Eigen::MatrixXd backward = llt.matrixU().solve(X.topRows(s));  // U = Lᵀ
        Eigen::MatrixXd solved = X;
        kernels->solve_lower(s, r, L.data(), L.rows(), solved.data(), solved.rows());
        EXPECT_LT((solved.topRows(s) - forward).cwiseAbs().maxCoeff(), 1e-12)
            << kernels->name << " s " << s << " r " << r;
        EXPECT_EQ(solved.bottomRows(kPadding), X.bottomRows(kPadding)) << kernels->name;
        solved = X;
        kernels->solve_lower_transposed(s, r, L.data(), L.rows(), solved.data(), solved.rows());
        EXPECT_LT((solved.topRows(s) - backward).cwiseAbs().maxCoeff(), 1e-12)
            << kernels->name << " s " << s << " r " << r;
        EXPECT_EQ(solved.bottomRows(kPadding), X.bottomRows(kPadding)) << kernels->name;
      }
    }
  }
}

TEST(DenseKernelsTest, SubtractGramEqualsEigensAndLeavesPExactlySymmetric) {
  for (const DenseKernels* kernels : Builds()) {
    for (long m : {1, 2, 6, 7, 12, 18, 30, 57}) {
      for (long q : {1, 3, 8, 13}) {
        const Eigen::MatrixXd K = Padded(m, q, 5);
        const Eigen::MatrixXd S = Eigen::MatrixXd::Random(m, m);
        Eigen::MatrixXd P = Eigen::MatrixXd::Zero(m + kPadding, m);
        P.topRows(m) = S * S.transpose();
        P.bottomRows(kPadding).setConstant(7.0);
        const Eigen::MatrixXd expected = P.topRows(m) - K.topRows(m) * K.topRows(m).transpose();
        kernels->subtract_gram(m, q, K.data(), K.rows(), P.data(), P.rows());
        const Eigen::MatrixXd result = P.topRows(m);
        EXPECT_LT((result - expected).cwiseAbs().maxCoeff(), 1e-12)
            << kernels->name << " m " << m << " q " << q;
        EXPECT_EQ(result, result.transpose()) << kernels->name << " m " << m << " q " << q;
        EXPECT_TRUE((P.bottomRows(kPadding).array() == 7.0).all()) << kernels->name;
      }
    }
  }
}

TEST(DenseKernelsTest, TheBuildsAgreeToRoundoff) {
  if (Avx2DenseKernels() == nullptr) GTEST_SKIP() << "no AVX2+FMA build on this machine";
  const long m = 42, q = 11;
  const Eigen::MatrixXd K = Padded(m, q, 6);
  const Eigen::MatrixXd S = Eigen::MatrixXd::Random(m, m);
  Eigen::MatrixXd baseline = S * S.transpose(), avx2 = baseline;
  BaselineDenseKernels().subtract_gram(m, q, K.data(), K.rows(), baseline.data(), m);
  Avx2DenseKernels()->subtract_gram(m, q, K.data(), K.rows(), avx2.data(), m);
  EXPECT_LT((baseline - avx2).cwiseAbs().maxCoeff(), 1e-13);
}

}  // namespace
}  // namespace oasis::planning_internal
