#include "oasis/core/covariance_recovery.h"

#include <Eigen/SparseCholesky>
#include <ceres/ceres.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "oasis/core/g2o_io.h"
#include "oasis/core/g2o_pose_graph.h"
#include "oasis/core/snapshot_builder.h"
#include "oasis/core/pose3_manifold.h"
#include "oasis/core/pose_factor_cost_function.h"
#include "oasis/factors/relative_pose_factor.h"
#include "testing/numeric_jacobian.h"
#include "testing/shared_data.h"

namespace oasis {
namespace {

using testing::RandomInformation;
using testing::RandomPose;
using Edges = std::vector<std::pair<int, int>>;

// Node ids differ from block indices so that a mix-up shows.
NodeId Id(int i) { return 100 + 7 * i; }

bool Contains(const Status& status, const std::string& text) {
  return status.message().find(text) != std::string::npos;
}

double RelativeError(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected) {
  return (actual - expected).norm() / expected.norm();
}

// n nodes; each edge (a, b) adds the information of a residual J_a δ_a + J_b δ_b with random
// well-conditioned J_a, J_b; `prior` adds a random information block on node 0.
SnapshotBuilder RandomGraph(int n, const Edges& edges, bool prior, unsigned seed = 0) {
  SnapshotBuilder builder;
  for (int i = 0; i < n; ++i) EXPECT_TRUE(builder.AddNode(Id(i), RandomPose(seed + i)).ok());
  for (size_t e = 0; e < edges.size(); ++e) {
    const auto [a, b] = edges[e];
    const Matrix6d J_a = RandomInformation(seed + 2 * e, 6, 1.0, 10.0);
    const Matrix6d J_b = -RandomInformation(seed + 2 * e + 1, 6, 1.0, 10.0);
    EXPECT_TRUE(builder.AddInformationBlock(Id(a), Id(a), J_a.transpose() * J_a).ok());
    EXPECT_TRUE(builder.AddInformationBlock(Id(a), Id(b), J_a.transpose() * J_b).ok());
    EXPECT_TRUE(builder.AddInformationBlock(Id(b), Id(b), J_b.transpose() * J_b).ok());
  }
  if (prior) {
    EXPECT_TRUE(builder.AddInformationBlock(Id(0), Id(0), RandomInformation(seed + 999, 6)).ok());
    builder.set_has_gauge(true);
  }
  return builder;
}

// A chain of 8 nodes with four loop closures.
Edges ChainWithLoops() {
  Edges edges;
  for (int i = 0; i + 1 < 8; ++i) edges.emplace_back(i, i + 1);
  for (auto loop : Edges{{0, 4}, {7, 2}, {3, 6}, {1, 5}}) edges.push_back(loop);
  return edges;
}

// n nodes in a chain plus `extra` random edges per node: enough fill for a supernodal factor.
Edges DenseGraph(int n, int extra, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> node(0, n - 1);
  Edges edges;
  for (int i = 0; i + 1 < n; ++i) edges.emplace_back(i, i + 1);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < extra; ++k) {
      const int j = node(rng);
      if (j != i) edges.emplace_back(i, j);
    }
  }
  return edges;
}

std::shared_ptr<const InformationSnapshot> BuildOrDie(const SnapshotBuilder& builder) {
  auto snapshot = builder.Build();
  EXPECT_TRUE(snapshot.ok()) << snapshot.status().ToString();
  return snapshot.ok() ? *snapshot : nullptr;
}

// The dense covariance: Λ⁻¹ without the fixed nodes' rows and columns, zero there.
Eigen::MatrixXd DenseCovariance(const InformationSnapshot& snapshot) {
  std::vector<int> kept;
  for (int i = 0; i < snapshot.num_nodes(); ++i) {
    if (snapshot.is_fixed(i)) continue;
    for (int c = 0; c < 6; ++c) kept.push_back(6 * i + c);
  }
  const Eigen::MatrixXd lambda = Eigen::MatrixXd(snapshot.information())(kept, kept);
  const Eigen::MatrixXd inverse =
      lambda.ldlt().solve(Eigen::MatrixXd::Identity(lambda.rows(), lambda.cols()));
  Eigen::MatrixXd covariance = Eigen::MatrixXd::Zero(snapshot.dimension(), snapshot.dimension());
  covariance(kept, kept) = inverse;
  return covariance;
}

