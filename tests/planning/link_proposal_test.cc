// LinkProposer: candidates within the footprint, none younger than min_link_age when the robot can
// get there, and the faint attempts counted apart.
#include "oasis/planning/link_proposal.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <utility>

#include "oasis/base/number_text.h"
#include "oasis/planning/saliency_calibration.h"
#include "testing/survey_fixture.h"

namespace oasis {
namespace {

// The targets proposed for `pose` (all of them: no count or probability limit).
std::vector<int> ProposedTargets(const PlanningProblem& problem, const Pose3& pose,
                                 double path_distance = LinkProposer::kStraightLine) {
  auto covariance = CovarianceRecovery::Create(problem.snapshot);
  EXPECT_TRUE(covariance.ok());
  auto proposer = LinkProposer::Create(&problem, &*covariance, 1000, 0.0);
  EXPECT_TRUE(proposer.ok());
  auto links = proposer->Propose(pose, nullptr, path_distance);
  EXPECT_TRUE(links.ok());
  std::vector<int> targets;
  for (const ProposedLink& link : *links) targets.push_back(link.target_index);
  return targets;
}

// Every link proposed for `pose`: no count or probability limit.
StatusOr<std::vector<ProposedLink>> ProposeAll(const PlanningProblem& problem, const Pose3& pose) {
  OASIS_ASSIGN_OR_RETURN(CovarianceRecovery covariance,
                         CovarianceRecovery::Create(problem.snapshot));
  OASIS_ASSIGN_OR_RETURN(LinkProposer proposer,
                         LinkProposer::Create(&problem, &covariance, 1000, 0.0));
  return proposer.Propose(pose);
}

std::vector<int> Sorted(std::vector<int> values) {
  std::sort(values.begin(), values.end());
  return values;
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

// A virtual pose over the last trackline's salient start, near keyframes of every age; keyframe i
// was taken at time i.
struct AgeCase {
  std::unique_ptr<testing::SurveyFixture> fixture = testing::MakeSurveyFixture();
  PlanningProblem problem = fixture->problem;
  Pose3 pose{fixture->keyframes[28].translation + Eigen::Vector3d(0.2, -1.0, 0.0),
             fixture->keyframes[28].rotation};
  int current = *problem.snapshot->IndexOf(problem.current_node);
  double now = problem.snapshot->metadata(current).time;
  double distance = (pose.translation - problem.snapshot->position(current)).norm();  // straight
  std::vector<int> all = Sorted(ProposedTargets(problem, pose));  // whatever their age

  // The targets of `all` at least problem.min_link_age old `seconds` from now.
  std::vector<int> OldEnoughAfter(double seconds) const {
    std::vector<int> old;
    for (int target : all) {
      if (problem.snapshot->metadata(target).time <= now + seconds - problem.min_link_age + 1e-9) {
        old.push_back(target);
      }
    }
    return old;
  }
};

// A keyframe too young now may be old enough when the robot gets to the virtual pose: at the
// earliest, after the straight line to it at the vehicle's speed.
TEST(LinkProposerTest, AgesAreTakenWhenTheRobotCanFirstGetThere) {
  AgeCase at;
  at.problem.min_link_age = 10.0;
  const std::vector<int> now_old = ProposedTargets(at.problem, at.pose);
  at.problem.vehicle_speed = at.distance / 6.0;  // there 6 s from now at the earliest
  const std::vector<int> then_old = Sorted(ProposedTargets(at.problem, at.pose));
  EXPECT_EQ(then_old, at.OldEnoughAfter(6.0));
  EXPECT_GT(then_old.size(), now_old.size()) << "the check proves nothing: no target ages in 6 s";
}

// On a path the caller knows, the robot gets there after the path's distance: a revisit that loops
// back finds keyframes old enough that the straight line would call too young. A distance below
// the straight line is no path: the straight line is taken.
TEST(LinkProposerTest, AgesAreTakenAfterThePathTravelledWhenItIsKnown) {
  AgeCase at;
  at.problem.min_link_age = 10.0;
  at.problem.vehicle_speed = at.distance / 2.0;  // the straight line takes 2 s
  const std::vector<int> straight = Sorted(ProposedTargets(at.problem, at.pose));
  const std::vector<int> looped = Sorted(ProposedTargets(at.problem, at.pose, 3.0 * at.distance));
  EXPECT_EQ(looped, at.OldEnoughAfter(6.0));  // 6 s of path
  EXPECT_GT(looped.size(), straight.size()) << "the check proves nothing: no target ages in 4 s";
  EXPECT_EQ(Sorted(ProposedTargets(at.problem, at.pose, 0.5 * at.distance)), straight);
}

// The links of at least min_probability are modelled, the best max_links by score; the slots left
// are faint attempts below it, the most salient targets first, of which only P_L is summed.
TEST(LinkProposerTest, FaintAttemptsFillTheSlotsLeftAndAreCountedNotModelled) {
  auto fixture = testing::MakeSurveyFixture();
  const PlanningProblem& problem = fixture->problem;
  const InformationSnapshot& snapshot = *problem.snapshot;
  auto covariance = CovarianceRecovery::Create(problem.snapshot);
  ASSERT_TRUE(covariance.ok());
  const int max_links = 3;
  auto all = LinkProposer::Create(&problem, &*covariance, 1000, 0.0);
  ASSERT_TRUE(all.ok());
  int poses_with_faint_attempts = 0;
  for (const Pose3& keyframe : fixture->keyframes) {
    const Pose3 pose(keyframe.translation + Eigen::Vector3d(0.1, -0.9, 0.0), keyframe.rotation);
    auto candidates = all->Propose(pose);  // every candidate, best score first
    ASSERT_TRUE(candidates.ok());
    if (candidates->size() < 2) continue;
    // A floor between the candidates' probabilities, so that some are faint and some are not.
    std::vector<double> probabilities;
    for (const ProposedLink& link : *candidates) probabilities.push_back(link.probability);
    std::sort(probabilities.begin(), probabilities.end());
    if (probabilities.front() == probabilities.back()) continue;
    const double floor = 0.5 * (probabilities.front() + probabilities.back());
    std::vector<int> expected_targets;
    std::vector<std::pair<double, double>> below;  // (saliency, P_L)
    for (const ProposedLink& link : *candidates) {
      if (link.probability >= floor) {
        if (static_cast<int>(expected_targets.size()) < max_links) expected_targets.push_back(link.target_index);
      } else {
        below.emplace_back(snapshot.metadata(link.target_index).local_saliency, link.probability);
      }
    }
    std::sort(below.begin(), below.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    double expected_faint = 0.0;
    for (size_t k = 0; k < below.size() && k + expected_targets.size() < static_cast<size_t>(max_links); ++k) {
      expected_faint += below[k].second;
    }

    auto floored = LinkProposer::Create(&problem, &*covariance, max_links, floor);
    ASSERT_TRUE(floored.ok());
    double faint = -1.0;
    auto modelled = floored->Propose(pose, &faint);
    ASSERT_TRUE(modelled.ok());
    std::vector<int> targets;
    for (const ProposedLink& link : *modelled) targets.push_back(link.target_index);
    EXPECT_EQ(targets, expected_targets);
    EXPECT_NEAR(faint, expected_faint, 1e-15);
    poses_with_faint_attempts += expected_faint > 0.0;
  }
  EXPECT_GT(poses_with_faint_attempts, 0) << "the check proves nothing";
}

// LinkOrder::kSaliency: the robot tries its max_links most salient targets (nearest first among
// equals) whatever their gain. Those of at least min_probability are modelled, best score first;
// the others of the same few are the faint attempts.
TEST(LinkProposerTest, BySaliencyTheMostSalientTargetsAreTheAttempts) {
  auto fixture = testing::MakeSurveyFixture();
  const PlanningProblem& problem = fixture->problem;
  const InformationSnapshot& snapshot = *problem.snapshot;
  auto covariance = CovarianceRecovery::Create(problem.snapshot);
  ASSERT_TRUE(covariance.ok());
  const int max_links = 2;
  auto all = LinkProposer::Create(&problem, &*covariance, 1000, 0.0);
  ASSERT_TRUE(all.ok());
  int poses_where_the_orders_differ = 0, poses_with_faint_attempts = 0;
  for (const Pose3& keyframe : fixture->keyframes) {
    const Pose3 pose(keyframe.translation + Eigen::Vector3d(0.1, -0.9, 0.0), keyframe.rotation);
    auto candidates = all->Propose(pose);
    ASSERT_TRUE(candidates.ok());
    if (static_cast<int>(candidates->size()) <= max_links) continue;
    std::vector<ProposedLink> by_saliency = *candidates;
    const auto saliency = [&](const ProposedLink& link) { return snapshot.metadata(link.target_index).local_saliency; };
    const auto distance = [&](const ProposedLink& link) {
      return (snapshot.position(link.target_index) - pose.translation).norm();
    };
    std::sort(by_saliency.begin(), by_saliency.end(), [&](const ProposedLink& a, const ProposedLink& b) {
      return saliency(a) != saliency(b) ? saliency(a) > saliency(b) : distance(a) < distance(b);
    });
    by_saliency.resize(max_links);
    const double floor = 0.5 * (by_saliency.front().probability + by_saliency.back().probability);
    std::vector<ProposedLink> expected;
    double expected_faint = 0.0;
    for (const ProposedLink& link : by_saliency) {
      if (link.probability >= floor) {
        expected.push_back(link);
      } else {
        expected_faint += link.probability;
      }
    }
    std::stable_sort(expected.begin(), expected.end(),
                     [](const ProposedLink& a, const ProposedLink& b) { return a.score > b.score; });

    auto proposer = LinkProposer::Create(&problem, &*covariance, max_links, floor, LinkOrder::kSaliency);
    ASSERT_TRUE(proposer.ok());
    double faint = -1.0;
    auto links = proposer->Propose(pose, &faint);
    ASSERT_TRUE(links.ok());
    ASSERT_EQ(links->size(), expected.size());
    for (size_t k = 0; k < expected.size(); ++k) {
      EXPECT_EQ((*links)[k].target_index, expected[k].target_index);
      EXPECT_EQ((*links)[k].score, expected[k].score);
    }
    EXPECT_NEAR(faint, expected_faint, 1e-15);
    poses_with_faint_attempts += expected_faint > 0.0;
    // By gain, the best scores would have been modelled instead.
    bool same = true;
    for (int k = 0; k < max_links; ++k) same &= (*candidates)[k].target_index == by_saliency[k].target_index;
    poses_where_the_orders_differ += !same;
  }
  EXPECT_GT(poses_with_faint_attempts, 0) << "the check proves nothing";
  EXPECT_GT(poses_where_the_orders_differ, 0) << "the two orders agree everywhere: nothing is shown";
}

// With a SaliencyCalibration in the problem, P_L is taken over the recalibrated prediction of the
// virtual image's saliency, not the GP's own.
TEST(LinkProposerTest, ProbabilitiesAreTakenOverTheRecalibratedSaliency) {
  AgeCase age_case;
  PlanningProblem& problem = age_case.problem;
  const SaliencyGp& gp = *problem.saliency;
  const SaliencyPrediction raw = *gp.Predict(age_case.pose.translation);
  const double relative_variance = gp.RelativeVariance(raw);
  // Images that measured 0.3 less than the GP predicted (over salient ground), with spread, in this
  // pose's context.
  auto calibration = std::make_shared<SaliencyCalibration>();
  for (int k = 0; k < 200; ++k) {
    const double mean = raw.mean + 0.01 * (k % 5 - 2);
    ASSERT_TRUE(calibration->Record({mean, raw.variance}, relative_variance,
                                    std::clamp(mean - 0.3 + 0.05 * (k % 3 - 1), 0.0, 1.0)).ok());
  }
  const SaliencyPrediction calibrated = calibration->Calibrate(raw, relative_variance);
  ASSERT_LT(calibrated.mean, raw.mean - 0.2) << "the check below would prove little";
  problem.saliency_calibration = calibration;

  auto links = ProposeAll(problem, age_case.pose);
  ASSERT_TRUE(links.ok());
  ASSERT_FALSE(links->empty());
  int lowered = 0;
  for (const ProposedLink& link : *links) {
    const double target = problem.snapshot->metadata(link.target_index).local_saliency;
    const double expected =
        *problem.link_model->LinkProbability(target, calibrated.mean, calibrated.variance);
    EXPECT_NEAR(link.probability, expected, 1e-15) << "target " << link.target_index;
    lowered += expected < *problem.link_model->LinkProbability(target, raw.mean, raw.variance);
  }
  EXPECT_GT(lowered, 0);
}

// With a link oracle every registration takes the oracle's probability, whatever the learned
// models say; a target the oracle rules out (0) is no candidate.
TEST(LinkProposerTest, AnOracleReplacesTheLearnedProbabilities) {
  AgeCase age_case;
  PlanningProblem& problem = age_case.problem;
  const std::vector<int> learned = Sorted(ProposedTargets(problem, age_case.pose));
  ASSERT_GE(learned.size(), 2u) << "the check below would prove little";
  const InformationSnapshot& snapshot = *problem.snapshot;
  // Odd node ids never register; even ones with a probability that depends on id and place.
  const auto oracle = [](const Eigen::Vector3d& position, NodeId target) {
    return target % 2 == 1 ? 0.0 : 0.2 + 0.5 / (1.0 + target + std::abs(position.x()));
  };
  problem.link_oracle = oracle;
  auto links = ProposeAll(problem, age_case.pose);
  ASSERT_TRUE(links.ok()) << links.status().message();
  ASSERT_FALSE(links->empty());
  std::vector<int> targets;
  for (const ProposedLink& link : *links) {
    const NodeId id = snapshot.node_id(link.target_index);
    EXPECT_EQ(id % 2, 0) << "node " << id;
    EXPECT_EQ(link.probability, oracle(age_case.pose.translation, id)) << "node " << id;
    targets.push_back(link.target_index);
  }
  std::vector<int> even;
  for (int target : learned) {
    if (snapshot.node_id(target) % 2 == 0) even.push_back(target);
  }
  EXPECT_EQ(Sorted(targets), even);
}

TEST(LinkProposerTest, AnOracleOutsideTheUnitIntervalIsRefusedByKeyframe) {
  for (const double bad : {1.5, -0.25, std::nan("")}) {
    AgeCase age_case;
    PlanningProblem& problem = age_case.problem;
    problem.link_oracle = [bad](const Eigen::Vector3d&, NodeId) { return bad; };
    auto links = ProposeAll(problem, age_case.pose);
    ASSERT_FALSE(links.ok()) << bad;
    EXPECT_EQ(links.status().code(), StatusCode::kInvalidArgument);
    const std::string& message = links.status().message();
    EXPECT_NE(message.find("link_oracle"), std::string::npos) << message;
    EXPECT_NE(message.find("got " + ExactNumber(bad) + " for keyframe"), std::string::npos)
        << message;
    EXPECT_NE(message.find("from a virtual pose at ("), std::string::npos) << message;
  }
}

TEST(LinkProposerTest, NegativeMinimumAgeIsRefused) {
  auto fixture = testing::MakeSurveyFixture();
  PlanningProblem problem = fixture->problem;
  problem.min_link_age = -1.0;
  const Status status = problem.Validate();
  EXPECT_NE(status.message().find("min_link_age"), std::string::npos) << status.message();
  problem.min_link_age = 0.0;
  problem.vehicle_speed = -0.25;
  const Status speed = problem.Validate();
  EXPECT_NE(speed.message().find("vehicle_speed"), std::string::npos) << speed.message();
  EXPECT_NE(speed.message().find("-0.25"), std::string::npos) << speed.message();
}

}  // namespace
}  // namespace oasis
