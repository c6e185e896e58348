// Builds a three-pose graph with the installed oasis, optimizes it and prints the marginal
// covariance of the last pose: proof that the package's headers, libraries and dependencies work.
#include <cstdio>

#include "oasis/core/covariance_recovery.h"
#include "oasis/core/pose_graph.h"

int main() {
  oasis::PoseGraph graph;
  for (int i = 0; i < 3; ++i) {
    if (!graph.AddNode(i, oasis::Pose3()).ok()) return 1;
  }
  const oasis::Pose3 step(Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Quaterniond::Identity());
  if (!graph.AddPrior(0, oasis::Pose3(), oasis::Matrix6d::Identity() * 100.0).ok()) return 1;
  if (!graph.AddRelativePose(0, 1, step, oasis::Matrix6d::Identity()).ok()) return 1;
  if (!graph.AddRelativePose(1, 2, step, oasis::Matrix6d::Identity()).ok()) return 1;
  auto summary = graph.Optimize();
  if (!summary.ok() || !summary->usable) return 1;
  auto snapshot = graph.TakeSnapshot();
  if (!snapshot.ok()) return 1;
  auto recovery = oasis::CovarianceRecovery::Create(*snapshot);
  if (!recovery.ok()) return 1;
  auto marginal = recovery->Marginal(2);
  if (!marginal.ok()) return 1;
  std::printf("consumer: x of pose 2 = %.6f, var(x) = %.6f\n", graph.Estimate(2)->translation.x(),
              (*marginal)(0, 0));
  return 0;
}