// Checks Marginal, BlockColumn and JointMarginal of every node against the dense covariance.
void ExpectMatchesDense(const InformationSnapshot& snapshot, const CovarianceRecovery& recovery,
                        double tolerance) {
  const Eigen::MatrixXd expected = DenseCovariance(snapshot);
  for (int i = 0; i < snapshot.num_nodes(); ++i) {
    const NodeId id = snapshot.node_id(i);
    auto marginal = recovery.Marginal(id);
    ASSERT_TRUE(marginal.ok()) << marginal.status().ToString();
    auto column = recovery.BlockColumn(id);
    ASSERT_TRUE(column.ok()) << column.status().ToString();
    ASSERT_EQ(column->rows(), snapshot.dimension());
    ASSERT_EQ(column->cols(), 6);
    if (snapshot.is_fixed(i)) {
      EXPECT_EQ(*marginal, Matrix6d::Zero()) << "node " << id;
      EXPECT_TRUE(column->isZero(0.0)) << "node " << id;
      continue;
    }
    EXPECT_LT(RelativeError(*marginal, expected.block<6, 6>(6 * i, 6 * i)), tolerance)
        << "node " << id;
    EXPECT_EQ(*marginal, marginal->transpose());
    EXPECT_LT(RelativeError(*column, expected.middleCols<6>(6 * i)), tolerance) << "node " << id;
  }

  // Out of order, with a repeat.
  const std::vector<int> order = {5, 2, snapshot.num_nodes() - 1, 2, 0};
  std::vector<NodeId> ordered_ids;
  std::vector<int> ordered_rows;
  for (int i : order) {
    ordered_ids.push_back(snapshot.node_id(i));
    for (int c = 0; c < 6; ++c) ordered_rows.push_back(6 * i + c);
  }
  const std::vector<NodeId> first_ids(ordered_ids.begin(), ordered_ids.begin() + 2);
  const std::vector<int> first_rows(ordered_rows.begin(), ordered_rows.begin() + 12);
  auto cross = recovery.CrossCovariance(ordered_ids, first_ids);
  ASSERT_TRUE(cross.ok()) << cross.status().ToString();
  const Eigen::MatrixXd expected_cross = expected(ordered_rows, first_rows);
  EXPECT_LT(RelativeError(*cross, expected_cross), tolerance);
  std::vector<NodeId> ids;
  std::vector<int> rows;
  for (int i : order) {
    ids.push_back(snapshot.node_id(i));
    for (int c = 0; c < 6; ++c) rows.push_back(6 * i + c);
  }
  auto joint = recovery.JointMarginal(ids);
  ASSERT_TRUE(joint.ok()) << joint.status().ToString();
  const Eigen::MatrixXd expected_joint = expected(rows, rows);
  ASSERT_EQ(joint->rows(), 30);
  EXPECT_LT(RelativeError(*joint, expected_joint), tolerance);
  for (size_t k = 0; k < order.size(); ++k) {
    if (snapshot.is_fixed(order[k])) {
      EXPECT_TRUE(joint->middleRows<6>(6 * k).isZero(0.0));
      EXPECT_TRUE(joint->middleCols<6>(6 * k).isZero(0.0));
    }
  }
}

TEST(CovarianceRecoveryTest, MatchesDenseInverseWithPrior) {
  auto snapshot = BuildOrDie(RandomGraph(8, ChainWithLoops(), /*prior=*/true));
  auto recovery = CovarianceRecovery::Create(snapshot);
  ASSERT_TRUE(recovery.ok()) << recovery.status().ToString();
  ExpectMatchesDense(*snapshot, *recovery, 1e-9);
  EXPECT_GT(recovery->ReciprocalConditionEstimate(), 1e-8);
  EXPECT_LE(recovery->ReciprocalConditionEstimate(), 1.0);
}

