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
// Config keys (all optional; defaults in brackets):
//   survey:  keyframe_spacing (Δd: the GP's along-track unit and the odometry step) [0.5]
//   planner: alpha [0.9], threshold (U_upper) [0.01], d_upper [40], beta [20], max_edge [2],
//            near_radius [3], spacing (Δd) [0.5], links (n_plink) [2], min_link_probability [0.1],
//            link_order (which targets the robot's SLAM tries, LinkOrder: gain = information
//            gain × saliency | saliency = the most salient) [gain],
//            expected_uncertainty_samples (E[U] over registration outcomes; 0: the P_L-weighted
//            U, docs/predictions.md) [64], horizon (metres of exploration after a path whose
//            mean U the objective scores, along the host's policy when Plan is given it,
//            docs/objective.md; 0: U at the path's end) [0],
//            seed [1], warm_start (sample the previous event's
//            best revisit waypoints first) [false]
//   budget:  budget_ms [1000] (0: none), iterations [0] (0: none) — at least one must be set
//   GP:      trackline_spacing (Δh) [2], survey_heading (rad) [0],
//            survey_plane (horizontal: seafloor | vertical: hull, horizontal tracklines |
//            vertical_lanes: hull, tracklines down the hull) [horizontal], fit_gp [true],
//            fit_gp_every (refit the hyperparameters on every N-th snapshot, keep them between;
//            the GP itself is retrained on every snapshot) [1], calibrate_saliency (score the
//            GP's prediction at each new keyframe against its image's saliency and recalibrate
//            the predictions P_L is taken over, SaliencyCalibration) [true]
//   models:  footprint [1.5], min_link_age (seconds: no registrations expected with keyframes
//            younger than this, as the robot's SLAM tries none) [0], speed (m/s: ages are taken
//            when the robot can first get to a virtual pose; 0: at the current keyframe) [0],
//            odometry_sigma (6 numbers per Δd step: x,y,z,roll,pitch,yaw)
//            [0.05,0.05,0.01,0.002,0.002,0.01], registration_sigma (az,el,rot) [0.02,0.02,0.01],
//            depth_sigma [0.01] (0: none), attitude_sigma [0.002] (0: none),
//            camera (down|forward) [down]
//   region:  region = a0,b0,length_u,length_v: the rectangle a ∈ [a0, a0 + length_u] along-track,
//            b ∈ [b0, b0 + length_v] cross-track in survey-frame coordinates (horizontal at
//            heading 0: world x, y; vertical: along-track and world z; vertical_lanes: −world z and
//            along the hull), in the survey plane
//            through the current pose [the keyframes' bounding box, grown by region_margin [2] m]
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

 private:
  StatusOr<PlanningProblem> MakeProblem(NodeId current_node, const std::vector<Pose3>& lookahead,
                                        std::optional<std::vector<Pose3>> after_lookahead) const;
  SurveyRegion RegionFor(const Pose3& current) const;
  // Records, for each keyframe of `snapshot` with a saliency that the previous snapshot did not
  // hold, the previous GP's prediction there against that saliency (SaliencyCalibration).
  Status ScoreSaliencyPredictions(const InformationSnapshot& snapshot);

  // Everything Initialize reads from the config (defaults as listed above).
  struct Settings {
    RrgPlannerOptions planner;
    double budget_ms = 1000.0;
    int iterations = 0;
    SaliencyGpOptions gp;
    bool fit_gp = true;
    int fit_gp_every = 1;
    bool calibrate_saliency = true;
    bool warm_start = false;
    double footprint = 1.5;
    double min_link_age = 0.0;
    double vehicle_speed = 0.0;  // m/s; 0: unknown (PlanningProblem::vehicle_speed)
    Matrix6d odometry_information = Matrix6d::Identity();
    Eigen::Matrix<double, 5, 5> registration_information = Eigen::Matrix<double, 5, 5>::Identity();
    double depth_information = 0.0;
    Eigen::Matrix2d attitude_information = Eigen::Matrix2d::Zero();
    Pose3 T_v_c;
    std::vector<double> region;  // x0, y0, length_u, length_v; empty: the keyframes' box
    double region_margin = 2.0;
  };
  Settings settings_;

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
