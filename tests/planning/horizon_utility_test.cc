#include "oasis/planning/horizon_utility.h"

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Cholesky>

#include "oasis/core/covariance_recovery.h"
#include "testing/numeric_jacobian.h"
#include "testing/survey_fixture.h"

namespace oasis {
namespace {

using testing::MakeSurveyFixture;

// Σ of the last pose of `edge` after a prior Σ_n on its tail, in information form: the edge's
// factor blocks and Σ_n⁻¹ on x_0, inverted densely.
Matrix6d DenseLastCovariance(const EdgeInformation& edge, const Matrix6d& terminal) {
  const int size = 6 * (edge.num_poses() + 1);
  Eigen::MatrixXd lambda = Eigen::MatrixXd::Zero(size, size);
  lambda.topLeftCorner<6, 6>() = terminal.inverse();
  for (const InformationBlock& block : edge.blocks) {
    EXPECT_EQ(block.row.kind, PoseReference::Kind::kEdgePose);
    EXPECT_EQ(block.col.kind, PoseReference::Kind::kEdgePose);
    lambda.block<6, 6>(6 * block.row.index, 6 * block.col.index) += block.block;
    if (!(block.row == block.col)) {
      lambda.block<6, 6>(6 * block.col.index, 6 * block.row.index) += block.block.transpose();
    }
  }
  return lambda.llt().solve(Eigen::MatrixXd::Identity(size, size)).bottomRightCorner<6, 6>();
}

// The reference Ū_H: U at x_k is what the robot carries when it gets there, from the factors up
// to x_k, so each x_k gets the dense inverse of the horizon cut at x_k.
double DenseMeanUncertainty(const HorizonUtility& horizon, const PlanningProblem& problem,
                            const Matrix6d& terminal, UtilityCriterion criterion) {
  const EdgeInformation& edge = horizon.edge();
  double sum = 0.0;
  for (int k = 1; k <= edge.num_poses(); ++k) {
    auto cut = ComputeEdgeWithoutRegistrations(edge.tail, edge.poses[k - 1],
                                               problem.odometry_step_length, problem);
    EXPECT_TRUE(cut.ok());
    EXPECT_EQ(cut->num_poses(), k);
    sum += Utility(DenseLastCovariance(*cut, terminal), criterion);
  }
  return sum / edge.num_poses();
}

TEST(HorizonUtilityTest, MeanUncertaintyMatchesTheDenseInverse) {
  auto fixture = MakeSurveyFixture();
  for (UtilityCriterion criterion : {UtilityCriterion::kDeterminant, UtilityCriterion::kTrace}) {
    auto horizon = HorizonUtility::Create(fixture->problem, 4.0, criterion);
    ASSERT_TRUE(horizon.ok()) << horizon.status().ToString();
    EXPECT_EQ(horizon->edge().num_poses(), 8);  // 4 m at the fixture's 0.5 m step
    EXPECT_TRUE(horizon->edge().links.empty());
    for (unsigned seed : {1u, 2u, 3u}) {
      const Matrix6d terminal = testing::RandomInformation(seed, 6, 1e-4, 1e-2);
      auto mean = horizon->MeanUncertainty(terminal);
      ASSERT_TRUE(mean.ok()) << mean.status().ToString();
      const double reference =
          DenseMeanUncertainty(*horizon, fixture->problem, terminal, criterion);
      EXPECT_NEAR(*mean, reference, 1e-9 * reference) << ToString(criterion) << " seed " << seed;
    }
  }
}

// Over new ground only drift remains, so from the current keyframe's covariance U grows: the
// mean over the horizon is above U at its start, and a longer horizon carries more.
TEST(HorizonUtilityTest, UncertaintyGrowsOverNewGround) {
  auto fixture = MakeSurveyFixture();
  auto recovery = CovarianceRecovery::Create(fixture->problem.snapshot);
  ASSERT_TRUE(recovery.ok());
  auto current = recovery->Marginal(fixture->problem.current_node);
  ASSERT_TRUE(current.ok());
  const Matrix6d terminal = *current;
  const double start = Utility(terminal, UtilityCriterion::kDeterminant);
  double previous = start;
  for (double length : {2.0, 5.0, 10.0}) {
    auto horizon = HorizonUtility::Create(fixture->problem, length, UtilityCriterion::kDeterminant);
    ASSERT_TRUE(horizon.ok());
    auto mean = horizon->MeanUncertainty(terminal);
    ASSERT_TRUE(mean.ok());
    EXPECT_GT(*mean, previous) << length << " m";
    previous = *mean;
  }
}

TEST(HorizonUtilityTest, RefusesALengthThatIsNotPositive) {
  auto fixture = MakeSurveyFixture();
  for (double length : {0.0, -1.0, std::nan(""), double{INFINITY}}) {
    auto horizon = HorizonUtility::Create(fixture->problem, length, UtilityCriterion::kDeterminant);
    ASSERT_FALSE(horizon.ok());
    EXPECT_EQ(horizon.status().code(), StatusCode::kInvalidArgument);
    EXPECT_NE(horizon.status().message().find("horizon length"), std::string::npos);
  }
}

}  // namespace
}  // namespace oasis