TEST(CovarianceRecoveryTest, MatchesDenseInverseOnALargerGraph) {
  auto snapshot = BuildOrDie(RandomGraph(80, DenseGraph(80, 4, 3), /*prior=*/true, 11));
  auto recovery = CovarianceRecovery::Create(snapshot);
  ASSERT_TRUE(recovery.ok()) << recovery.status().ToString();
  ExpectMatchesDense(*snapshot, *recovery, 1e-9);
}

// Y_aᵀ Y_b of two nodes' sparse forward substitutions is their block of the dense inverse, on a
// supernodal factor and a simplicial one.
TEST(CovarianceRecoveryTest, ForwardSubstitutionsPairIntoTheDenseInverse) {
  for (const auto& [n, edges] : {std::pair<int, Edges>{8, ChainWithLoops()},
                                 std::pair<int, Edges>{80, DenseGraph(80, 4, 3)}}) {
    auto snapshot = BuildOrDie(RandomGraph(n, edges, /*prior=*/true, 5));
    auto recovery = CovarianceRecovery::Create(snapshot);
    ASSERT_TRUE(recovery.ok()) << recovery.status().ToString();
    const Eigen::MatrixXd expected = DenseCovariance(*snapshot);
    std::vector<CovarianceRecovery::ForwardColumns> forward;
    for (int i = 0; i < n; ++i) {
      auto columns = recovery->ForwardSubstitution(snapshot->node_id(i));
      ASSERT_TRUE(columns.ok()) << columns.status().ToString();
      EXPECT_TRUE(std::is_sorted(columns->rows.begin(), columns->rows.end()));
      EXPECT_EQ(std::adjacent_find(columns->rows.begin(), columns->rows.end()), columns->rows.end());
      ASSERT_EQ(columns->values.rows(), static_cast<Eigen::Index>(columns->rows.size()));
      forward.push_back(*std::move(columns));
    }
    for (int a = 0; a < n; a += 3) {
      for (int b = 0; b < n; b += 5) {
        const Matrix6d block = CovarianceRecovery::Covariance(forward[a], forward[b]);
        EXPECT_LT(RelativeError(block, expected.block<6, 6>(6 * a, 6 * b)), 1e-9)
            << "nodes " << a << ", " << b << " of " << n;
      }
    }
    EXPECT_EQ(CovarianceRecovery::Covariance(forward[1], forward[1]),
              CovarianceRecovery::Covariance(forward[1], forward[1]).transpose());
  }
  auto unknown = CovarianceRecovery::Create(BuildOrDie(RandomGraph(8, ChainWithLoops(), true)));
  ASSERT_TRUE(unknown.ok());
  EXPECT_EQ(unknown->ForwardSubstitution(NodeId{5}).status().code(), StatusCode::kNotFound);
}

// A survey-like mesh: `side` tracklines of `side` keyframes, each linked to the next along its
// trackline and to its neighbour on the next trackline (unit information), with a unit prior on
// the first.
SnapshotBuilder SurveyMesh(int side) {
  auto at = [side](int line, int along) { return Id(side * line + along); };
  SnapshotBuilder builder;
  for (int i = 0; i < side * side; ++i) EXPECT_TRUE(builder.AddNode(Id(i), RandomPose(i)).ok());
  const Matrix6d identity = Matrix6d::Identity();
  auto link = [&](NodeId a, NodeId b) {  // measures δ_b − δ_a with unit information
    EXPECT_TRUE(builder.AddInformationBlock(a, a, identity).ok());
    EXPECT_TRUE(builder.AddInformationBlock(a, b, -identity).ok());
    EXPECT_TRUE(builder.AddInformationBlock(b, b, identity).ok());
  };
  for (int line = 0; line < side; ++line) {
    for (int along = 0; along < side; ++along) {
      if (along + 1 < side) link(at(line, along), at(line, along + 1));
      if (line + 1 < side) link(at(line, along), at(line + 1, along));
    }
  }
  EXPECT_TRUE(builder.AddInformationBlock(Id(0), Id(0), identity).ok());
  builder.set_has_gauge(true);
  return builder;
}

