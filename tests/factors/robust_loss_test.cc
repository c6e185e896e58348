#include "oasis/factors/robust_loss.h"

#include <ceres/loss_function.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace oasis {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

const double kSquaredNorms[] = {0.0, 1e-6, 0.01, 0.3, 0.99, 1.01, 2.0, 4.0, 9.5, 100.0, 1e4};

TEST(RobustLossTest, NoneIsTheIdentity) {
  const RobustLoss none = RobustLoss::None();
  for (double s : kSquaredNorms) {
    EXPECT_EQ(none.Cost(s), s);
    EXPECT_EQ(none.Weight(s), 1.0);
  }
}

TEST(RobustLossTest, WeightIsTheDerivativeOfTheCost) {
  for (const RobustLoss& loss : {RobustLoss::None(), RobustLoss::Huber(1.0), RobustLoss::Huber(0.5),
                                 RobustLoss::Cauchy(1.0), RobustLoss::Cauchy(2.5)}) {
    for (double s : kSquaredNorms) {
      const double h = 1e-6 * std::max(1.0, s);
      if (s < h) continue;
      const double b = loss.scale * loss.scale;
      if (loss.type == RobustLoss::Type::kHuber && std::abs(s - b) < 2 * h) continue;  // kink
      const double numeric = (loss.Cost(s + h) - loss.Cost(s - h)) / (2.0 * h);
      EXPECT_NEAR(loss.Weight(s), numeric, 1e-8 * (1.0 + std::abs(numeric)))
          << ToString(loss.type) << " scale " << loss.scale << " s " << s;
    }
  }
}

TEST(RobustLossTest, MatchesCeresKernels) {
  for (double scale : {0.3, 1.0, 2.0}) {
    const ceres::HuberLoss huber(scale);
    const ceres::CauchyLoss cauchy(scale);
    for (double s : kSquaredNorms) {
      double rho[3];
      huber.Evaluate(s, rho);
      EXPECT_NEAR(RobustLoss::Huber(scale).Cost(s), rho[0], 1e-12 * (1.0 + rho[0]))
          << "huber " << scale << " s " << s;
      EXPECT_NEAR(RobustLoss::Huber(scale).Weight(s), rho[1], 1e-12) << "huber " << scale;
      cauchy.Evaluate(s, rho);
      EXPECT_NEAR(RobustLoss::Cauchy(scale).Cost(s), rho[0], 1e-12 * (1.0 + rho[0]))
          << "cauchy " << scale << " s " << s;
      EXPECT_NEAR(RobustLoss::Cauchy(scale).Weight(s), rho[1], 1e-12) << "cauchy " << scale;
    }
  }
}

TEST(RobustLossTest, KernelsAreQuadraticNearZeroAndDownweightOutliers) {
  for (const RobustLoss& loss : {RobustLoss::Huber(1.0), RobustLoss::Cauchy(1.0)}) {
    EXPECT_NEAR(loss.Cost(1e-8), 1e-8, 1e-15) << ToString(loss.type);
    EXPECT_NEAR(loss.Weight(0.0), 1.0, 1e-15);
    EXPECT_LT(loss.Cost(100.0), 100.0);
    EXPECT_LT(loss.Weight(100.0), 0.2);
  }
}

TEST(RobustLossTest, ValidateRefusesNonPositiveScale) {
  for (double scale : {0.0, -1.0, kNaN, kInf}) {
    for (const RobustLoss& loss : {RobustLoss::Huber(scale), RobustLoss::Cauchy(scale)}) {
      const Status status = loss.Validate();
      ASSERT_FALSE(status.ok()) << ToString(loss.type) << " " << scale;
      EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
      EXPECT_NE(status.message().find("scale"), std::string::npos) << status.message();
      EXPECT_NE(status.message().find(ToString(loss.type)), std::string::npos);
    }
  }
  EXPECT_TRUE(RobustLoss::Huber(0.1).Validate().ok());
  EXPECT_TRUE(RobustLoss::Cauchy(3.0).Validate().ok());
  EXPECT_TRUE(RobustLoss::None().Validate().ok());
}

TEST(RobustLossTest, ParsesTypeNames) {
  for (RobustLoss::Type type :
       {RobustLoss::Type::kNone, RobustLoss::Type::kHuber, RobustLoss::Type::kCauchy}) {
    auto parsed = ParseRobustLossType(ToString(type));
    ASSERT_TRUE(parsed.ok());
    EXPECT_EQ(*parsed, type);
  }
  auto unknown = ParseRobustLossType("tukey");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(unknown.status().message().find("tukey"), std::string::npos);
}

}  // namespace
}  // namespace oasis
