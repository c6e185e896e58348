#include "oasis/factors/whitening.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <random>

#include "testing/numeric_jacobian.h"

namespace oasis {
namespace {

using testing::RandomInformation;

Eigen::VectorXd RandomVector(unsigned seed, int n) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Eigen::VectorXd r(n);
  for (int i = 0; i < n; ++i) r(i) = uniform(rng);
  return r;
}

double MinEigenvalue(const Eigen::MatrixXd& m) {
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m, Eigen::EigenvaluesOnly)
      .eigenvalues()
      .minCoeff();
}

TEST(WhiteningTest, WhitenedNormIsTheInformationNorm) {
  for (unsigned seed = 0; seed < 20; ++seed) {
    for (int n : {1, 2, 5, 6}) {
      const Eigen::MatrixXd information = RandomInformation(seed, n, 0.5, 300.0);
      auto sqrt_information = SqrtInformation(information);
      ASSERT_TRUE(sqrt_information.ok()) << sqrt_information.status().ToString();
      const Eigen::MatrixXd& U = *sqrt_information;  // Lᵀ
      EXPECT_LT((U.transpose() * U - information).norm(), 1e-12 * information.norm());
      EXPECT_LT(U.triangularView<Eigen::StrictlyLower>().toDenseMatrix().norm(), 1e-300)
          << "Lᵀ is upper triangular";
      const Eigen::VectorXd r = RandomVector(seed + 100, n);
      const double expected = r.dot(information * r);
      EXPECT_NEAR((U * r).squaredNorm(), expected, 1e-12 * expected) << "seed " << seed;
    }
  }
}

TEST(WhiteningTest, WhiteningWithLInsteadOfLTransposeIsWrong) {
  // The classic pose-graph bug: L r has the right norm only for diagonal Λ.
  const Eigen::MatrixXd information = RandomInformation(3, 6, 1.0, 100.0);
  ASSERT_GT((information - Eigen::MatrixXd(information.diagonal().asDiagonal())).norm(), 1.0);
  auto sqrt_information = SqrtInformation(information);
  ASSERT_TRUE(sqrt_information.ok());
  const Eigen::MatrixXd L = sqrt_information->transpose();
  const Eigen::VectorXd r = RandomVector(4, 6);
  const double expected = r.dot(information * r);
  EXPECT_NEAR((*sqrt_information * r).squaredNorm(), expected, 1e-10 * expected);
  EXPECT_GT(std::abs((L * r).squaredNorm() - expected), 1e-3 * expected);

  // For a diagonal Λ both agree.
  const Eigen::MatrixXd diagonal = Eigen::VectorXd::LinSpaced(6, 1.0, 6.0).asDiagonal();
  auto diagonal_sqrt = SqrtInformation(diagonal);
  ASSERT_TRUE(diagonal_sqrt.ok());
  EXPECT_NEAR((*diagonal_sqrt * r).squaredNorm(), (diagonal_sqrt->transpose() * r).squaredNorm(),
              1e-12);
}

TEST(WhiteningTest, RefusesNonSymmetricInformationNamingTheEntry) {
  Eigen::MatrixXd information = RandomInformation(5, 4);
  information(1, 3) += 0.25;
  auto result = SqrtInformation(information);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(result.status().message().find("not symmetric"), std::string::npos);
  EXPECT_NE(result.status().message().find("(1,3)"), std::string::npos)
      << result.status().message();
  // Within the relative tolerance it is accepted.
  Eigen::MatrixXd nearly = RandomInformation(5, 4);
  nearly(1, 3) += 1e-12 * nearly.cwiseAbs().maxCoeff();
  EXPECT_TRUE(SqrtInformation(nearly).ok());
}

TEST(WhiteningTest, RefusesIndefiniteInformationNamingTheEigenvalue) {
  Eigen::MatrixXd information(3, 3);
  information << 2.0, 0.0, 0.0,  //
      0.0, 1.0, 2.0,             //
      0.0, 2.0, 1.0;             // eigenvalues 2, 3, −1
  auto result = SqrtInformation(information);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(result.status().message().find("not positive definite"), std::string::npos);
  EXPECT_NE(result.status().message().find("-1"), std::string::npos) << result.status().message();
  // Semi-definite is refused too.
  EXPECT_FALSE(SqrtInformation(Eigen::MatrixXd(Eigen::Vector3d(1.0, 0.0, 1.0).asDiagonal())).ok());
}

TEST(WhiteningTest, RefusesMalformedInformation) {
  auto empty = SqrtInformation(Eigen::MatrixXd(0, 0));
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.status().message().find("square"), std::string::npos);
  auto rectangular = SqrtInformation(Eigen::MatrixXd::Identity(2, 3));
  ASSERT_FALSE(rectangular.ok());
  EXPECT_NE(rectangular.status().message().find("2x3"), std::string::npos);
  Eigen::MatrixXd with_nan = Eigen::MatrixXd::Identity(3, 3);
  with_nan(2, 2) = std::numeric_limits<double>::quiet_NaN();
  auto not_finite = SqrtInformation(with_nan);
  ASSERT_FALSE(not_finite.ok());
  EXPECT_NE(not_finite.status().message().find("non-finite"), std::string::npos);
}

TEST(WhiteningTest, NearestPositiveDefiniteIsSymmetricPositiveDefinite) {
  for (unsigned seed = 0; seed < 10; ++seed) {
    // A symmetric matrix with negative and zero eigenvalues, plus some asymmetry.
    Eigen::MatrixXd m = RandomInformation(seed, 6, -5.0, 5.0);
    m(0, 5) += 0.1;
    ASSERT_FALSE(SqrtInformation(m).ok());
    const Eigen::MatrixXd repaired = NearestPositiveDefinite(m, 1e-6);
    EXPECT_LT((repaired - repaired.transpose()).norm(), 1e-12);
    EXPECT_GT(MinEigenvalue(repaired), 0.0);
    EXPECT_TRUE(SqrtInformation(repaired).ok()) << "seed " << seed;
    // The floor is relative to the largest |eigenvalue|.
    const double largest = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (m + m.transpose()),
                                                                          Eigen::EigenvaluesOnly)
                               .eigenvalues()
                               .cwiseAbs()
                               .maxCoeff();
    EXPECT_NEAR(MinEigenvalue(repaired), 1e-6 * largest, 1e-9 * largest);
  }
}

TEST(WhiteningTest, NearestPositiveDefiniteKeepsAPositiveDefiniteMatrix) {
  const Eigen::MatrixXd information = RandomInformation(8, 5, 1.0, 1e4);
  EXPECT_LT((NearestPositiveDefinite(information) - information).norm(), 1e-9 * information.norm());
}

}  // namespace
}  // namespace oasis