// The point of the sparse solve: on the survey mesh a node's forward substitution lives on its
// elimination-tree path, a small part of the factor's rows for most nodes (a dense solve touches
// them all).
TEST(CovarianceRecoveryTest, ForwardSubstitutionTouchesOnlyItsPath) {
  constexpr int kSide = 30;
  auto snapshot = BuildOrDie(SurveyMesh(kSide));
  auto recovery = CovarianceRecovery::Create(snapshot);
  ASSERT_TRUE(recovery.ok()) << recovery.status().ToString();
  std::vector<size_t> rows;
  for (int i = 0; i < kSide * kSide; ++i) {
    auto columns = recovery->ForwardSubstitution(Id(i));
    ASSERT_TRUE(columns.ok());
    rows.push_back(columns->rows.size());
  }
  std::nth_element(rows.begin(), rows.begin() + rows.size() / 2, rows.end());
  EXPECT_LT(rows[rows.size() / 2], static_cast<size_t>(snapshot->dimension()) / 4)
      << "median rows of " << snapshot->dimension();
}

// nnz(L) under AMD on the scalar Λ_r (Eigen's port, an independent ordering): the fill the
// node-block ordering must match. Λ_r + I has Λ_r's pattern and is positive definite.
std::int64_t ScalarAmdFactorNonZeros(const InformationSnapshot& snapshot) {
  std::vector<int> reduced_offset(snapshot.num_nodes(), -1);
  int dimension = 0;
  for (int i = 0; i < snapshot.num_nodes(); ++i) {
    if (!snapshot.is_fixed(i)) {
      reduced_offset[i] = dimension;
      dimension += kPoseTangentSize;
    }
  }
  auto reduced = [&](int row) {
    const int offset = reduced_offset[row / kPoseTangentSize];
    return offset < 0 ? -1 : offset + row % kPoseTangentSize;
  };
  std::vector<Eigen::Triplet<double>> entries;
  const Eigen::SparseMatrix<double>& lambda = snapshot.information();
  for (int col = 0; col < lambda.outerSize(); ++col) {
    for (Eigen::SparseMatrix<double>::InnerIterator it(lambda, col); it; ++it) {
      if (reduced(it.row()) >= 0 && reduced(col) >= 0) {
        entries.emplace_back(reduced(it.row()), reduced(col), it.value() + (it.row() == col));
      }
    }
  }
  Eigen::SparseMatrix<double> lambda_r(dimension, dimension);
  lambda_r.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLLT<Eigen::SparseMatrix<double>, Eigen::Lower, Eigen::AMDOrdering<int>> llt(
      lambda_r);
  EXPECT_EQ(llt.info(), Eigen::Success);
  return llt.matrixL().nestedExpression().nonZeros();
}

