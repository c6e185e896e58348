// FactorInformation: the blocks w JᵀJ and the root √w J they are made of, for one- and two-pose
// factors and any weight, against each other (the root is the planner's V, edge_information.cc).
#include "oasis/factors/factor_information.h"

#include <gtest/gtest.h>

#include "oasis/factors/depth_factor.h"
#include "oasis/factors/relative_pose_factor.h"
#include "testing/numeric_jacobian.h"

namespace oasis {
namespace {

using testing::RandomPose;

// blocks[k][l] against root_kᵀ root_l, and the root zero outside its rows and poses.
void ExpectRootMakesTheBlocks(const FactorInformation& information, int rows, int num_poses) {
  ASSERT_EQ(information.rows, rows);
  ASSERT_EQ(information.num_poses, num_poses);
  const auto& root = information.root;
  for (int k = 0; k < num_poses; ++k) {
    for (int l = 0; l < num_poses; ++l) {
      const Matrix6d from_root =
          root.block(0, 6 * k, rows, 6).transpose() * root.block(0, 6 * l, rows, 6);
      EXPECT_LT((from_root - information.blocks[k][l]).cwiseAbs().maxCoeff(),
                1e-12 * (1.0 + information.blocks[k][l].cwiseAbs().maxCoeff()))
          << "blocks[" << k << "][" << l << "]";
    }
  }
  EXPECT_TRUE(root.bottomRows(root.rows() - rows).isZero(0.0));
  EXPECT_TRUE(root.rightCols(12 - 6 * num_poses).isZero(0.0));
}

TEST(FactorInformationTest, TheRootOfAOnePoseFactorMakesItsBlockAndIsZeroElsewhere) {
  const auto depth = DepthFactor::Create(-4.5, 100.0);
  ASSERT_TRUE(depth.ok());
  const Pose3 pose = RandomPose(3);
  const Pose3* poses[1] = {&pose};
  for (double weight : {1.0, 0.25}) {
    FactorInformation information;
    ASSERT_TRUE(ComputeFactorInformation(*depth, poses, weight, &information));
    ExpectRootMakesTheBlocks(information, 1, 1);
  }
}

TEST(FactorInformationTest, TheRootOfATwoPoseFactorMakesEveryBlock) {
  Matrix6d information_matrix = Matrix6d::Identity() * 50.0;
  information_matrix(0, 3) = information_matrix(3, 0) = 4.0;
  const auto relative = RelativePoseFactor::Create(RandomPose(4, 0.5), information_matrix);
  ASSERT_TRUE(relative.ok());
  const Pose3 a = RandomPose(5), b = RandomPose(6);
  const Pose3* poses[2] = {&a, &b};
  for (double weight : {1.0, 0.3}) {
    FactorInformation information;
    ASSERT_TRUE(ComputeFactorInformation(*relative, poses, weight, &information));
    ExpectRootMakesTheBlocks(information, 6, 2);
  }
}

TEST(FactorInformationTest, AZeroWeightGivesAZeroRoot) {
  const auto depth = DepthFactor::Create(-4.5, 100.0);
  ASSERT_TRUE(depth.ok());
  const Pose3 pose = RandomPose(7);
  const Pose3* poses[1] = {&pose};
  FactorInformation information;
  ASSERT_TRUE(ComputeFactorInformation(*depth, poses, 0.0, &information));
  EXPECT_TRUE(information.root.isZero(0.0));
  EXPECT_TRUE(information.blocks[0][0].isZero(0.0));
}

}  // namespace
}  // namespace oasis
