#include "oasis/planning/nelder_mead.h"

#include <gtest/gtest.h>

#include <cmath>

namespace oasis {
namespace {

double Rosenbrock(const Eigen::VectorXd& x) {
  return std::pow(1.0 - x[0], 2) + 100.0 * std::pow(x[1] - x[0] * x[0], 2);
}

TEST(NelderMeadTest, FindsTheRosenbrockMinimum) {
  const Eigen::Vector2d start(-1.2, 1.0);
  NelderMeadOptions options;
  options.max_evaluations = 2000;
  options.tolerance = 1e-9;
  const auto result = MinimizeNelderMead(
      [](const Eigen::VectorXd& x) -> StatusOr<double> { return Rosenbrock(x); }, start,
      Rosenbrock(start), Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(-5, -5),
      Eigen::Vector2d(5, 5), options);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  EXPECT_NEAR(result->best[0], 1.0, 1e-4);
  EXPECT_NEAR(result->best[1], 1.0, 1e-4);
  EXPECT_LT(result->best_cost, 1e-8);
  EXPECT_LE(result->evaluations, 2000);
}

TEST(NelderMeadTest, StaysInTheBoxAndKeepsFixedDimensions) {
  // The unconstrained minimum (3, −2, 7) lies outside x0 ≤ 2; x2 has no step, so it stays.
  const auto cost = [](const Eigen::VectorXd& x) -> StatusOr<double> {
    if ((x.array() < -4.0).any() || x[0] > 2.0) return InternalError("left the box");
    return std::pow(x[0] - 3.0, 2) + std::pow(x[1] + 2.0, 2) + std::pow(x[2] - 7.0, 2);
  };
  const Eigen::Vector3d start(0.0, 0.0, 1.0);
  NelderMeadOptions options;
  options.max_evaluations = 500;
  options.tolerance = 1e-8;
  const auto result = MinimizeNelderMead(cost, start, *cost(start), Eigen::Vector3d(0.5, 0.5, 0.0),
                                         Eigen::Vector3d::Constant(-4.0),
                                         Eigen::Vector3d(2.0, 4.0, 4.0), options);
  ASSERT_TRUE(result.ok()) << result.status().ToString();
  EXPECT_NEAR(result->best[0], 2.0, 1e-6);
  EXPECT_NEAR(result->best[1], -2.0, 1e-4);
  EXPECT_EQ(result->best[2], 1.0);
}

TEST(NelderMeadTest, SpendsAtMostTheBudgetAndPassesOnErrors) {
  int calls = 0;
  const auto counted = [&](const Eigen::VectorXd& x) -> StatusOr<double> {
    ++calls;
    return Rosenbrock(x);
  };
  NelderMeadOptions options;
  options.max_evaluations = 7;
  options.tolerance = 1e-12;
  const Eigen::Vector2d start(-1.2, 1.0);
  const auto result = MinimizeNelderMead(counted, start, Rosenbrock(start), Eigen::Vector2d(0.5, 0.5),
                                         Eigen::Vector2d(-5, -5), Eigen::Vector2d(5, 5), options);
  ASSERT_TRUE(result.ok());
  EXPECT_LE(calls, 7);
  EXPECT_EQ(result->evaluations, calls);
  EXPECT_LE(result->best_cost, Rosenbrock(start));

  const auto failing = [](const Eigen::VectorXd&) -> StatusOr<double> {
    return NumericalFailureError("not positive definite");
  };
  const auto failed = MinimizeNelderMead(failing, start, 1.0, Eigen::Vector2d(0.5, 0.5),
                                         Eigen::Vector2d(-5, -5), Eigen::Vector2d(5, 5), options);
  EXPECT_EQ(failed.status().code(), StatusCode::kNumericalFailure);
  const auto mismatched = MinimizeNelderMead(failing, start, 1.0, Eigen::Vector3d::Zero(),
                                             Eigen::Vector2d(-5, -5), Eigen::Vector2d(5, 5), options);
  EXPECT_EQ(mismatched.status().code(), StatusCode::kInvalidArgument);
}

}  // namespace
}  // namespace oasis