// Ordering the graph of 6 × 6 blocks instead of the scalar matrix costs no fill: on a survey
// mesh and on public pose graphs nnz(L) is within 5 % of scalar AMD's.
TEST(CovarianceRecoveryTest, NodeBlockOrderingFillsLikeScalarAmd) {
  std::vector<std::shared_ptr<const InformationSnapshot>> snapshots = {
      BuildOrDie(SurveyMesh(30))};
  for (const char* dataset : {"posegraphs/sphere2500.g2o", "posegraphs/parking-garage.g2o"}) {
    const std::string path = testing::SharedDataFile(dataset);
    if (path.empty()) {
      std::printf("[ skipped  ] %s: shared data not found\n", dataset);
      continue;
    }
    auto g2o = ReadG2oFile(path);
    ASSERT_TRUE(g2o.ok()) << g2o.status().ToString();
    auto graph = PoseGraphFromG2o(*g2o);
    ASSERT_TRUE(graph.ok()) << graph.status().ToString();
    auto snapshot = graph->TakeSnapshot();
    ASSERT_TRUE(snapshot.ok()) << snapshot.status().ToString();
    snapshots.push_back(*snapshot);
  }
  for (const auto& snapshot : snapshots) {
    auto recovery = CovarianceRecovery::Create(snapshot);
    ASSERT_TRUE(recovery.ok()) << recovery.status().ToString();
    const std::int64_t scalar = ScalarAmdFactorNonZeros(*snapshot);
    EXPECT_LE(recovery->FactorNonZeros(), 1.05 * scalar)
        << snapshot->num_nodes() << " nodes: block " << recovery->FactorNonZeros()
        << ", scalar " << scalar;
    std::printf("%d nodes: nnz(L) %lld with node blocks, %lld with scalar AMD\n",
                snapshot->num_nodes(), static_cast<long long>(recovery->FactorNonZeros()),
                static_cast<long long>(scalar));
  }
}

TEST(CovarianceRecoveryTest, FixedNodesHaveZeroCovariance) {
  SnapshotBuilder builder = RandomGraph(8, ChainWithLoops(), /*prior=*/false);
  ASSERT_TRUE(builder.MarkFixed(Id(3)).ok());
  auto snapshot = BuildOrDie(builder);
  ASSERT_TRUE(snapshot->has_gauge());
  auto recovery = CovarianceRecovery::Create(snapshot);
  ASSERT_TRUE(recovery.ok()) << recovery.status().ToString();
  ExpectMatchesDense(*snapshot, *recovery, 1e-9);
  auto fixed_forward = recovery->ForwardSubstitution(Id(3));
  ASSERT_TRUE(fixed_forward.ok());
  EXPECT_TRUE(fixed_forward->rows.empty());
  EXPECT_EQ(fixed_forward->values.rows(), 0);

  // Two fixed nodes, one of them first, and a prior as well.
  SnapshotBuilder two = RandomGraph(8, ChainWithLoops(), /*prior=*/true);
  ASSERT_TRUE(two.MarkFixed(Id(0)).ok());
  ASSERT_TRUE(two.MarkFixed(Id(5)).ok());
  auto two_snapshot = BuildOrDie(two);
  auto two_recovery = CovarianceRecovery::Create(two_snapshot);
  ASSERT_TRUE(two_recovery.ok()) << two_recovery.status().ToString();
  ExpectMatchesDense(*two_snapshot, *two_recovery, 1e-9);
}

TEST(CovarianceRecoveryTest, SetInformationMatchesBlocks) {
  auto by_blocks = BuildOrDie(RandomGraph(8, ChainWithLoops(), /*prior=*/true));
  SnapshotBuilder whole;
  for (int i = 0; i < 8; ++i) ASSERT_TRUE(whole.AddNode(Id(i), by_blocks->mean(i)).ok());
  // Λ = RᵀR from a square-root factor, as another SLAM system would give it.
  const Eigen::MatrixXd R = Eigen::MatrixXd(by_blocks->information()).llt().matrixU();
  const Eigen::SparseMatrix<double> R_sparse = R.sparseView();
  ASSERT_TRUE(whole.SetInformation(R_sparse.transpose() * R_sparse).ok());
  whole.set_has_gauge(true);
  auto from_whole = BuildOrDie(whole);

  auto expected = CovarianceRecovery::Create(by_blocks);
  auto actual = CovarianceRecovery::Create(from_whole);
  ASSERT_TRUE(expected.ok() && actual.ok());
  for (int i = 0; i < 8; ++i) {
    EXPECT_LT(RelativeError(*actual->Marginal(Id(i)), *expected->Marginal(Id(i))), 1e-9);
    EXPECT_LT(RelativeError(*actual->BlockColumn(Id(i)), *expected->BlockColumn(Id(i))), 1e-9);
  }
}

