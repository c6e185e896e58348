// LinkProposer: candidates within the footprint, and none younger than min_link_age.
#include "oasis/planning/link_proposal.h"

#include <gtest/gtest.h>

#include "testing/survey_fixture.h"

namespace oasis {
namespace {

// The targets proposed for `pose` (all of them: no count or probability limit).
std::vector<int> ProposedTargets(const PlanningProblem& problem, const Pose3& pose) {
  auto covariance = CovarianceRecovery::Create(problem.snapshot);
  EXPECT_TRUE(covariance.ok());
  auto proposer = LinkProposer::Create(&problem, &*covariance, 1000, 0.0);
  EXPECT_TRUE(proposer.ok());
  auto links = proposer->Propose(pose);
  EXPECT_TRUE(links.ok());
  std::vector<int> targets;
  for (const ProposedLink& link : *links) targets.push_back(link.target_index);
  return targets;
}

TEST(LinkProposerTest, SkipsKeyframesYoungerThanTheMinimumAge) {
  auto fixture = testing::MakeSurveyFixture();  // keyframe i taken at time i; current: the last
  PlanningProblem problem = fixture->problem;
  const InformationSnapshot& snapshot = *problem.snapshot;
  const double now = snapshot.metadata(*snapshot.IndexOf(problem.current_node)).time;
  // A virtual pose over the last trackline's salient start, near keyframes of every age.
  const Pose3 pose(fixture->keyframes[28].translation + Eigen::Vector3d(0.2, -1.0, 0.0),
                   fixture->keyframes[28].rotation);
  const double min_age = 10.0;
  bool some_young = false;
  for (int target : ProposedTargets(problem, pose)) some_young |= snapshot.metadata(target).time > now - min_age;
  ASSERT_TRUE(some_young) << "the check below would prove nothing";

  problem.min_link_age = min_age;
  const std::vector<int> targets = ProposedTargets(problem, pose);
  EXPECT_FALSE(targets.empty());
  for (int target : targets) EXPECT_LE(snapshot.metadata(target).time, now - min_age) << "target " << target;
}

TEST(LinkProposerTest, NegativeMinimumAgeIsRefused) {
  auto fixture = testing::MakeSurveyFixture();
  PlanningProblem problem = fixture->problem;
  problem.min_link_age = -1.0;
  const Status status = problem.Validate();
  EXPECT_NE(status.message().find("min_link_age"), std::string::npos) << status.message();
}

}  // namespace
}  // namespace oasis
