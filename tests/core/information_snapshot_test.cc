#include "oasis/core/information_snapshot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "oasis/core/snapshot_builder.h"
#include "testing/numeric_jacobian.h"

namespace oasis {
namespace {

using testing::RandomInformation;
using testing::RandomPose;

bool Contains(const Status& status, const std::string& text) {
  return status.message().find(text) != std::string::npos;
}

// A builder with nodes 10, 20, 30 (block order 0, 1, 2).
SnapshotBuilder ThreeNodes() {
  SnapshotBuilder builder;
  for (int i = 0; i < 3; ++i) {
    NodeMetadata metadata;
    metadata.time = 1.5 * i;
    metadata.local_saliency = 0.25 * i;
    EXPECT_TRUE(builder.AddNode(10 * (i + 1), RandomPose(i), metadata).ok());
  }
  return builder;
}

// A random block with entries in [-1, 1], not symmetric.
Matrix6d RandomBlock(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  Matrix6d block;
  for (int k = 0; k < 36; ++k) block(k) = uniform(rng);
  return block;
}

Eigen::MatrixXd Dense(const InformationSnapshot& snapshot) {
  return Eigen::MatrixXd(snapshot.information());
}

TEST(InformationSnapshotTest, HoldsNodesInBlockOrder) {
  SnapshotBuilder builder = ThreeNodes();
  builder.set_revision(42);
  auto snapshot = builder.Build();
  ASSERT_TRUE(snapshot.ok()) << snapshot.status().ToString();
  const InformationSnapshot& s = **snapshot;
  EXPECT_EQ(s.revision(), 42u);
  EXPECT_EQ(s.num_nodes(), 3);
  EXPECT_EQ(s.dimension(), 18);
  EXPECT_EQ(s.node_ids(), (std::vector<NodeId>{10, 20, 30}));
  for (int i = 0; i < 3; ++i) {
    auto index = s.IndexOf(10 * (i + 1));
    ASSERT_TRUE(index.ok());
    EXPECT_EQ(*index, i);
    EXPECT_EQ(s.node_id(i), 10 * (i + 1));
    EXPECT_EQ(s.tangent_offset(i), 6 * i);
    const Pose3 expected = RandomPose(i);
    EXPECT_TRUE(s.mean(i).translation.isApprox(expected.translation));
    EXPECT_TRUE(s.mean(i).rotation.isApprox(expected.rotation));
    EXPECT_EQ(s.position(i), expected.translation);
    EXPECT_EQ(s.metadata(i).time, 1.5 * i);
    EXPECT_EQ(s.metadata(i).local_saliency, 0.25 * i);
    EXPECT_FALSE(s.is_fixed(i));
  }
  EXPECT_EQ(s.information().rows(), 18);
  EXPECT_EQ(s.information().nonZeros(), 0);
  EXPECT_TRUE(s.fixed_node_indices().empty());
  EXPECT_FALSE(s.has_gauge());
}

TEST(InformationSnapshotTest, DefaultMetadataIsUnknown) {
  SnapshotBuilder builder;
  ASSERT_TRUE(builder.AddNode(1, Pose3()).ok());
  auto snapshot = builder.Build();
  ASSERT_TRUE(snapshot.ok());
  EXPECT_TRUE(std::isnan((*snapshot)->metadata(0).time));
  EXPECT_TRUE(std::isnan((*snapshot)->metadata(0).local_saliency));
}

TEST(InformationSnapshotTest, IndexOfUnknownNodeNamesIt) {
  auto snapshot = ThreeNodes().Build();
  ASSERT_TRUE(snapshot.ok());
  auto index = (*snapshot)->IndexOf(77);
  ASSERT_FALSE(index.ok());
  EXPECT_EQ(index.status().code(), StatusCode::kNotFound);
  EXPECT_TRUE(Contains(index.status(), "node 77")) << index.status().ToString();
}

TEST(InformationSnapshotTest, BlocksAccumulateSymmetrically) {
  SnapshotBuilder builder = ThreeNodes();
  const Matrix6d a = RandomInformation(1, 6), b = RandomInformation(2, 6);
  const Matrix6d off = RandomBlock(0);
  ASSERT_TRUE(builder.AddInformationBlock(10, 10, a).ok());
  ASSERT_TRUE(builder.AddInformationBlock(10, 10, b).ok());
  ASSERT_TRUE(builder.AddInformationBlock(30, 10, off).ok());
  ASSERT_TRUE(builder.AddInformationBlock(30, 10, off).ok());
  auto snapshot = builder.Build();
  ASSERT_TRUE(snapshot.ok());
  const InformationSnapshot& s = **snapshot;
  EXPECT_LT((s.InformationBlock(0, 0) - (a + b)).norm(), 1e-12);
  EXPECT_EQ(s.InformationBlock(2, 0), 2.0 * off);
  EXPECT_EQ(s.InformationBlock(0, 2), 2.0 * off.transpose());
  EXPECT_EQ(s.InformationBlock(1, 1), Matrix6d::Zero());
  EXPECT_EQ(s.InformationBlock(1, 0), Matrix6d::Zero());
  const Eigen::MatrixXd dense = Dense(s);
  EXPECT_EQ(dense, dense.transpose());  // exactly symmetric, both triangles stored
  EXPECT_TRUE(s.information().isCompressed());
  EXPECT_EQ(Matrix6d(dense.block<6, 6>(12, 0)), 2.0 * off);
}

TEST(InformationSnapshotTest, DiagonalBlocksAreStoredSymmetrized) {
  SnapshotBuilder builder = ThreeNodes();
  Matrix6d a = RandomInformation(3, 6);
  a(0, 1) += 1e-12;  // round-off asymmetry, as from J_kᵀ J_k
  ASSERT_TRUE(builder.AddInformationBlock(20, 20, a).ok());
  auto snapshot = builder.Build();
  ASSERT_TRUE(snapshot.ok());
  const Matrix6d stored = (*snapshot)->InformationBlock(1, 1);
  EXPECT_EQ(stored, stored.transpose());
  EXPECT_LT((stored - a).norm(), 1e-12);
}

TEST(InformationSnapshotTest, FixedNodesAndGauge) {
  {
    SnapshotBuilder builder = ThreeNodes();
    builder.set_has_gauge(true);
    auto snapshot = builder.Build();
    ASSERT_TRUE(snapshot.ok());
    EXPECT_TRUE((*snapshot)->has_gauge());
    EXPECT_TRUE((*snapshot)->fixed_node_indices().empty());
  }
  SnapshotBuilder builder = ThreeNodes();
  ASSERT_TRUE(builder.MarkFixed(30).ok());
  ASSERT_TRUE(builder.MarkFixed(20).ok());
  ASSERT_TRUE(builder.MarkFixed(30).ok());  // idempotent
  auto snapshot = builder.Build();
  ASSERT_TRUE(snapshot.ok());
  EXPECT_TRUE((*snapshot)->has_gauge());
  EXPECT_EQ((*snapshot)->fixed_node_indices(), (std::vector<int>{1, 2}));
  EXPECT_FALSE((*snapshot)->is_fixed(0));
  EXPECT_TRUE((*snapshot)->is_fixed(1));

  const Status unknown = builder.MarkFixed(99);
  EXPECT_EQ(unknown.code(), StatusCode::kNotFound);
  EXPECT_TRUE(Contains(unknown, "node 99")) << unknown.ToString();
}

TEST(InformationSnapshotTest, BuildLeavesTheBuilderReusable) {
  SnapshotBuilder builder = ThreeNodes();
  ASSERT_TRUE(builder.AddInformationBlock(10, 10, Matrix6d::Identity()).ok());
  auto first = builder.Build();
  ASSERT_TRUE(builder.AddInformationBlock(10, 10, Matrix6d::Identity()).ok());
  auto second = builder.Build();
  ASSERT_TRUE(first.ok() && second.ok());
  EXPECT_EQ((*first)->InformationBlock(0, 0), Matrix6d::Identity());
  EXPECT_EQ((*second)->InformationBlock(0, 0), 2.0 * Matrix6d::Identity());
}

TEST(InformationSnapshotTest, SetInformationEqualsBlocksAndAddsToThem) {
  SnapshotBuilder by_blocks = ThreeNodes(), whole = ThreeNodes(), mixed = ThreeNodes();
  const Matrix6d a = RandomInformation(4, 6), b = RandomInformation(5, 6);
  const Matrix6d off = RandomBlock(6);
  ASSERT_TRUE(by_blocks.AddInformationBlock(10, 10, a).ok());
  ASSERT_TRUE(by_blocks.AddInformationBlock(20, 20, b).ok());
  ASSERT_TRUE(by_blocks.AddInformationBlock(10, 20, off).ok());
  auto reference = by_blocks.Build();
  ASSERT_TRUE(reference.ok());

  ASSERT_TRUE(whole.SetInformation((*reference)->information()).ok());
  auto from_whole = whole.Build();
  ASSERT_TRUE(from_whole.ok());
  EXPECT_EQ(Dense(**from_whole), Dense(**reference));

  Eigen::MatrixXd partial = Eigen::MatrixXd::Zero(18, 18);
  partial.block<6, 6>(0, 0) = a;
  partial.block<6, 6>(0, 6) = off;
  partial.block<6, 6>(6, 0) = off.transpose();
  ASSERT_TRUE(mixed.SetInformation(partial.sparseView()).ok());
  ASSERT_TRUE(mixed.AddInformationBlock(20, 20, b).ok());
  auto from_mixed = mixed.Build();
  ASSERT_TRUE(from_mixed.ok());
  EXPECT_LT((Dense(**from_mixed) - Dense(**reference)).norm(), 1e-12);
}

TEST(InformationSnapshotTest, SetInformationStoresTheSymmetricPart) {
  SnapshotBuilder builder = ThreeNodes();
  Eigen::MatrixXd lambda = RandomInformation(7, 18);
  lambda(3, 14) += 1e-13;
  ASSERT_TRUE(builder.SetInformation(lambda.sparseView()).ok());
  auto snapshot = builder.Build();
  ASSERT_TRUE(snapshot.ok());
  const Eigen::MatrixXd stored = Dense(**snapshot);
  EXPECT_EQ(stored, stored.transpose());
  EXPECT_LT((stored - lambda).norm(), 1e-12);
}

TEST(SnapshotBuilderTest, RejectsDuplicateNode) {
  SnapshotBuilder builder = ThreeNodes();
  const Status status = builder.AddNode(20, Pose3());
  EXPECT_EQ(status.code(), StatusCode::kAlreadyExists);
  EXPECT_TRUE(Contains(status, "node 20")) << status.ToString();
  EXPECT_EQ(builder.num_nodes(), 3);
}

TEST(SnapshotBuilderTest, RejectsInvalidMeanOrMetadata) {
  SnapshotBuilder builder;
  Pose3 pose;
  pose.rotation.coeffs() << 0.0, 0.0, 0.0, 1.1;
  Status status = builder.AddNode(5, pose);
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(Contains(status, "node 5")) << status.ToString();
  EXPECT_TRUE(Contains(status, "quaternion")) << status.ToString();

  pose = Pose3();
  pose.translation.y() = std::numeric_limits<double>::quiet_NaN();
  status = builder.AddNode(6, pose);
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(Contains(status, "node 6")) << status.ToString();

  NodeMetadata metadata;
  metadata.local_saliency = 1.5;
  status = builder.AddNode(7, Pose3(), metadata);
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(Contains(status, "saliency")) << status.ToString();

  metadata = NodeMetadata();
  metadata.time = std::numeric_limits<double>::infinity();
  status = builder.AddNode(8, Pose3(), metadata);
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(Contains(status, "time")) << status.ToString();
  EXPECT_EQ(builder.num_nodes(), 0);
}

TEST(SnapshotBuilderTest, StoresTheQuaternionNormalized) {
  SnapshotBuilder builder;
  Pose3 pose = RandomPose(9);
  pose.rotation.coeffs() *= 1.0 + 5e-7;
  ASSERT_TRUE(builder.AddNode(1, pose).ok());
  auto snapshot = builder.Build();
  ASSERT_TRUE(snapshot.ok());
  EXPECT_NEAR((*snapshot)->mean(0).rotation.norm(), 1.0, 1e-15);
}

TEST(SnapshotBuilderTest, RejectsBadInformationBlocks) {
  SnapshotBuilder builder = ThreeNodes();
  Status status = builder.AddInformationBlock(10, 44, Matrix6d::Identity());
  EXPECT_EQ(status.code(), StatusCode::kNotFound);
  EXPECT_TRUE(Contains(status, "node 44")) << status.ToString();

  Matrix6d bad = Matrix6d::Identity();
  bad(2, 3) = std::numeric_limits<double>::infinity();
  status = builder.AddInformationBlock(10, 20, bad);
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(Contains(status, "(10, 20)")) << status.ToString();

  Matrix6d asymmetric = Matrix6d::Identity();
  asymmetric(1, 4) = 0.5;
  status = builder.AddInformationBlock(30, 30, asymmetric);
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(Contains(status, "not symmetric")) << status.ToString();
  EXPECT_TRUE(Contains(status, "(30, 30)")) << status.ToString();

  auto snapshot = builder.Build();  // the rejected blocks were not added
  ASSERT_TRUE(snapshot.ok());
  EXPECT_EQ((*snapshot)->information().nonZeros(), 0);
}

TEST(SnapshotBuilderTest, RejectsBadWholeInformation) {
  SnapshotBuilder builder = ThreeNodes();
  Status status = builder.SetInformation(Eigen::SparseMatrix<double>(12, 12));
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(Contains(status, "expected 18 x 18")) << status.ToString();

  Eigen::MatrixXd lambda = RandomInformation(8, 18);
  lambda(13, 2) += 1e-3;
  status = builder.SetInformation(lambda.sparseView());
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(Contains(status, "not symmetric")) << status.ToString();
  EXPECT_TRUE(Contains(status, "nodes (10, 30)") || Contains(status, "nodes (30, 10)"))
      << status.ToString();

  lambda = RandomInformation(8, 18);
  lambda(7, 7) = std::numeric_limits<double>::quiet_NaN();
  status = builder.SetInformation(lambda.sparseView());
  EXPECT_EQ(status.code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(Contains(status, "(7, 7) of nodes (20, 20)")) << status.ToString();
}

TEST(SnapshotBuilderTest, BuildValidates) {
  auto empty = SnapshotBuilder().Build();
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.status().code(), StatusCode::kFailedPrecondition);

  SnapshotBuilder builder = ThreeNodes();
  ASSERT_TRUE(builder.SetInformation(Eigen::MatrixXd(RandomInformation(9, 18)).sparseView()).ok());
  ASSERT_TRUE(builder.AddNode(40, Pose3()).ok());
  auto stale = builder.Build();
  ASSERT_FALSE(stale.ok());
  EXPECT_EQ(stale.status().code(), StatusCode::kInvalidArgument);
  EXPECT_TRUE(Contains(stale.status(), "before SetInformation")) << stale.status().ToString();

  SnapshotBuilder overflow = ThreeNodes();
  const Matrix6d huge = 1e308 * Matrix6d::Identity();
  ASSERT_TRUE(overflow.AddInformationBlock(10, 10, huge).ok());
  ASSERT_TRUE(overflow.AddInformationBlock(10, 10, huge).ok());
  auto overflowed = overflow.Build();
  ASSERT_FALSE(overflowed.ok());
  EXPECT_TRUE(Contains(overflowed.status(), "infinity")) << overflowed.status().ToString();
}

}  // namespace
}  // namespace oasis