TEST(CovarianceRecoveryTest, NoGaugeIsFailedPrecondition) {
  auto snapshot = BuildOrDie(RandomGraph(8, ChainWithLoops(), /*prior=*/false));
  auto recovery = CovarianceRecovery::Create(snapshot);
  ASSERT_FALSE(recovery.ok());
  EXPECT_EQ(recovery.status().code(), StatusCode::kFailedPrecondition);
  EXPECT_TRUE(Contains(recovery.status(), "no prior and no fixed node"))
      << recovery.status().ToString();
}

TEST(CovarianceRecoveryTest, NullSnapshotIsInvalidArgument) {
  auto recovery = CovarianceRecovery::Create(nullptr);
  ASSERT_FALSE(recovery.ok());
  EXPECT_EQ(recovery.status().code(), StatusCode::kInvalidArgument);
}

// Node 3 has no constraint (a zero block): Λ has six zero pivots.
TEST(CovarianceRecoveryTest, UnconstrainedNodeIsNumericalFailure) {
  for (const bool large : {false, true}) {
    const int n = large ? 80 : 8;
    Edges edges;
    for (const auto& edge : large ? DenseGraph(n, 4, 5) : ChainWithLoops()) {
      if (edge.first != 3 && edge.second != 3) edges.push_back(edge);
    }
    edges.emplace_back(2, 4);
    SnapshotBuilder builder = RandomGraph(n, edges, /*prior=*/true);
    ASSERT_TRUE(builder.AddInformationBlock(Id(3), Id(3), Matrix6d::Zero()).ok());
    auto recovery = CovarianceRecovery::Create(BuildOrDie(builder));
    ASSERT_FALSE(recovery.ok());
    EXPECT_EQ(recovery.status().code(), StatusCode::kNumericalFailure);
    EXPECT_TRUE(Contains(recovery.status(), "not positive definite at column 1"))
        << recovery.status().ToString();  // a column in [18, 24)
    EXPECT_TRUE(Contains(recovery.status(), "(node " + std::to_string(Id(3)) + ")"))
        << recovery.status().ToString();
  }
}

// An indefinite Λ has no zero pivot but a negative one; an LDLᵀ factorization would accept it.
TEST(CovarianceRecoveryTest, IndefiniteInformationIsNumericalFailure) {
  auto reference = BuildOrDie(RandomGraph(8, ChainWithLoops(), /*prior=*/true));
  Eigen::MatrixXd lambda = Eigen::MatrixXd(reference->information());
  lambda(33, 33) = -lambda(33, 33);
  SnapshotBuilder builder;
  for (int i = 0; i < 8; ++i) ASSERT_TRUE(builder.AddNode(Id(i), Pose3()).ok());
  ASSERT_TRUE(builder.SetInformation(lambda.sparseView()).ok());
  builder.set_has_gauge(true);
  auto recovery = CovarianceRecovery::Create(BuildOrDie(builder));
  ASSERT_FALSE(recovery.ok());
  EXPECT_EQ(recovery.status().code(), StatusCode::kNumericalFailure);
  EXPECT_TRUE(Contains(recovery.status(), "not positive definite")) << recovery.status().ToString();
}

TEST(CovarianceRecoveryTest, UnknownNodeIsNotFound) {
  auto recovery =
      CovarianceRecovery::Create(BuildOrDie(RandomGraph(8, ChainWithLoops(), /*prior=*/true)));
  ASSERT_TRUE(recovery.ok());
  const std::vector<Status> statuses = {recovery->Marginal(999).status(),
                                        recovery->BlockColumn(999).status(),
                                        recovery->JointMarginal({Id(1), 999}).status()};
  for (const Status& status : statuses) {
    EXPECT_EQ(status.code(), StatusCode::kNotFound);
    EXPECT_TRUE(Contains(status, "node 999")) << status.ToString();
  }
  auto empty = recovery->JointMarginal({});
  ASSERT_TRUE(empty.ok());
  EXPECT_EQ(empty->size(), 0);
}

