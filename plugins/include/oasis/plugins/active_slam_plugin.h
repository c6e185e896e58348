// ActiveSlamPlugin: the opportunistic active SLAM planner as a plugin (name "active_slam").
//
// The embedding robot (or any SLAM system, through SnapshotBuilder) drives it like every plugin:
// Initialize(config) → Start() → OnSnapshot(snapshot) after each backend update → Stop(). On
// each snapshot the plugin re-trains its saliency GP on the keyframes whose local saliency is
// known. At a planning event the robot asks Plan(current keyframe, look-ahead poses of its nominal
// policy) and gets the action (explore or revisit), the path, the predicted U and length and the
// Table 3 statistics; after each registration attempt it reports the outcome with
// RecordRegistrationAttempt, so the plugin learns g(S_Lt, S_Lv) itself. Given where the new
// keyframe was taken, the attempt is also scored as a prediction: the P_L the planner would have
// predicted there from the latest snapshot (the GP's prediction at that position, the link model
// and calibration as they stood) against the outcome. Those pairs recalibrate P_L online
// (LinkCalibration, in the context of the GP's relative variance there) and make the run's reliability diagram (link_reliability()). The prediction is
// honest only while the latest snapshot does not yet hold the new keyframe's saliency: report an
// attempt before dispatching a snapshot that contains its keyframe. Likewise each snapshot scores
// the GP of the previous one at the keyframes new in it, against their saliency: those pairs
// recalibrate the GP's predictions (SaliencyCalibration) before P_L is taken over them.
//
// Config keys: those of ActiveSlamSettings (active_slam_settings.h; ActiveSlamSettings::Keys()
// lists them with their defaults), all optional.
#pragma once

#include <cmath>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "oasis/planning/link_calibration.h"
#include "oasis/planning/link_model.h"
#include "oasis/planning/rrg_planner.h"
#include "oasis/planning/saliency_calibration.h"
#include "oasis/planning/saliency_gp.h"
#include "oasis/plugins/active_slam_settings.h"
#include "oasis/plugins/plugin.h"

namespace oasis {

class ActiveSlamPlugin final : public Plugin {
 public:
  static constexpr const char* kName = "active_slam";

  std::string name() const override { return kName; }
  Status Initialize(const PluginConfig& config) override;
  Status Start() override;
  Status OnSnapshot(std::shared_ptr<const InformationSnapshot> snapshot) override;
  Status Stop() override;

  // Plans one event on the latest snapshot. FailedPrecondition before the first snapshot;
  // errors of the problem (unknown current node, empty look-ahead, ...) name the field.
  // `after_lookahead`: the nominal policy's poses after the look-ahead, when the host knows them
  // (PlanningProblem::after_lookahead; the horizon objective follows them).
  StatusOr<PlanResult> Plan(NodeId current_node, const std::vector<Pose3>& lookahead,
                            std::optional<std::vector<Pose3>> after_lookahead = std::nullopt);
  // One registration attempt SLAM made between an older keyframe (the target) and a new one.
  struct RegistrationAttempt {
    double target_saliency = 0.0;   // measured S_L of the target's image, [0, 1]
    double virtual_saliency = 0.0;  // measured S_L of the new keyframe's image, [0, 1]
    // Where the new keyframe was taken (world frame, the SLAM estimate); not finite: unknown, and
    // the attempt teaches the link model only.
    Eigen::Vector3d position = Eigen::Vector3d::Constant(std::nan(""));
    bool success = false;  // a loop closure SLAM added
  };
  // Teaches the link model one registration outcome and, with a position after the first
  // snapshot, scores and records the prediction (see the file comment). InvalidArgument naming the
  // saliency outside [0, 1]; nothing is recorded then.
  Status RecordRegistrationAttempt(const RegistrationAttempt& attempt);
  Status RecordRegistrationAttempt(double target_saliency, double virtual_saliency, bool success);
  // The GP's prediction at a position, recalibrated when calibrate_saliency is on, and the GP's
  // relative variance there (the calibrations' context). FailedPrecondition before the first
  // snapshot.
  StatusOr<SaliencyPrediction> PredictSaliency(const Eigen::Vector3d& position,
                                               double* relative_variance) const;

  // For studies, not for vehicles: every later plan takes its registration probabilities from
  // `oracle` instead of the learned models (PlanningProblem::link_oracle); empty restores them.
  // The models still learn, and the reliability diagram still scores their predictions.
  void SetLinkOracle(PlanningProblem::LinkOracle oracle) { link_oracle_ = std::move(oracle); }

  const LinkModel& link_model() const { return *link_model_; }
  const LinkCalibration& link_calibration() const { return *link_calibration_; }
  const SaliencyCalibration& saliency_calibration() const { return *saliency_calibration_; }
  // The predictions scored so far (calibrated, as the planner would have used them) against their
  // outcomes: the reliability diagram.
  const ProbabilityBins& link_reliability() const { return link_reliability_; }
  std::shared_ptr<const SaliencyGp> saliency() const { return saliency_; }
  std::shared_ptr<const InformationSnapshot> snapshot() const { return snapshot_; }
  const RrgPlannerOptions& planner_options() const { return settings_.planner; }
  const ActiveSlamSettings& settings() const { return settings_; }

 private:
  StatusOr<PlanningProblem> MakeProblem(NodeId current_node, const std::vector<Pose3>& lookahead,
                                        std::optional<std::vector<Pose3>> after_lookahead) const;
  // Records, for each keyframe of `snapshot` with a saliency that the previous snapshot did not
  // hold, the previous GP's prediction there against that saliency (SaliencyCalibration).
  Status ScoreSaliencyPredictions(const InformationSnapshot& snapshot);

  ActiveSlamSettings settings_;

  std::shared_ptr<LinkModel> link_model_ = std::make_shared<LinkModel>();
  std::shared_ptr<LinkCalibration> link_calibration_ = std::make_shared<LinkCalibration>();
  std::shared_ptr<SaliencyCalibration> saliency_calibration_ =
      std::make_shared<SaliencyCalibration>();
  ProbabilityBins link_reliability_;
  PlanningProblem::LinkOracle link_oracle_;
  std::shared_ptr<const SaliencyGp> saliency_;
  std::shared_ptr<const InformationSnapshot> snapshot_;
  std::vector<Eigen::Vector3d> previous_best_revisit_;  // the last event's, for warm_start
  SaliencyGpOptions fitted_gp_options_;  // the last fitted hyperparameters (settings_.gp before)
  int snapshots_seen_ = 0;
};

}  // namespace oasis