TEST(CovarianceRecoveryTest, AllNodesFixedGivesZeros) {
  SnapshotBuilder builder = RandomGraph(3, {{0, 1}, {1, 2}}, /*prior=*/false);
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(builder.MarkFixed(Id(i)).ok());
  auto recovery = CovarianceRecovery::Create(BuildOrDie(builder));
  ASSERT_TRUE(recovery.ok()) << recovery.status().ToString();
  EXPECT_EQ(*recovery->Marginal(Id(1)), Matrix6d::Zero());
  EXPECT_TRUE(recovery->BlockColumn(Id(2))->isZero(0.0));
  EXPECT_TRUE(recovery->JointMarginal({Id(0), Id(2)})->isZero(0.0));
}

TEST(CovarianceRecoveryTest, MovedRecoveryStillWorks) {
  auto snapshot = BuildOrDie(RandomGraph(8, ChainWithLoops(), /*prior=*/true));
  auto created = CovarianceRecovery::Create(snapshot);
  ASSERT_TRUE(created.ok());
  const Matrix6d before = *created->Marginal(Id(6));
  CovarianceRecovery moved = std::move(created).value();
  CovarianceRecovery assigned = std::move(moved);
  EXPECT_EQ(*assigned.Marginal(Id(6)), before);
  EXPECT_EQ(assigned.snapshot(), snapshot);
}

// A 3-D pose graph solved by Ceres with one constant node: Σ from Λ = Σ JᵀJ at the solution,
// with that node fixed, equals ceres::Covariance in the manifold's tangent space.
TEST(CovarianceRecoveryTest, MatchesCeresCovariance) {
  constexpr int kNumNodes = 6;
  constexpr int kFixed = 2;
  std::mt19937 rng(17);
  std::normal_distribution<double> noise(0.0, 0.05);
  const auto random_delta = [&] {
    Vector6d delta;
    for (int k = 0; k < 6; ++k) delta(k) = noise(rng);
    return delta;
  };

  std::vector<Pose3> truth;
  std::vector<std::array<double, kPoseAmbientSize>> parameters(kNumNodes);
  for (int i = 0; i < kNumNodes; ++i) {
    truth.push_back(RandomPose(40 + i, 3.0));
    truth[i].Plus(random_delta()).ToParameters(parameters[i].data());
  }
  const Edges edges = {{0, 1}, {1, 2}, {2, 3}, {3, 4}, {4, 5}, {0, 3}, {5, 1}, {2, 5}};

  ceres::Problem::Options problem_options;
  problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  Pose3Manifold manifold;
  for (auto& block : parameters) problem.AddParameterBlock(block.data(), 7, &manifold);
  problem.SetParameterBlockConstant(parameters[kFixed].data());
  std::vector<std::shared_ptr<const RelativePoseFactor>> factors;
  for (size_t e = 0; e < edges.size(); ++e) {
    const auto [a, b] = edges[e];
    // Noisy measurements, so residuals (and Jacobians) at the solution are not those at zero.
    const Pose3 measured = (truth[a].Inverse() * truth[b]).Plus(random_delta());
    auto factor = RelativePoseFactor::Create(measured, RandomInformation(60 + e, 6, 10.0, 1000.0));
    ASSERT_TRUE(factor.ok()) << factor.status().ToString();
    factors.push_back(std::make_shared<RelativePoseFactor>(*factor));
    problem.AddResidualBlock(new PoseFactorCostFunction(factors.back()), nullptr,
                             parameters[a].data(), parameters[b].data());
  }
  ceres::Solver::Options solver_options;
  solver_options.linear_solver_type = ceres::DENSE_QR;
  solver_options.function_tolerance = 1e-14;
  solver_options.gradient_tolerance = 1e-14;
  solver_options.parameter_tolerance = 1e-14;
  ceres::Solver::Summary summary;
  ceres::Solve(solver_options, &problem, &summary);
  ASSERT_TRUE(summary.IsSolutionUsable()) << summary.BriefReport();
  ASSERT_GT(summary.final_cost, 1e-3);  // the loops are inconsistent

  SnapshotBuilder builder;
  for (int i = 0; i < kNumNodes; ++i) {
    ASSERT_TRUE(builder.AddNode(Id(i), Pose3::FromParameters(parameters[i].data())).ok());
  }
  ASSERT_TRUE(builder.MarkFixed(Id(kFixed)).ok());
  for (size_t e = 0; e < edges.size(); ++e) {
    const auto [a, b] = edges[e];
    const std::array<Pose3, 2> poses = {Pose3::FromParameters(parameters[a].data()),
                                        Pose3::FromParameters(parameters[b].data())};
    const std::array<const Pose3*, 2> pose_pointers = {&poses[0], &poses[1]};
    std::array<Eigen::Matrix<double, 6, 6, Eigen::RowMajor>, 2> J;
    std::array<double*, 2> jacobians = {J[0].data(), J[1].data()};
    Vector6d residual;
    ASSERT_TRUE(factors[e]->Evaluate(pose_pointers.data(), residual.data(), jacobians.data()));
    ASSERT_TRUE(builder.AddInformationBlock(Id(a), Id(a), J[0].transpose() * J[0]).ok());
    ASSERT_TRUE(builder.AddInformationBlock(Id(a), Id(b), J[0].transpose() * J[1]).ok());
    ASSERT_TRUE(builder.AddInformationBlock(Id(b), Id(b), J[1].transpose() * J[1]).ok());
  }
  auto recovery = CovarianceRecovery::Create(BuildOrDie(builder));
  ASSERT_TRUE(recovery.ok()) << recovery.status().ToString();

  for (const auto algorithm : {ceres::DENSE_SVD, ceres::SPARSE_QR}) {
    ceres::Covariance::Options covariance_options;
    covariance_options.algorithm_type = algorithm;
    ceres::Covariance covariance(covariance_options);
    std::vector<std::pair<const double*, const double*>> blocks;
    for (int i = 0; i < kNumNodes; ++i) {
      if (i != kFixed) blocks.emplace_back(parameters[i].data(), parameters[i].data());
    }
    blocks.emplace_back(parameters[0].data(), parameters[4].data());
    ASSERT_TRUE(covariance.Compute(blocks, &problem))
        << ceres::CovarianceAlgorithmTypeToString(algorithm);

    for (int i = 0; i < kNumNodes; ++i) {
      if (i == kFixed) continue;
      Eigen::Matrix<double, 6, 6, Eigen::RowMajor> expected;
      ASSERT_TRUE(covariance.GetCovarianceBlockInTangentSpace(
          parameters[i].data(), parameters[i].data(), expected.data()));
      auto marginal = recovery->Marginal(Id(i));
      ASSERT_TRUE(marginal.ok());
      EXPECT_LT(RelativeError(*marginal, expected), 1e-8)
          << ceres::CovarianceAlgorithmTypeToString(algorithm) << " node " << i << "\noasis\n"
          << *marginal << "\nceres\n"
          << expected;
    }
    Eigen::Matrix<double, 6, 6, Eigen::RowMajor> cross;
    ASSERT_TRUE(covariance.GetCovarianceBlockInTangentSpace(parameters[0].data(),
                                                            parameters[4].data(), cross.data()));
    auto joint = recovery->JointMarginal({Id(0), Id(4)});
    ASSERT_TRUE(joint.ok());
    EXPECT_LT(RelativeError(joint->block<6, 6>(0, 6), cross), 1e-8)
        << ceres::CovarianceAlgorithmTypeToString(algorithm);
  }
}

}  // namespace
}  // namespace oasis
